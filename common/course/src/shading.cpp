#include "motor/shading.hpp"

#include <cmath>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/matrix.hpp>

#include "motor/error.hpp"
#include "motor/normals.hpp"
#include "motor/pipeline.hpp"
#include "motor/report.hpp"

namespace motor {

Material report_material(int which) {
    // The numbers live in report.hpp, with the rest of the report's scene.
    const ReportScene scene = report_scene();
    if (which < 1 || which > static_cast<int>(scene.materials.size()))
        throw Error("", "no material " + std::to_string(which) + " in the report (1 or 2)");
    const ReportMaterial& m = scene.materials[static_cast<std::size_t>(which - 1)];
    return {glm::vec3(m.ambient), glm::vec3(m.diffuse), glm::vec3(m.specular), m.shininess};
}

Lighting report_lighting() {
    // The numbers live in report.hpp, shared with every chapter that draws the report's scene.
    const ReportScene scene = report_scene();
    Lighting lighting;
    lighting.ambient = scene.ambient;
    for (const ReportLight& light : scene.lights)
        lighting.lights.push_back({std::string(light.name), light.position, light.color, 1.0f, light.starts_on});
    return lighting;
}

std::vector<LightInCamera> lights_in_camera(const Lighting& lighting, const glm::mat4& world_to_camera) {
    // BEGIN SOLUTION chapter-06
    std::vector<LightInCamera> lights;
    for (const Light& light : lighting.lights) {
        if (!light.on) continue;  // off costs nothing: it never reaches the pixel loop
        lights.push_back({glm::vec3(world_to_camera * glm::vec4(light.position, 1.0f)),
                          light.color * light.intensity});
    }
    return lights;
    // END SOLUTION
}

glm::vec3 phong_model(const Material& m, const glm::vec3& albedo, const glm::vec3& point, const glm::vec3& n,
                      const glm::vec3& ambient_light, std::span<const LightInCamera> lights, SpecularModel model) {
    return illumination<StandardMath>(m, albedo, point, n, ambient_light, lights, model);
}

std::array<glm::vec3, 3> gouraud_corner_colors(const ShadingContext& context, const CameraTriangle& t) {
    // BEGIN SOLUTION chapter-06
    std::array<glm::vec3, 3> colors;
    for (int k = 0; k < 3; ++k)
        colors[k] = shade_point(context, t.position[k], safe_normalize(t.normal[k]));
    return colors;
    // END SOLUTION
}

glm::mat3 normal_matrix(const glm::mat4& m) {
    // BEGIN SOLUTION chapter-06
    const glm::mat3 block(m);
    const float det = glm::determinant(block);
    if (!std::isfinite(det) || det == 0.0f)
        throw Error("", "the matrix is singular: normals cannot be carried through it");
    return glm::inverseTranspose(block);
    // END SOLUTION
}

std::vector<CameraTriangle> camera_triangles(const Mesh& mesh, const glm::mat4& world_to_camera) {
    // BEGIN SOLUTION chapter-06
    std::vector<glm::vec3> positions(mesh.positions.size()), normals(mesh.normals.size());
    for (std::size_t i = 0; i < positions.size(); ++i)
        positions[i] = glm::vec3(world_to_camera * glm::vec4(mesh.positions[i], 1.0f));
    if (!normals.empty()) {
        const glm::mat3 to_camera = normal_matrix(world_to_camera);
        for (std::size_t i = 0; i < normals.size(); ++i) normals[i] = to_camera * mesh.normals[i];
    }
    const int normal_count = static_cast<int>(normals.size());
    std::vector<CameraTriangle> triangles(mesh.triangles.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const Corner& c = mesh.triangles[t].corners[k];
            triangles[t].position[k] = positions[c.position];
            const bool has_normal = c.normal >= 0 && c.normal < normal_count;
            triangles[t].normal[k] = has_normal ? normals[c.normal] : glm::vec3(0.0f);
        }
    return triangles;
    // END SOLUTION
}

namespace {

/// Draws with `color_of(triangle, fragment)` giving each visible pixel its colour.
template <class ColorOf>
void draw_with(const Mesh& mesh, const std::vector<glm::vec4>& clip, const Projection& projection,
               const RasterOptions& raster, Framebuffer& target, ColorOf&& color_of) {
    const Viewport viewport{target.width, target.height};
    draw_mesh(mesh, clip, projection.kind, viewport, raster, [&](int triangle, const Fragment& f) {
        if (target.depth_test(f.x, f.y, f.depth)) target.color[target.index(f.x, f.y)] = color_of(triangle, f);
    });
}

}  // namespace

void draw_lit_mesh(const Mesh& mesh, const Material& material, const Lighting& lighting,
                   const glm::mat4& world_to_camera, const Projection& projection,
                   const ShadingOptions& options, Framebuffer& target) {
    const bool smooth = options.mode != ShadingMode::flat;
    if (smooth && !every_corner_has_normal(mesh))
        throw Error("", "Gouraud and Phong shading need a normal at every corner "
                        "(call ensure_vertex_normals first)");
    const ShadingContext context{material, options.albedo, lighting.ambient,
                                 lights_in_camera(lighting, world_to_camera), options.specular};

    // BEGIN SOLUTION chapter-06
    // Camera space once per draw; clip space from the same matrices.
    const std::vector<CameraTriangle> triangles = camera_triangles(mesh, world_to_camera);
    const std::vector<glm::vec4> clip = transform_positions(mesh, projection_matrix(projection) * world_to_camera);

    // [shading_modes]
    switch (options.mode) {
    case ShadingMode::flat: {
        std::vector<glm::vec3> face_color(triangles.size());
        for (std::size_t t = 0; t < triangles.size(); ++t) {
            const auto& p = triangles[t].position;
            face_color[t] = shade_point(context, face_centroid(p), face_normal(p));
        }
        draw_with(mesh, clip, projection, options.raster, target,
                  [&](int t, const Fragment&) { return face_color[t]; });
        break;
    }
    case ShadingMode::gouraud: {
        std::vector<std::array<glm::vec3, 3>> corner_color(triangles.size());
        for (std::size_t t = 0; t < triangles.size(); ++t)
            corner_color[t] = gouraud_corner_colors(context, triangles[t]);
        draw_with(mesh, clip, projection, options.raster, target,
                  [&](int t, const Fragment& f) { return gouraud_fragment(corner_color[t], f.bary); });
        break;
    }
    case ShadingMode::phong:
        draw_with(mesh, clip, projection, options.raster, target,
                  [&](int t, const Fragment& f) { return phong_fragment(context, triangles[t], f.bary); });
        break;
    }
    // END SOLUTION
    // [shading_modes]
}

}  // namespace motor
