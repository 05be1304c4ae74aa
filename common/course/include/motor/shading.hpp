#pragma once
/// \file shading.hpp
/// \brief The Phong illumination model (report section 5, eqs. (2)–(5), corrected), the
/// report's materials and lights (section 5.1), and flat, Gouraud and Phong shading of a mesh.
///
/// All lighting is done in camera space, where the eye is at the origin: positions and
/// normals are taken there once per draw, and so are the lights.

#include <array>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "motor/error.hpp"
#include "motor/framebuffer.hpp"
#include "motor/mesh.hpp"
#include "motor/projection.hpp"
#include "motor/raster.hpp"

namespace motor {

/// The reflection coefficients of a surface, per RGB channel, and its shininess ρ.
struct Material {
    glm::vec3 ambient;   ///< κ_A of eq. (2)
    glm::vec3 diffuse;   ///< κ_D of eq. (3)
    glm::vec3 specular;  ///< κ_E of eqs. (4)–(5)
    float shininess;     ///< ρ: the larger, the smaller and sharper the highlight
};

/// The report's material 1 or 2 (section 5.1; grey, the same value in R, G and B);
/// throws motor::Error for any other number.
Material report_material(int which);

/// A point light in world space. Its radiance is color × intensity, used for both the
/// diffuse and the specular term (the report's Λ_D and Λ_E).
struct Light {
    std::string name;           ///< what the programs print, e.g. "white"
    glm::vec3 position;         ///< world space
    glm::vec3 color{1.0f};      ///< RGB colour
    float intensity = 1.0f;     ///< scales the colour
    bool on = true;             ///< a light that is off contributes nothing and costs nothing
};

/// The lights of a scene: the ambient light Λ_A and any number of point lights.
struct Lighting {
    glm::vec3 ambient{1.0f};    ///< Λ_A of eq. (2)
    std::vector<Light> lights;  ///< point lights, each on or off
};

/// The report's scene lighting: white light at (2,2,2), blue (0,0,1) at (−2,0,1), ambient
/// white, every intensity 1, both lights on.
Lighting report_lighting();

/// Which specular term.
enum class SpecularModel {
    phong,        ///< max(o·r, 0)^ρ with r = 2(n·l)n − l, the mirror direction of l about n
    blinn_phong,  ///< max(n·h, 0)^ρ with h = normalize(l + o), the half vector
};

/// Where the illumination model is evaluated.
enum class ShadingMode {
    flat,     ///< once per triangle, at its centroid, with its face normal
    gouraud,  ///< at the corners with their vertex normals; the colours are interpolated
    phong,    ///< at every pixel, with the interpolated, renormalised normal and position
};

/// A light as the shading loop wants it: camera-space position, colour × intensity; only lights that are on.
struct LightInCamera {
    glm::vec3 position;  ///< camera space
    glm::vec3 radiance;  ///< color × intensity
};

/// The lights that are on, moved to camera space, in the order of `lighting.lights`.
std::vector<LightInCamera> lights_in_camera(const Lighting& lighting, const glm::mat4& world_to_camera);

/// `v` scaled to unit length, or (0,0,0) when its length is zero (or not finite), where
/// glm::normalize would return NaN.
inline glm::vec3 safe_normalize(const glm::vec3& v) {
    const float length_squared = glm::dot(v, v);
    const bool has_length = length_squared > 0.0f && std::isfinite(length_squared);
    // Selects, not a branch, so that a vector loop can inline it (the quotients are
    // discarded where there is no length).
    const float length = std::sqrt(length_squared);
    return {has_length ? v.x / length : 0.0f, has_length ? v.y / length : 0.0f, has_length ? v.z / length : 0.0f};
}

/// The square roots and powers the illumination model takes: std::sqrt (through
/// safe_normalize) and std::pow. The model is written once, as a template on this, so that a
/// renderer built for speed evaluates the very same formula with cheaper approximations of
/// the two; the course only ever uses this one.
struct StandardMath {
    /// safe_normalize().
    static glm::vec3 normalize(const glm::vec3& v) { return safe_normalize(v); }
    /// x^p.
    static float pow(float x, float p) { return std::pow(x, p); }
};

// [phong_model]
/// Eq. (2), the ambient term: κ_A·albedo·Λ_A.
inline glm::vec3 ambient_term(const Material& m, const glm::vec3& albedo, const glm::vec3& ambient_light) {
    // BEGIN SOLUTION chapter-06
    return m.ambient * albedo * ambient_light;
    // END SOLUTION
}

/// o, the unit vector from a camera-space point towards the eye (at the origin); (0,0,0)
/// when the eye is at the point.
template <class Math = StandardMath>
inline glm::vec3 view_direction(const glm::vec3& point) {
    // BEGIN SOLUTION chapter-06
    return Math::normalize(-point);
    // END SOLUTION
}

/// l, the unit vector from a camera-space point towards a light; (0,0,0) when the light is
/// at the point.
template <class Math = StandardMath>
inline glm::vec3 light_direction(const glm::vec3& light_position, const glm::vec3& point) {
    // BEGIN SOLUTION chapter-06
    return Math::normalize(light_position - point);
    // END SOLUTION
}

/// Eq. (3), the diffuse term of one light of radiance L: κ_D·albedo·L·(n·l), for n·l > 0.
inline glm::vec3 diffuse_term(const Material& m, const glm::vec3& albedo, const glm::vec3& radiance,
                              float n_dot_l) {
    // BEGIN SOLUTION chapter-06
    return m.diffuse * albedo * radiance * n_dot_l;
    // END SOLUTION
}

/// The cosine the highlight raises to ρ: o·r with r = 2(n·l)n − l, l mirrored about n
/// (Phong), or n·h with h = normalize(l + o), the half vector (Blinn-Phong).
template <class Math = StandardMath>
inline float specular_cosine(SpecularModel model, const glm::vec3& n, const glm::vec3& l, const glm::vec3& o,
                             float n_dot_l) {
    // BEGIN SOLUTION chapter-06
    if (model == SpecularModel::phong) {
        const glm::vec3 r = 2.0f * n_dot_l * n - l;  // l mirrored about n
        return glm::dot(o, r);
    }
    return glm::dot(n, Math::normalize(l + o));  // Blinn's half vector
    // END SOLUTION
}

/// Eqs. (4)–(5), the specular term of one light of radiance L: κ_E·L·cosine^ρ, for a
/// cosine > 0 (the albedo does not tint a highlight).
template <class Math = StandardMath>
inline glm::vec3 specular_term(const Material& m, const glm::vec3& radiance, float cosine) {
    // BEGIN SOLUTION chapter-06
    return m.specular * radiance * Math::pow(cosine, m.shininess);
    // END SOLUTION
}

/// Eqs. (2)–(5) at a camera-space point (the eye is at the origin, o = normalize(−point)); n must be unit;
/// `albedo` multiplies the ambient and diffuse coefficients (a texel, or (1,1,1)).
/// colour = ka·albedo·Λ_A + Σ_lights [ kd·albedo·L·max(n·l,0) + ks·L·max(o·r,0)^ρ ],  r = 2(n·l)n − l
/// (Blinn-Phong: (n·h)^ρ, h = normalize(l+o)); the specular term is 0 where n·l ≤ 0. Not clamped
/// (the framebuffer clamps when it makes the 8-bit image).
/// A light at the point itself (l of zero length) adds nothing; an eye at the point (o of
/// zero length) sees no highlight; a zero n gets the ambient term only. None gives NaN.
/// `Math` gives the square roots and powers (StandardMath: std::sqrt and std::pow).
template <class Math = StandardMath>
glm::vec3 illumination(const Material& m, const glm::vec3& albedo, const glm::vec3& point, const glm::vec3& n,
                       const glm::vec3& ambient_light, std::span<const LightInCamera> lights, SpecularModel model) {
    // BEGIN SOLUTION chapter-06
    glm::vec3 color = ambient_term(m, albedo, ambient_light);
    const glm::vec3 o = view_direction<Math>(point);
    const bool has_view_direction = glm::dot(o, o) > 0.0f;  // false: eye at the point
    for (const LightInCamera& light : lights) {
        const glm::vec3 l = light_direction<Math>(light.position, point);
        const float n_dot_l = glm::dot(n, l);
        if (!(n_dot_l > 0.0f)) continue;  // lit from behind or grazing: neither term
        color += diffuse_term(m, albedo, light.radiance, n_dot_l);
        if (!has_view_direction) continue;
        const float cosine = specular_cosine<Math>(model, n, l, o, n_dot_l);
        if (cosine > 0.0f) color += specular_term<Math>(m, light.radiance, cosine);
    }
    return color;
    // END SOLUTION
}
// [phong_model]

/// illumination() with StandardMath: the model as the course evaluates it.
glm::vec3 phong_model(const Material& m, const glm::vec3& albedo, const glm::vec3& point, const glm::vec3& n,
                      const glm::vec3& ambient_light, std::span<const LightInCamera> lights, SpecularModel model);

/// Everything the illumination model needs besides the point and its normal.
struct ShadingContext {
    Material material;                  ///< the surface
    glm::vec3 albedo{1.0f};             ///< multiplies κ_A and κ_D (a texel in chapter 07)
    glm::vec3 ambient_light{1.0f};      ///< Λ_A
    std::vector<LightInCamera> lights;  ///< lights that are on, camera space
    SpecularModel specular = SpecularModel::phong;  ///< which specular term
};

/// phong_model() with the context's material, lights and specular model.
inline glm::vec3 shade_point(const ShadingContext& c, const glm::vec3& point, const glm::vec3& n) {
    return phong_model(c.material, c.albedo, point, n, c.ambient_light, c.lights, c.specular);
}

/// Blends three corner values with barycentric weights: v₀·b.x + v₁·b.y + v₂·b.z.
inline glm::vec3 interpolate(const std::array<glm::vec3, 3>& v, const glm::vec3& bary) {
    return v[0] * bary.x + v[1] * bary.y + v[2] * bary.z;
}

/// One triangle's corners in camera space: positions and (not necessarily unit) normals.
struct CameraTriangle {
    std::array<glm::vec3, 3> position;  ///< camera-space positions
    std::array<glm::vec3, 3> normal;    ///< camera-space vertex normals
};

/// Every triangle of `mesh` (positions in world space) with its corners in camera space:
/// positions by `world_to_camera`, normals by normal_matrix(world_to_camera), not
/// renormalised. Corners without a normal get (0,0,0).
std::vector<CameraTriangle> camera_triangles(const Mesh& mesh, const glm::mat4& world_to_camera);

/// Gouraud, per vertex: the illumination model at each corner, with the corner's normal
/// renormalised.
std::array<glm::vec3, 3> gouraud_corner_colors(const ShadingContext& context, const CameraTriangle& t);

// [interpolation]
/// Gouraud, per pixel: the corner colours blended with the fragment's weights.
inline glm::vec3 gouraud_fragment(const std::array<glm::vec3, 3>& corner_colors, const glm::vec3& bary) {
    return interpolate(corner_colors, bary);
}

/// Phong, per pixel: position and normal interpolated with the fragment's weights, the
/// normal renormalised, then the illumination model evaluated there.
inline glm::vec3 phong_fragment(const ShadingContext& context, const CameraTriangle& t, const glm::vec3& bary) {
    return shade_point(context, interpolate(t.position, bary), safe_normalize(interpolate(t.normal, bary)));
}
// [interpolation]

/// How a lit mesh is drawn.
struct ShadingOptions {
    ShadingMode mode = ShadingMode::phong;          ///< flat, Gouraud or Phong
    SpecularModel specular = SpecularModel::phong;  ///< Phong's or Blinn's highlight
    glm::vec3 albedo{1.0f};                         ///< surface colour factor (no texture yet)
    RasterOptions raster;                           ///< scan conversion settings
};

/// The matrix that carries normals through `m` (its upper 3×3): the inverse transpose, which
/// keeps a normal perpendicular to its surface even when the block is not a rotation (non-
/// uniform scale, shear, or the report's printed camera 2, which is not quite orthonormal).
/// Throws motor::Error when the block is singular.
glm::mat3 normal_matrix(const glm::mat4& m);

/// Draws `mesh` (positions in world space) lit by `lighting`, with depth test, into `target`.
/// Normals go to camera space by normal_matrix(world_to_camera). Gouraud and Phong need a normal at every corner
/// (ensure_vertex_normals()); flat uses face normals. Throws motor::Error when a needed
/// normal is missing or the matrix is singular.
void draw_lit_mesh(const Mesh& mesh, const Material& material, const Lighting& lighting,
                   const glm::mat4& world_to_camera, const Projection& projection,
                   const ShadingOptions& options, Framebuffer& target);

}  // namespace motor
