// mistakes: the pictures of the classic mistakes (make mistakes), one PNG a mistake, each
// the right picture (left) beside the mistaken one (right), written to
// OUT/chapter-NN/mistake_*.png for the chapters' pages. Each mistake is made here on
// purpose, in a few lines, next to the library's right way; the graded suites test for
// each (tests/NN_name/classic_mistakes_test.cpp).
//
// Usage: mistakes [--assets DIR] [--out DIR]   (default out/, i.e. out/chapter-NN/)

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "motor/assets.hpp"
#include "motor/camera.hpp"
#include "motor/canvas.hpp"
#include "motor/cli.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/mesh.hpp"
#include "motor/normals.hpp"
#include "motor/obj.hpp"
#include "motor/pipeline.hpp"
#include "motor/projection.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "motor/shading.hpp"
#include "motor/stopwatch.hpp"
#include "motor/texture.hpp"

namespace {

namespace fs = std::filesystem;
using namespace motor;

constexpr int size = 400;

/// Two pictures side by side, 8 px of grey between them.
Image pair(const Image& right_way, const Image& mistake) {
    Image out(right_way.width + 8 + mistake.width, std::max(right_way.height, mistake.height), {64, 64, 64});
    for (int y = 0; y < right_way.height; ++y)
        for (int x = 0; x < right_way.width; ++x) out.at(x, y) = right_way.at(x, y);
    for (int y = 0; y < mistake.height; ++y)
        for (int x = 0; x < mistake.width; ++x) out.at(right_way.width + 8 + x, y) = mistake.at(x, y);
    return out;
}

void save(const Image& image, const fs::path& out, const std::string& chapter, const std::string& name) {
    const fs::path path = out / ("chapter-" + chapter) / ("mistake_" + name + ".png");
    fs::create_directories(path.parent_path());
    write_png(image, path);
    std::printf("  wrote %s\n", path.string().c_str());
}

Mesh bunny(const std::string& assets) {
    Mesh mesh = load_obj(find_asset("meshes/bunny.obj", assets));
    normalize_to_unit_radius(mesh, 1.0f);
    ensure_vertex_normals(mesh, NormalWeighting::area, false);
    return mesh;
}

/// The bunny seen through `world_to_clip`, lit by a white light at the eye with `normals`
/// (one per face), depth-tested with `nearer(key, stored)`.
template <class Nearer>
Image lit_faces(const Mesh& mesh, const glm::mat4& world_to_camera, const std::vector<glm::vec3>& normals, Nearer nearer,
                float clear_to = -std::numeric_limits<float>::infinity()) {
    const glm::mat4 to_clip = projection_matrix(perspective_fov(60.0f, 1.0f, 0.1f, 100.0f)) * world_to_camera;
    const glm::mat3 to_camera_normal = normal_matrix(world_to_camera);
    std::vector<glm::vec3> colour(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto p = triangle_positions(mesh, mesh.triangles[t]);
        const glm::vec3 centre = glm::vec3(world_to_camera * glm::vec4((p[0] + p[1] + p[2]) / 3.0f, 1.0f));
        const glm::vec3 n = to_camera_normal * normals[t];  // not renormalised: a mistake may live in its length
        colour[t] = glm::vec3(0.08f) + 0.85f * std::max(glm::dot(n, glm::normalize(-centre)), 0.0f) * glm::vec3(1.0f, 0.9f, 0.75f);
    }
    Framebuffer fb(size, size);
    std::fill(fb.depth.begin(), fb.depth.end(), clear_to);
    draw_mesh(mesh, transform_positions(mesh, to_clip), ProjectionKind::perspective, Viewport{size, size}, {},
              [&](int t, const Fragment& f) {
                  float& stored = fb.depth[fb.index(f.x, f.y)];
                  if (!nearer(f.depth, stored)) return;
                  stored = f.depth;
                  fb.color[fb.index(f.x, f.y)] = colour[static_cast<std::size_t>(t)];
              });
    return fb.to_image();
}

bool right_depth(float key, float stored) { return key > stored; }

std::vector<glm::vec3> unit_face_normals(const Mesh& mesh) { return face_normals(mesh); }

glm::mat4 transposed_block(glm::mat4 m) {
    const glm::mat4 copy = m;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m[c][r] = copy[r][c];
    m[3] = glm::vec4(glm::mat3(m) * -frame_of(copy).origin, 1.0f);
    return m;
}

/// Chapter 01's front view: drop z, fit the unit disc, y up.
glm::vec2 front(const glm::vec3& p) { return {200.0f + 180.0f * p.x, 200.0f - 180.0f * p.y}; }

Image wireframe(const Mesh& mesh, int shift) {
    Image image(size, size, {16, 16, 24});
    const int n = static_cast<int>(mesh.positions.size());
    for (const Triangle& t : mesh.triangles)
        for (int k = 0; k < 3; ++k) {
            const int a = (t.corners[k].position + shift) % n, b = (t.corners[(k + 1) % 3].position + shift) % n;
            draw_line(image, front(mesh.positions[a]), front(mesh.positions[b]), {235, 235, 235});
        }
    return image;
}

/// Chapter 03's points: every vertex in view as a dot, projected by `project`.
template <class Project>
Image points(const Mesh& mesh, const glm::mat4& world_to_camera, Project project) {
    Image image(size, size, {16, 16, 24});
    const float f = perspective_fov(60.0f, 1.0f, 0.1f, 100.0f).focal;
    for (const glm::vec3& p : mesh.positions) {
        const glm::vec3 c(world_to_camera * glm::vec4(p, 1.0f));
        const glm::vec2 ndc = project(c, f);
        draw_disc(image, {(ndc.x + 1.0f) * 0.5f * size, (1.0f - ndc.y) * 0.5f * size}, 1.1f, {255, 215, 140});
    }
    return image;
}

void chapter01(const Mesh& mesh, const fs::path& out) {
    save(pair(wireframe(mesh, 0), wireframe(mesh, 1)), out, "01", "obj_off_by_one");
}

void chapter02(const Mesh& mesh, const fs::path& out) {
    const glm::mat4 two = report_camera(2);
    const auto normals = unit_face_normals(mesh);
    save(pair(lit_faces(mesh, two, normals, right_depth), lit_faces(mesh, transposed_block(two), normals, right_depth)), out,
         "02", "camera_transposed");
    // A camera turned and moved: camera 2 seen from farther off to the side.
    const glm::mat4 side = look_at(glm::vec3(2.5f, 0.8f, 2.5f), glm::vec3(0.0f), glm::vec3(0, 1, 0));
    glm::mat4 unrotated = side;
    unrotated[3] = glm::vec4(-frame_of(side).origin, 1.0f);
    save(pair(lit_faces(mesh, side, normals, right_depth), lit_faces(mesh, unrotated, normals, right_depth)), out, "02",
         "translation_not_rotated");
}

void chapter03(const Mesh& mesh, const fs::path& out) {
    const glm::mat4 one = report_camera(1);
    const auto right = [](glm::vec3 c, float f) { return project_point(c, f); };
    const auto by_z = [](glm::vec3 c, float f) { return glm::vec2(c.x * f / c.z, c.y * f / c.z); };
    const auto no_flip = [](glm::vec3 c, float f) { return glm::vec2(1.0f, -1.0f) * project_point(c, f); };
    save(pair(points(mesh, one, right), points(mesh, one, by_z)), out, "03", "divide_by_z");
    save(pair(points(mesh, one, right), points(mesh, one, no_flip)), out, "03", "y_not_flipped");
}

void chapter04(const Mesh& mesh, const fs::path& out) {
    const glm::mat4 one = report_camera(1);
    const auto normals = unit_face_normals(mesh);
    const auto wrong_way = [](float key, float stored) { return stored == -std::numeric_limits<float>::infinity() || key < stored; };
    save(pair(lit_faces(mesh, one, normals, right_depth), lit_faces(mesh, one, normals, wrong_way)), out, "04",
         "depth_compared_wrong_way");
    // Cleared to 1, the far value of OpenGL's "less" convention, with Motor's "greater" on
    // 1/z: only what is nearer than z = −1 ever draws. A camera 1.5 units from the bunny's
    // centre shows which part that is.
    glm::mat4 close = glm::mat4(1.0f);
    close[3] = glm::vec4(0.0f, 0.0f, -1.5f, 1.0f);
    save(pair(lit_faces(mesh, close, normals, right_depth), lit_faces(mesh, close, normals, right_depth, 1.0f)), out, "04",
         "depth_cleared_wrong");
}

void chapter05(const Mesh& mesh, const fs::path& out) {
    const glm::mat4 one = report_camera(1);
    const auto normals = unit_face_normals(mesh);
    std::vector<glm::vec3> inward, unnormalised;
    for (const Triangle& t : mesh.triangles) {
        const auto p = triangle_positions(mesh, t);
        inward.push_back(glm::normalize(glm::cross(p[2] - p[0], p[1] - p[0])));
        unnormalised.push_back(glm::cross(p[1] - p[0], p[2] - p[0]) * 400.0f);  // length 2·area, scaled to show
    }
    save(pair(lit_faces(mesh, one, normals, right_depth), lit_faces(mesh, one, inward, right_depth)), out, "05",
         "cross_product_swapped");
    save(pair(lit_faces(mesh, one, normals, right_depth), lit_faces(mesh, one, unnormalised, right_depth)), out, "05",
         "normals_not_normalised");
}

/// Per-pixel Phong with material 1 (ρ = 32, even), white light at (2, 2, 2) only, and the
/// specular term either right or with neither max(·, 0) nor the n·l > 0 condition.
Image phong_bunny(const Mesh& mesh, bool clamp) {
    const glm::mat4 view = report_camera(1);
    const Material m = report_material(1);
    Lighting lighting = report_lighting();
    lighting.lights.resize(1);
    const std::vector<LightInCamera> lights = lights_in_camera(lighting, view);
    const std::vector<CameraTriangle> corners = camera_triangles(mesh, view);
    Framebuffer fb(size, size);
    const glm::mat4 to_clip = projection_matrix(perspective_fov(60.0f, 1.0f, 0.1f, 100.0f)) * view;
    draw_mesh(mesh, transform_positions(mesh, to_clip), ProjectionKind::perspective, Viewport{size, size}, {},
              [&](int t, const Fragment& f) {
                  if (!fb.depth_test(f.x, f.y, f.depth)) return;
                  const CameraTriangle& c = corners[static_cast<std::size_t>(t)];
                  const glm::vec3 p = interpolate(c.position, f.bary), n = safe_normalize(interpolate(c.normal, f.bary));
                  glm::vec3 colour = phong_model(m, glm::vec3(1.0f), p, n, lighting.ambient, lights, SpecularModel::phong);
                  if (!clamp) {
                      const glm::vec3 l = safe_normalize(lights[0].position - p), o = safe_normalize(-p);
                      const float n_dot_l = glm::dot(n, l), o_dot_r = glm::dot(o, 2.0f * n_dot_l * n - l);
                      const float right = n_dot_l > 0.0f ? std::pow(std::max(o_dot_r, 0.0f), m.shininess) : 0.0f;
                      colour += m.specular * (std::pow(o_dot_r, m.shininess) - right);
                  }
                  fb.color[fb.index(f.x, f.y)] = colour;
              });
    return fb.to_image();
}

void chapter06(const Mesh& mesh, const fs::path& out) {
    save(pair(phong_bunny(mesh, true), phong_bunny(mesh, false)), out, "06", "specular_negative_dot");
}

/// The report's scene, camera 1, unlit: the albedo of each pixel, the texture sampled on
/// the faces that carry uvs (right) or on every face (the mistake: magenta where no uv).
Image albedo(const Scene& scene, bool every_face) {
    const SceneObject& object = scene.objects.front();
    const SceneMaterial& material = scene.materials[static_cast<std::size_t>(object.material)];
    const Mesh& mesh = object.mesh;
    const glm::mat4 to_clip = projection_matrix(perspective_fov(60.0f, 1.0f, 0.1f, 100.0f)) * report_camera(1);
    Framebuffer fb(size, size);
    const Texture texture = material.texture ? *material.texture : Texture{};
    draw_mesh(mesh, transform_positions(mesh, to_clip), ProjectionKind::perspective, Viewport{size, size}, {},
              [&](int t, const Fragment& f) {
                  if (!fb.depth_test(f.x, f.y, f.depth)) return;
                  const Triangle& tri = mesh.triangles[static_cast<std::size_t>(t)];
                  glm::vec3 c(0.55f);
                  if (carries_texture(tri))
                      c = sample(texture, interpolate_uv(triangle_uvs(mesh, tri), f.bary), scene.sampler);
                  else if (every_face)
                      c = sample(texture, glm::vec2(std::nanf("")), scene.sampler);
                  fb.color[fb.index(f.x, f.y)] = c;
              });
    return fb.to_image();
}

void chapter07(const std::string& assets, const fs::path& out) {
    const Scene scene = load_scene(find_asset("scenes/report.json", assets), {assets, ""});
    save(pair(albedo(scene, false), albedo(scene, true)), out, "07", "texture_on_every_face");
}

void chapter08(const std::string& assets, const fs::path& out) {
    Scene scene = load_scene(find_asset("scenes/report.json", assets), {assets, ""});
    View view = initial_view(scene);
    const auto draw = [&]() {
        Framebuffer frame(scene.width, scene.height);
        render(scene, view.camera, render_options(scene), frame);
        return frame.to_image();
    };
    apply_view(scene, view);
    const Image on = draw();
    press_keys(view, "B", scene);
    apply_view(scene, view);
    save(pair(draw(), on), out, "08", "blue_toggle_ignored");
}

}  // namespace

int main(int argc, char** argv) {
    return run_program("mistakes", argc, argv, [](Args& args) {
        const std::string assets = args.text("assets", "");
        const fs::path out = args.text("out", "out");
        args.finish();
        Stopwatch clock;
        const Mesh mesh = bunny(assets);
        chapter01(mesh, out);
        chapter02(mesh, out);
        chapter03(mesh, out);
        chapter04(mesh, out);
        chapter05(mesh, out);
        chapter06(mesh, out);
        chapter07(assets, out);
        chapter08(assets, out);
        report_stage("classic mistakes", clock.ms(), "12 pictures, each the right way (left) and the mistake (right)");
    });
}
