// Chapter 07: textures (report section 5.2). A checkerboard quad in strong perspective,
// mapped affinely (as the report did) and perspective-correctly (report Fig. 4); the two
// material textures (Figs. 5, 6); the cube textured on every face and lit (Fig. 8); the
// bunny textured on exactly 72 faces around the point nearest to camera 1.

#include <array>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "motor/assets.hpp"
#include "motor/camera.hpp"
#include "motor/cli.hpp"
#include "motor/enum_names.hpp"
#include "motor/framebuffer.hpp"
#include "motor/mesh.hpp"
#include "motor/normals.hpp"
#include "motor/obj.hpp"
#include "motor/pipeline.hpp"
#include "motor/projection.hpp"
#include "motor/shading.hpp"
#include "motor/timing.hpp"
#include "motor/texture.hpp"

namespace {

namespace fs = std::filesystem;
using namespace motor;

void wrote(const fs::path& path) { std::cout << "  wrote " << path.string() << "\n"; }

// [fig4_quad]
/// Report Fig. 4's subject: a 1 × 3.7 rectangle in camera 1's view whose near edge is 1
/// unit from the eye and whose far edge is 4 units away (ratio of depths 4), carrying 4 × 16
/// checker squares (the 8 × 8 checker texture, repeated).
Mesh perspective_quad() {
    Mesh quad;
    quad.positions = {{-0.5f, -0.45f, 1.0f}, {0.5f, -0.45f, 1.0f},     // near edge, z_world = 1
                      {0.5f, 1.732f, -2.0f}, {-0.5f, 1.732f, -2.0f}};  // far edge, z_world = −2
    quad.uvs = {{0.0f, 0.0f}, {0.5f, 0.0f}, {0.5f, 2.0f}, {0.0f, 2.0f}};
    quad.triangles = {{{{{0, -1, 0}, {1, -1, 1}, {2, -1, 2}}}, 0},
                      {{{{0, -1, 0}, {2, -1, 2}, {3, -1, 3}}}, 0}};
    quad.groups = {{"quad", ""}};
    return quad;
}
// [fig4_quad]

/// The figures' camera and projection: camera 1, perspective, 60° field of view.
struct View {
    glm::mat4 world_to_camera = report_camera(1);
    Projection projection = perspective_fov(60.0f, 1.0f, 0.1f, 100.0f);
};

/// The texture alone (report Figs. 5 and 6): its uv square sampled at every pixel centre
/// of a 400 × 400 image, u to the right and v up.
Image texture_figure(const Texture& texture, const Sampler& sampler) {
    Framebuffer target(400, 400);
    for (int y = 0; y < target.height; ++y)
        for (int x = 0; x < target.width; ++x)
            target.color[target.index(x, y)] =
                sample(texture, {(x + 0.5f) / target.width, 1.0f - (y + 0.5f) / target.height}, sampler);
    return target.to_image();
}

/// Fig. 4: the quad mapped affinely (left) and perspective-correctly (right), unlit.
Image affine_vs_perspective(const Texture& checker, const Sampler& sampler) {
    const View view;
    const Mesh quad = perspective_quad();
    const auto clip = transform_positions(quad, projection_matrix(view.projection) * view.world_to_camera);
    Image figure(800, 400);
    for (int half = 0; half < 2; ++half) {
        RasterOptions options;
        options.interpolation = half == 0 ? Interpolation::affine : Interpolation::perspective;
        Framebuffer target(400, 400);
        target.clear(glm::vec3(0.08f));
        draw_textured_mesh(quad, clip, ProjectionKind::perspective, options, checker, sampler,
                           glm::vec3(1.0f), target, nullptr,
                           [](int, const Fragment&, glm::vec3 albedo) { return albedo; });
        const Image image = target.to_image();
        for (int y = 0; y < 400; ++y)
            for (int x = 0; x < 400; ++x) figure.at(400 * half + x, y) = image.at(x, y);
    }
    return figure;
}

// [lit_render]
/// Renders `mesh` (object space, placed by `model`) textured and lit with per-pixel Phong:
/// `corner_normals[t][k]` is the object-space normal at corner k of triangle t. Faces
/// without uvs get the material's plain grey (albedo 1).
Image render_lit(const Mesh& mesh, const glm::mat4& model,
                 const std::vector<std::array<glm::vec3, 3>>& corner_normals, const Texture& texture,
                 const Sampler& sampler, const Material& material) {
    const View view;
    const glm::mat4 to_camera = view.world_to_camera * model;
    const glm::mat3 to_camera_normal = normal_matrix(to_camera);  // chapter 06: inverse transpose
    std::vector<CameraTriangle> corners(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 p = mesh.positions[mesh.triangles[t].corners[k].position];
            corners[t].position[k] = glm::vec3(to_camera * glm::vec4(p, 1.0f));
            corners[t].normal[k] = to_camera_normal * corner_normals[t][k];
        }
    const Lighting lighting = report_lighting();
    const std::vector<LightInCamera> lights = lights_in_camera(lighting, view.world_to_camera);

    const auto clip = transform_positions(mesh, projection_matrix(view.projection) * to_camera);
    Framebuffer target(400, 400);
    draw_textured_mesh(mesh, clip, ProjectionKind::perspective, RasterOptions{}, texture, sampler,
                       glm::vec3(1.0f), target, nullptr,
                       [&](int t, const Fragment& f, glm::vec3 albedo) {
                           const CameraTriangle& c = corners[static_cast<std::size_t>(t)];
                           return phong_model(material, albedo, interpolate(c.position, f.bary),
                                              safe_normalize(interpolate(c.normal, f.bary)),
                                              lighting.ambient, lights, SpecularModel::phong);
                       });
    return target.to_image();
}
// [lit_render]

/// Each corner's normal: the face's own (a cube has sharp edges) or its vertex's (a smooth
/// surface such as the bunny).
std::vector<std::array<glm::vec3, 3>> corner_normals(const Mesh& mesh, bool smooth) {
    const std::vector<glm::vec3> faces = face_normals(mesh);
    const std::vector<glm::vec3> vertices = smooth ? vertex_normals(mesh, NormalWeighting::area)
                                                   : std::vector<glm::vec3>{};
    std::vector<std::array<glm::vec3, 3>> normals(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            normals[t][k] = smooth ? vertices[mesh.triangles[t].corners[k].position] : faces[t];
    return normals;
}

void write_assets(const fs::path& dir) {
    Stopwatch clock;
    write_png(checker_image(256, 8), dir / "checker.png");
    wrote(dir / "checker.png");
    write_png(marble_image(256), dir / "material1.png");
    wrote(dir / "material1.png");
    write_png(brushed_metal_image(256), dir / "material2.png");
    wrote(dir / "material2.png");
    report_stage("procedural textures", clock.ms(), "checker, marble, brushed metal, 256 x 256");
}

}  // namespace

int main(int argc, char** argv) {
    return run_program("chapter-07", "Chapter 07: textures, affine and perspective-correct; Figs. 4, 5, 6 and 8.",
                       argc, argv, [](Options& cli) {
        const std::string& assets = cli.assets();
        const std::string& out_name = cli.text("out", "DIR", "out/chapter-07", "the folder the pictures go to");
        const std::string& mesh_name = cli.text("mesh", "FILE", "meshes/bunny.obj", "the mesh of the patch figure");
        const std::string& assets_out = cli.text("write-assets", "DIR", "",
                                                 "write checker.png, material1.png and material2.png to DIR and stop");
        const std::string& filter = cli.choice("filter", "bilinear", enum_names<Filter>(), "the texture filter");
        const int& face_count = cli.integer("faces", 72, 1, 1 << 24, "faces of the textured patch on the bunny");
        cli.parse();
        const fs::path out = out_name;
        Sampler sampler;
        sampler.filter = *parse_enum<Filter>(filter);

        if (!assets_out.empty()) {
            write_assets(assets_out);
            return;
        }

        Stopwatch clock;
        const Texture checker = load_texture(find_asset("textures/checker.png", assets));
        const Texture material1 = load_texture(find_asset("textures/material1.png", assets));
        const Texture material2 = load_texture(find_asset("textures/material2.png", assets));
        report_stage("load textures", clock.ms(), "checker, material 1, material 2 (256 x 256)");

        std::vector<std::pair<std::string, Image>> figures;
        clock.restart();
        figures.emplace_back("fig4_affine_vs_perspective.png", affine_vs_perspective(checker, sampler));
        report_stage("fig. 4", clock.ms(), "checker quad, affine | perspective-correct, 800 x 400");

        clock.restart();
        figures.emplace_back("fig5_material1_texture.png", texture_figure(material1, sampler));
        figures.emplace_back("fig6_material2_texture.png", texture_figure(material2, sampler));
        report_stage("figs. 5, 6", clock.ms(), "the two material textures, 400 x 400");

        // [cube]
        clock.restart();
        const Mesh cube = load_obj(find_asset("meshes/cube.obj", assets));
        // Tilted towards the eye and turned, so that the front, the left and the top show.
        const glm::mat4 cube_model = glm::rotate(glm::mat4(1.0f), glm::radians(25.0f), {1, 0, 0}) *
                                     glm::rotate(glm::mat4(1.0f), glm::radians(35.0f), {0, 1, 0});
        figures.emplace_back("cube_textured.png",
                             render_lit(cube, cube_model, corner_normals(cube, false), material1,
                                        sampler, report_material(1)));
        // [cube]
        report_stage("cube", clock.ms(), "all 6 faces textured, material 1, per-pixel Phong");

        // [bunny_patch]
        clock.restart();
        Mesh bunny = load_obj(find_asset(mesh_name, assets));
        normalize_to_unit_radius(bunny, 1.0f);
        bunny.uvs.clear();  // the patch is the only textured part, whatever the file held
        for (Triangle& t : bunny.triangles)
            for (Corner& c : t.corners) c.uv = -1;
        // The vertex nearest to camera 1's eye is visible from it: nothing can be in front.
        const glm::vec3 eye = frame_of(report_camera(1)).origin;
        const std::vector<int> patch = faces_nearest(bunny, nearest_position(bunny, eye), face_count);
        generate_planar_uvs(bunny, patch);
        // [bunny_patch]
        figures.emplace_back("bunny_textured.png",
                             render_lit(bunny, glm::mat4(1.0f), corner_normals(bunny, true),
                                        material1, sampler, report_material(1)));
        report_stage("bunny", clock.ms(),
                     std::to_string(patch.size()) + " of " + std::to_string(bunny.triangles.size()) +
                         " faces textured, material 1, per-pixel Phong");

        clock.restart();
        for (const auto& [name, image] : figures) write_png(image, out / name);
        report_stage("write PNGs", clock.ms(), std::to_string(figures.size()) + " files");
        for (const auto& figure : figures) wrote(out / figure.first);
    });
}
