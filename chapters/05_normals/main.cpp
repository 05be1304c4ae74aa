// Chapter 05 — Normals. Face normals and vertex normals (area- and angle-weighted) of the
// bunny, drawn flat-lit and as colours, and the difference between the two weightings on a
// cube, where it is large, and on the bunny, where it is small.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include "motor/assets.hpp"
#include "motor/camera.hpp"
#include "motor/cli.hpp"
#include "motor/error.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/mesh.hpp"
#include "motor/normals.hpp"
#include "motor/obj.hpp"
#include "motor/pipeline.hpp"
#include "motor/projection.hpp"
#include "motor/timing.hpp"

namespace fs = std::filesystem;
using namespace motor;

namespace {

/// Where the image is seen from, as one matrix, and the viewport it is drawn on.
struct View {
    glm::mat4 world_to_clip;
    Viewport viewport;
};

View report_view(const glm::mat4& world_to_camera) {
    return {projection_matrix(perspective_fov(60.0f, 1.0f, 0.1f, 100.0f)) * world_to_camera, {400, 400}};
}

// [flat_lambert]
/// Flat shading with the simplest light there is: one colour per face, Lambert's cosine
/// max(n·l, 0) at the face's centroid plus a little ambient, so the facets show. Chapter 06
/// replaces this by the full Phong model.
Framebuffer draw_flat_lit(const Mesh& mesh, const View& view, const glm::vec3& light_position) {
    // BEGIN SOLUTION chapter-05
    const std::vector<glm::vec3> face = face_normals(mesh);
    std::vector<glm::vec3> face_color(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto p = triangle_positions(mesh, mesh.triangles[t]);
        const glm::vec3 centroid = (p[0] + p[1] + p[2]) / 3.0f;
        const glm::vec3 l = glm::normalize(light_position - centroid);
        face_color[t] = glm::vec3(0.1f + 0.9f * std::max(glm::dot(face[t], l), 0.0f));
    }
    Framebuffer fb(view.viewport.width, view.viewport.height);
    const std::vector<glm::vec4> clip = transform_positions(mesh, view.world_to_clip);
    draw_mesh(mesh, clip, ProjectionKind::perspective, view.viewport, {},
              [&](int t, const Fragment& f) {
                  if (fb.depth_test(f.x, f.y, f.depth)) fb.color[fb.index(f.x, f.y)] = face_color[t];
              });
    return fb;
    // END SOLUTION
}
// [flat_lambert]

// [normals_as_color]
/// The normals as colours: each corner's normal interpolated with the fragment's weights,
/// renormalised, and mapped from [−1, 1] to [0, 1] (n·0.5 + 0.5): red is +x, green +y, blue +z.
Framebuffer draw_normals(const Mesh& mesh, const View& view) {
    Framebuffer fb(view.viewport.width, view.viewport.height);
    const std::vector<glm::vec4> clip = transform_positions(mesh, view.world_to_clip);
    draw_mesh(mesh, clip, ProjectionKind::perspective, view.viewport, {},
              [&](int t, const Fragment& f) {
                  if (!fb.depth_test(f.x, f.y, f.depth)) return;
                  const auto& c = mesh.triangles[t].corners;
                  const glm::vec3 n = mesh.normals[c[0].normal] * f.bary.x +
                                      mesh.normals[c[1].normal] * f.bary.y +
                                      mesh.normals[c[2].normal] * f.bary.z;
                  fb.color[fb.index(f.x, f.y)] = glm::normalize(n) * 0.5f + 0.5f;
              });
    return fb;
}
// [normals_as_color]

/// A colour ramp for a value in [0, 1]: black, red, yellow, white.
glm::vec3 heat(float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    return {std::clamp(3.0f * t, 0.0f, 1.0f), std::clamp(3.0f * t - 1.0f, 0.0f, 1.0f),
            std::clamp(3.0f * t - 2.0f, 0.0f, 1.0f)};
}

/// The angle between the area- and the angle-weighted normal at every vertex, in degrees,
/// interpolated across the faces and drawn with heat(): white is `full_scale` degrees or more.
Framebuffer draw_difference(const Mesh& mesh, const std::vector<double>& degrees, const View& view,
                            float full_scale) {
    Framebuffer fb(view.viewport.width, view.viewport.height);
    fb.clear({0.15f, 0.2f, 0.3f});  // slate, so that a black (0°) vertex stands out
    const std::vector<glm::vec4> clip = transform_positions(mesh, view.world_to_clip);
    draw_mesh(mesh, clip, ProjectionKind::perspective, view.viewport, {},
              [&](int t, const Fragment& f) {
                  if (!fb.depth_test(f.x, f.y, f.depth)) return;
                  const auto& c = mesh.triangles[t].corners;
                  const double d = degrees[c[0].position] * f.bary.x + degrees[c[1].position] * f.bary.y +
                                   degrees[c[2].position] * f.bary.z;
                  fb.color[fb.index(f.x, f.y)] = heat(static_cast<float>(d) / full_scale);
              });
    return fb;
}

/// `mesh` with the given per-position normals at its corners.
Mesh with_normals(Mesh mesh, const std::vector<glm::vec3>& normals) {
    mesh.normals = normals;
    for (Triangle& t : mesh.triangles)
        for (Corner& c : t.corners) c.normal = c.position;
    return mesh;
}

/// Two images side by side with a grey gap of `gap` pixels.
Image side_by_side(const Image& left, const Image& right, int gap) {
    Image out(left.width + gap + right.width, std::max(left.height, right.height), {96, 96, 96});
    for (int y = 0; y < left.height; ++y)
        for (int x = 0; x < left.width; ++x) out.at(x, y) = left.at(x, y);
    for (int y = 0; y < right.height; ++y)
        for (int x = 0; x < right.width; ++x) out.at(left.width + gap + x, y) = right.at(x, y);
    return out;
}

/// Per-vertex angle in degrees between two sets of normals.
std::vector<double> difference_degrees(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    std::vector<double> d(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) d[i] = glm::degrees(angle_between(a[i], b[i]));
    return d;
}

std::string vec_text(const glm::vec3& v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "(%+.4f, %+.4f, %+.4f)", v.x, v.y, v.z);
    return buffer;
}

void wrote(const fs::path& path) { std::printf("  wrote %s\n", path.string().c_str()); }

}  // namespace

int main(int argc, char** argv) {
    return run_program("chapter-05", "Chapter 05: face and vertex normals, area- and angle-weighted.",
                       argc, argv, [](Options& cli) {
        const std::string& assets = cli.assets();
        const std::string& out_name = cli.text("out", "DIR", "out/chapter-05", "the folder the pictures go to");
        const std::string& mesh_name = cli.text("mesh", "FILE", "meshes/bunny.obj", "the OBJ whose normals are drawn");
        const std::string& weighting_name = cli.choice("weighting", "area", {"area", "angle"},
                                                       "how face normals are weighted into vertex normals");
        const bool& recompute = cli.flag("recompute", "ignore the OBJ's own normals");
        cli.parse();
        const fs::path out = out_name;
        const bool angle = weighting_name == "angle";
        const NormalWeighting weighting = angle ? NormalWeighting::angle : NormalWeighting::area;
        std::printf("chapter-05: normals of %s (%s-weighted)\n", mesh_name.c_str(), angle ? "angle" : "area");

        Stopwatch clock;
        Mesh mesh = load_obj(find_asset(mesh_name, assets));
        normalize_to_unit_radius(mesh, 1.0f);
        report_stage("load + normalise", clock.ms(),
                     std::to_string(mesh.positions.size()) + " positions, " +
                         std::to_string(mesh.triangles.size()) + " triangles");

        clock.restart();
        const std::vector<glm::vec3> faces = face_normals(mesh);
        const auto degenerate = std::count(faces.begin(), faces.end(), glm::vec3(0.0f));
        report_stage("face normals", clock.ms(),
                     std::to_string(faces.size()) + " faces, " + std::to_string(degenerate) + " degenerate");

        clock.restart();
        const std::vector<glm::vec3> by_area = vertex_normals(mesh, NormalWeighting::area);
        const std::vector<glm::vec3> by_angle = vertex_normals(mesh, NormalWeighting::angle);
        const bool had_normals = every_corner_has_normal(mesh);
        ensure_vertex_normals(mesh, weighting, recompute);
        report_stage("vertex normals", clock.ms(),
                     had_normals && !recompute ? "kept the OBJ's normals (--recompute to replace them)"
                                               : "area- and angle-weighted, one per position");

        const View camera1 = report_view(report_camera(1));
        clock.restart();
        const Image flat = draw_flat_lit(mesh, camera1, glm::vec3(2.0f, 2.0f, 2.0f)).to_image();
        const Image normals = draw_normals(mesh, camera1).to_image();
        report_stage("render", clock.ms(), "flat-lit and normals-as-colour, 400x400");

        // Area against angle weighting, on the bunny: small differences, largest where big and
        // small triangles meet at a vertex.
        clock.restart();
        const std::vector<double> bunny_diff = difference_degrees(by_area, by_angle);
        double bunny_max = 0, bunny_mean = 0;
        for (double d : bunny_diff) {
            bunny_max = std::max(bunny_max, d);
            bunny_mean += d / static_cast<double>(bunny_diff.size());
        }
        const Image bunny_difference = draw_difference(mesh, bunny_diff, camera1, 10.0f).to_image();

        // ... and on the unit cube, where the fan triangulation of each square gives a corner
        // one or two triangles of a face: area weighting then tilts the corner's normal
        // towards the faces that happen to have their diagonal there, angle weighting does not.
        Mesh cube = load_obj(find_asset("meshes/cube.obj", assets));
        const std::vector<glm::vec3> cube_area = vertex_normals(cube, NormalWeighting::area);
        const std::vector<glm::vec3> cube_angle = vertex_normals(cube, NormalWeighting::angle);
        const std::vector<double> cube_diff = difference_degrees(cube_area, cube_angle);
        const View corner_view = report_view(
            world_to_camera(look_at_frame({1.3f, 1.1f, 1.7f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f})));
        const Image cube_figure = side_by_side(draw_normals(with_normals(cube, cube_area), corner_view).to_image(),
                                               draw_normals(with_normals(cube, cube_angle), corner_view).to_image(), 8);
        std::ostringstream table;
        table << "corner,x,y,z,area_nx,area_ny,area_nz,angle_nx,angle_ny,angle_nz,difference_degrees\n";
        std::printf("  cube corner            area-weighted                 angle-weighted            differ\n");
        for (std::size_t v = 0; v < cube.positions.size(); ++v) {
            const glm::vec3 p = cube.positions[v], a = cube_area[v], b = cube_angle[v];
            table << v << ',' << p.x << ',' << p.y << ',' << p.z << ',' << a.x << ',' << a.y << ',' << a.z
                  << ',' << b.x << ',' << b.y << ',' << b.z << ',' << cube_diff[v] << '\n';
            std::printf("  %zu %-20s %s %s %6.2f°\n", v, vec_text(p).c_str(), vec_text(a).c_str(),
                        vec_text(b).c_str(), cube_diff[v]);
        }
        char summary[160];
        std::snprintf(summary, sizeof summary, "bunny: largest %.2f°, mean %.3f°", bunny_max, bunny_mean);
        report_stage("area vs angle", clock.ms(), summary);

        clock.restart();
        write_png(flat, out / "bunny_flat_lit.png");
        wrote(out / "bunny_flat_lit.png");
        write_png(normals, out / "bunny_normals.png");
        wrote(out / "bunny_normals.png");
        write_png(cube_figure, out / "cube_area_vs_angle.png");
        wrote(out / "cube_area_vs_angle.png");
        write_text_file(table.str(), out / "cube_area_vs_angle.csv");
        wrote(out / "cube_area_vs_angle.csv");
        write_png(bunny_difference, out / "bunny_area_vs_angle.png");
        wrote(out / "bunny_area_vs_angle.png");
        report_stage("write", clock.ms(), "4 PNG, 1 CSV");
    });
}
