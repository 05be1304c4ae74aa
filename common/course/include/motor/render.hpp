#pragma once
/// \file render.hpp
/// \brief The whole frame (report sections 6 and 9): a Scene through every stage of
/// chapters 02–07 into a Framebuffer, with counts and times of what each stage did.
///
/// The order of one frame, which is the order of the chapters:
///   model (Euler x, y, z) → world → camera (eq. (1)) → clip → near/far clipping → ÷w →
///   viewport → cull → scan conversion → depth test on 1/z → shading (flat | Gouraud |
///   Phong, material, lights, texture on the faces that carry one) → framebuffer.
/// What is per vertex is done once per vertex: positions and normals are carried to camera
/// space once, the lights once per frame, Gouraud's lighting once per distinct vertex.
/// This is the readable path; it is what any faster renderer is measured against.

#include <string>

#include "motor/error.hpp"
#include "motor/framebuffer.hpp"
#include "motor/raster.hpp"
#include "motor/scene.hpp"
#include "motor/shading.hpp"
#include "motor/texture.hpp"

namespace motor {

/// How a frame is drawn (the scene file gives the defaults: render_options()).
struct RenderOptions {
    ShadingMode shading = ShadingMode::phong;       ///< where the illumination model is evaluated
    SpecularModel specular = SpecularModel::phong;  ///< Phong's or Blinn's highlight
    RasterOptions raster;  ///< interpolation, edge stepping, sub-pixel bits, culling
    Sampler sampler;       ///< texture filter and wrap
    bool textures = true;  ///< false: no face is textured (albedo 1 everywhere)
};

// [lit_color]
/// The illumination model at one point, split by what the albedo (the texel) scales:
/// colour = specular + albedo · scaled. Eqs. (2)–(5) are linear in the albedo — it
/// multiplies κ_A and κ_D but not κ_E, so a texture does not tint the highlight — and two
/// evaluations, with albedo 0 and 1, give both parts. Flat and Gouraud shading light
/// before they know the pixel's texel; this is what lets them texture afterwards.
struct LitColor {
    glm::vec3 specular{0.0f};  ///< the part the albedo does not scale
    glm::vec3 scaled{0.0f};    ///< the ambient and diffuse part, per unit albedo
};

/// The LitColor of a camera-space point with unit normal n, under the context's material
/// and lights (its albedo is not used). `Math` as in illumination().
template <class Math = StandardMath>
LitColor light_point(const ShadingContext& c, const glm::vec3& point, const glm::vec3& n) {
    // BEGIN SOLUTION chapter-08
    const glm::vec3 none =
        illumination<Math>(c.material, glm::vec3(0.0f), point, n, c.ambient_light, c.lights, c.specular);
    const glm::vec3 white =
        illumination<Math>(c.material, glm::vec3(1.0f), point, n, c.ambient_light, c.lights, c.specular);
    return {none, white - none};
    // END SOLUTION
}

/// The colour a LitColor gives a surface of albedo `albedo`.
inline glm::vec3 lit_with(const LitColor& lit, const glm::vec3& albedo) {
    return lit.specular + albedo * lit.scaled;
}
// [lit_color]

/// The options a scene file asks for.
RenderOptions render_options(const Scene& scene);

/// Wall-clock milliseconds of each stage of one frame.
struct StageTimes {
    double clear_ms = 0;  ///< clearing colour and depth
    /// Per vertex: to camera and clip space, normals, lights, Gouraud lighting.
    double vertex_ms = 0;
    double raster_ms = 0;  ///< per triangle and pixel: clip, project, cull, scan, depth test, shade
    double total_ms = 0;   ///< the whole frame
};

/// What one frame did, stage by stage.
struct RenderStats {
    long long triangles_in = 0;  ///< triangles handed to the pipeline
    long long clipped_away = 0;  ///< entirely outside the near or far plane
    long long clipped_cut = 0;   ///< cut by the near or far plane (and still drawn in part)
    long long culled = 0;        ///< back faces dropped (CullMode::back)
    long long degenerate = 0;    ///< zero area on the device (after sub-pixel snapping)
    long long drawn = 0;         ///< scan-converted
    /// Points lit before the pixel loop: vertices (Gouraud) or triangles (flat); 0 for Phong.
    long long vertices_lit = 0;
    long long fragments = 0;  ///< pixel centres covered, over all triangles
    /// Fragments that passed the depth test and were shaded and written.
    long long fragments_shaded = 0;
    long long pixels_covered = 0;  ///< pixels of the image with something drawn
    StageTimes times;              ///< how long each stage took
};

/// Draws the scene as seen by `camera` (an index into scene.cameras) into `target`, which
/// keeps its size (the projection's aspect follows it); clears it to the scene's background
/// first. Throws motor::Error for a camera index out of range or a singular
/// model→camera matrix.
RenderStats render(const Scene& scene, int camera, const RenderOptions& options,
                   Framebuffer& target);

/// The statistics as one line for a program to print.
std::string describe(const RenderStats& stats);

}  // namespace motor
