#include "motor/render.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "motor/error.hpp"
#include "motor/normals.hpp"
#include "motor/projection.hpp"
#include "motor/stopwatch.hpp"
#include "motor/transform.hpp"

namespace motor {

RenderOptions render_options(const Scene& scene) {
    RenderOptions options;
    options.shading = scene.shading;
    options.specular = scene.specular;
    options.raster.interpolation = scene.interpolation;
    options.raster.cull = scene.cull;
    options.sampler = scene.sampler;
    return options;
}

namespace {

// [object_in_camera]
/// One object's vertices for one frame, each computed once.
struct ObjectInCamera {
    std::vector<glm::vec3> position;  ///< per mesh position: camera space
    std::vector<glm::vec4> clip;      ///< per mesh position: clip space
    std::vector<glm::vec3> normal;    ///< per mesh normal: camera space, unit
    std::vector<LitColor> lit;        ///< Gouraud only: per shading vertex
};

ObjectInCamera object_in_camera(const SceneObject& object, const glm::mat4& world_to_camera,
                                const glm::mat4& camera_to_clip, const ShadingContext& context,
                                ShadingMode shading) {
    // BEGIN SOLUTION chapter-08
    const glm::mat4 model_to_camera =
        world_to_camera * model_matrix(object.rotation, object.translation, object.turn_y);
    const glm::mat3 normal_to_camera = normal_matrix(model_to_camera);  // inverse transpose
    const Mesh& mesh = object.mesh;
    ObjectInCamera o;
    o.position.resize(mesh.positions.size());
    o.clip.resize(mesh.positions.size());
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const glm::vec4 p = model_to_camera * glm::vec4(mesh.positions[i], 1.0f);
        o.position[i] = glm::vec3(p);
        o.clip[i] = camera_to_clip * p;
    }
    o.normal.resize(mesh.normals.size());
    for (std::size_t i = 0; i < mesh.normals.size(); ++i)
        o.normal[i] = safe_normalize(normal_to_camera * mesh.normals[i]);
    if (shading == ShadingMode::gouraud) {
        o.lit.resize(object.vertices.size());
        for (std::size_t v = 0; v < object.vertices.size(); ++v)
            o.lit[v] = light_point(context, o.position[object.vertices[v].position],
                                   o.normal[object.vertices[v].normal]);
    }
    return o;
    // END SOLUTION
}
// [object_in_camera]


/// Draws one object; per triangle: the triangle stage (clip, project, cull), counted, then
/// what its pixels share, then scan; per pixel: depth test, shade.
void draw_object(const SceneObject& object, const ObjectInCamera& o, const ShadingContext& context,
                 const Texture* texture, const Projection& projection, const RenderOptions& options,
                 Framebuffer& target, RenderStats& stats) {
    // BEGIN SOLUTION chapter-08
    const Mesh& mesh = object.mesh;
    const Viewport viewport{target.width, target.height};
    EdgeBuffer edges;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        ++stats.triangles_in;
        const Triangle& triangle = mesh.triangles[t];
        const auto& c = triangle.corners;
        const std::array<glm::vec4, 3> clip{o.clip[c[0].position], o.clip[c[1].position],
                                            o.clip[c[2].position]};

        // [triangle_stages]
        ScreenPolygon polygon;
        const TriangleOutcome outcome =
            clip_project_cull(clip, projection, viewport, options.raster, polygon);
        if (outcome.cut) ++stats.clipped_cut;
        switch (outcome.fate) {
            case TriangleFate::clipped_away: ++stats.clipped_away; continue;
            case TriangleFate::degenerate: ++stats.degenerate; continue;
            case TriangleFate::culled: ++stats.culled; continue;
            case TriangleFate::drawn: ++stats.drawn; break;
        }
        // [triangle_stages]

        // What the pixels of this triangle share, gathered once.
        const std::array<glm::vec3, 3> position{
            o.position[c[0].position], o.position[c[1].position], o.position[c[2].position]};
        const bool textured = texture != nullptr && carries_texture(triangle);
        std::array<glm::vec2, 3> uv{};
        if (textured) uv = triangle_uvs(mesh, triangle);
        LitColor face;                                  // flat
        std::array<glm::vec3, 3> specular{}, scaled{};  // Gouraud, per corner
        std::array<glm::vec3, 3> normal{};              // Phong, per corner
        switch (options.shading) {
            case ShadingMode::flat:  // once per triangle: its centroid, its face normal
                face = light_point(context, face_centroid(position), face_normal(position));
                ++stats.vertices_lit;
                break;
            case ShadingMode::gouraud:  // already lit per vertex; only looked up here
                for (int k = 0; k < 3; ++k) {
                    const LitColor& lit = o.lit[object.triangle_vertices[t][k]];
                    specular[k] = lit.specular;
                    scaled[k] = lit.scaled;
                }
                break;
            case ShadingMode::phong:
                for (int k = 0; k < 3; ++k) normal[k] = o.normal[c[k].normal];
                break;
        }

        // [pixel_stage]
        auto shade = [&](const Fragment& f) {
            ++stats.fragments;
            if (!target.depth_test(f.x, f.y, f.depth)) return;
            ++stats.fragments_shaded;
            const glm::vec3 albedo =
                textured ? sample(*texture, interpolate_uv(uv, f.bary), options.sampler)
                         : glm::vec3(1.0f);
            glm::vec3 color;
            switch (options.shading) {
                case ShadingMode::flat:
                    color = lit_with(face, albedo);
                    break;
                case ShadingMode::gouraud:
                    color = lit_with({interpolate(specular, f.bary), interpolate(scaled, f.bary)},
                                     albedo);
                    break;
                case ShadingMode::phong:
                    color = phong_model(context.material, albedo, interpolate(position, f.bary),
                                        safe_normalize(interpolate(normal, f.bary)),
                                        context.ambient_light, context.lights, context.specular);
                    break;
            }
            target.color[target.index(f.x, f.y)] = glm::clamp(color, 0.0f, 1.0f);
        };
        // [pixel_stage]

        scan_polygon(polygon, viewport, options.raster, edges, shade);
    }
    // END SOLUTION
}

}  // namespace

// [render]
RenderStats render(const Scene& scene, int camera, const RenderOptions& options,
                   Framebuffer& target) {
    if (camera < 0 || camera >= static_cast<int>(scene.cameras.size()))
        throw Error(scene.file, "no camera " + std::to_string(camera + 1) + " (the scene has " +
                                    std::to_string(scene.cameras.size()) + ")");
    RenderStats stats;
    const Stopwatch frame;
    Stopwatch stage;
    target.clear(scene.background);
    stats.times.clear_ms = stage.ms();

    const SceneCamera& cam = scene.cameras[static_cast<std::size_t>(camera)];
    Projection projection = cam.projection;
    projection.aspect = static_cast<float>(target.width) / static_cast<float>(target.height);
    const glm::mat4 camera_to_clip = projection_matrix(projection);
    // The lights move to camera space once per frame; lights that are off are left out here.
    const std::vector<LightInCamera> lights = lights_in_camera(scene.lighting, cam.world_to_camera);

    for (const SceneObject& object : scene.objects) {
        const SceneMaterial& material = scene.materials[static_cast<std::size_t>(object.material)];
        const ShadingContext context{material.material, glm::vec3(1.0f), scene.lighting.ambient,
                                     lights, options.specular};
        stage.restart();
        const ObjectInCamera o =
            object_in_camera(object, cam.world_to_camera, camera_to_clip, context, options.shading);
        if (options.shading == ShadingMode::gouraud)
            stats.vertices_lit += static_cast<long long>(o.lit.size());
        stats.times.vertex_ms += stage.ms();

        stage.restart();
        const Texture* texture =
            options.textures && material.texture ? &*material.texture : nullptr;
        draw_object(object, o, context, texture, projection, options, target, stats);
        stats.times.raster_ms += stage.ms();
    }
    for (const float d : target.depth)
        if (d != -std::numeric_limits<float>::infinity()) ++stats.pixels_covered;
    stats.times.total_ms = frame.ms();
    return stats;
}
// [render]

std::string describe(const RenderStats& s) {
    std::ostringstream out;
    out << "triangles " << s.triangles_in << " in, " << s.clipped_away << " clipped away, "
        << s.clipped_cut << " cut, " << s.culled << " culled, " << s.degenerate << " degenerate, "
        << s.drawn << " drawn; " << s.vertices_lit << " lit before the pixels; fragments "
        << s.fragments << ", shaded " << s.fragments_shaded << "; pixels covered "
        << s.pixels_covered;
    return out.str();
}

}  // namespace motor
