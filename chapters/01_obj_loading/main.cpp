/// \file
/// Chapter 01: load an OBJ file, say what is in it, and draw its vertices and its edges
/// seen from the front. See chapters/01_obj_loading/README.md.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "motor/assets.hpp"
#include "motor/canvas.hpp"
#include "motor/cli.hpp"
#include "motor/error.hpp"
#include "motor/image.hpp"
#include "motor/mesh.hpp"
#include "motor/obj.hpp"
#include "motor/timing.hpp"

namespace {

constexpr int image_size = 400;        // the report's device: 400 × 400 pixels
constexpr float margin = 20.0f;        // pixels left free around the mesh
constexpr float point_radius = 1.5f;   // a vertex is a disc of this radius
const motor::Rgb8 background{18, 20, 26};
const motor::Rgb8 ink{225, 228, 236};

// [to_image]
// The front view, with no camera yet: drop z and map the disc of radius 1 that holds the
// normalised mesh onto the image, `margin` pixels from its edges. Image rows count
// downwards, so y is flipped: what is up in the mesh is up on the screen.
glm::vec2 to_image(const glm::vec3& p) {
    // BEGIN SOLUTION chapter-01
    const float half = image_size / 2.0f;
    const float scale = half - margin;
    return {half + scale * p.x, half - scale * p.y};
    // END SOLUTION
}
// [to_image]

// [edges]
// Every edge once, as (smaller, larger) position index. An edge shared by two triangles is
// drawn once and always in the same direction, so the picture does not depend on which
// triangle came first: Bresenham from a to b and from b to a can choose different pixels.
std::vector<std::pair<int, int>> unique_edges(const motor::Mesh& mesh) {
    // BEGIN SOLUTION chapter-01
    std::vector<std::pair<int, int>> edges;
    edges.reserve(3 * mesh.triangles.size());
    for (const motor::Triangle& t : mesh.triangles)
        for (int i = 0; i < 3; ++i) {
            const int a = t.corners[i].position, b = t.corners[(i + 1) % 3].position;
            edges.emplace_back(std::min(a, b), std::max(a, b));
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
    // END SOLUTION
}
// [edges]

motor::Image draw_points(const motor::Mesh& mesh) {
    motor::Image image(image_size, image_size, background);
    for (const glm::vec3& p : mesh.positions) motor::draw_disc(image, to_image(p), point_radius, ink);
    return image;
}

motor::Image draw_wireframe(const motor::Mesh& mesh, const std::vector<std::pair<int, int>>& edges) {
    motor::Image image(image_size, image_size, background);
    for (const auto& [a, b] : edges)
        motor::draw_line(image, to_image(mesh.positions[a]), to_image(mesh.positions[b]), ink);
    return image;
}

// In double: the size of a box from -3e38 to 3e38 is a finite double but an infinite float.
std::string vec(const glm::dvec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.7g, %.7g, %.7g)", v.x, v.y, v.z);
    return text;
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }

// [statistics]
void print_statistics(const motor::Mesh& mesh) {
    const motor::MeshStats s = motor::mesh_stats(mesh);
    std::printf("  vertices               %zu\n", s.vertices);
    std::printf("  triangles              %zu\n", s.triangles);
    std::printf("  normals                %zu stored, at every corner: %s\n", s.normals,
                yes_no(s.every_corner_has_normal).c_str());
    std::printf("  uvs                    %zu stored, at every corner: %s\n", s.uvs,
                yes_no(s.every_corner_has_uv).c_str());
    std::printf("  groups                 %zu\n", s.groups);
    std::vector<std::size_t> per_group(mesh.groups.size(), 0);
    for (const motor::Triangle& t : mesh.triangles) ++per_group[t.group];
    const std::size_t shown = std::min<std::size_t>(mesh.groups.size(), 8);
    for (std::size_t g = 0; g < shown; ++g)
        std::printf("    group %-3zu \"%s\" material \"%s\": %zu triangles\n", g,
                    mesh.groups[g].name.c_str(), mesh.groups[g].material.c_str(), per_group[g]);
    if (shown < mesh.groups.size()) std::printf("    ... %zu more\n", mesh.groups.size() - shown);
    std::printf("  bounding box           min %s\n", vec(s.box.min).c_str());
    std::printf("                         max %s\n", vec(s.box.max).c_str());
    std::printf("                         size %s\n",
                vec(glm::dvec3(s.box.max) - glm::dvec3(s.box.min)).c_str());
    std::printf("  degenerate triangles   %zu\n", s.degenerate);
    std::printf("  unreferenced vertices  %zu\n", s.unreferenced);
}
// [statistics]

void write(const motor::Image& image, const std::filesystem::path& path) {
    motor::write_png(image, path);
    std::printf("wrote %s\n", path.string().c_str());
}

}  // namespace

int main(int argc, char** argv) {
    return motor::run_program("chapter-01", "Chapter 01: load an OBJ file, say what is in it, draw its vertices and edges.",
                              argc, argv, [](motor::Options& cli) {
        const std::string& assets = cli.assets();
        const std::string& out_name = cli.text("out", "DIR", "out/chapter-01", "the folder the pictures go to");
        const std::string& mesh_name = cli.text("mesh", "FILE", "meshes/bunny.obj",
                                                "the OBJ file, in the assets folder or as a path");
        cli.parse();
        const std::filesystem::path out = out_name;

        // [load]
        const std::filesystem::path path = motor::find_asset(mesh_name, assets);
        motor::Stopwatch clock;
        motor::Mesh mesh = motor::load_obj(path);
        const double load_ms = clock.ms();
        // [load]
        std::printf("chapter-01: %s\n", path.string().c_str());
        motor::report_stage("load", load_ms, std::to_string(mesh.positions.size()) + " vertices, " +
                                                 std::to_string(mesh.triangles.size()) + " triangles");
        print_statistics(mesh);

        clock.restart();
        motor::normalize_to_unit_radius(mesh, 1.0f);
        const std::vector<std::pair<int, int>> edges = unique_edges(mesh);
        motor::report_stage("normalise + edges", clock.ms(), std::to_string(edges.size()) + " edges");

        clock.restart();
        const motor::Image points = draw_points(mesh);
        const motor::Image wireframe = draw_wireframe(mesh, edges);
        motor::report_stage("draw", clock.ms(), "points and wireframe, 400x400");

        const std::string stem = path.stem().string();
        write(points, out / (stem + "_points.png"));
        write(wireframe, out / (stem + "_wireframe.png"));
    });
}
