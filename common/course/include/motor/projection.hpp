#pragma once
/// \file projection.hpp
/// \brief Camera space → clip space → device: perspective and orthographic projection,
/// clipping against the near and far planes, the perspective divide and the viewport.

#include <array>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "motor/error.hpp"

namespace motor {

/// The two projections of the report.
enum class ProjectionKind { perspective, orthographic };

/// A projection from camera space to clip space (OpenGL's clip space: −w ≤ x, y, z ≤ w).
struct Projection {
    ProjectionKind kind = ProjectionKind::perspective;  ///< which projection
    float focal = 1.7320508f;  ///< perspective: focal length f of x' = x·f/−z (1/tan(fovy/2))
    float half_height = 1.0f;  ///< orthographic: half the height of the view volume
    float aspect = 1.0f;       ///< width / height of the device
    float near = 0.1f;         ///< distance of the near plane (> 0)
    float far = 100.0f;        ///< distance of the far plane (> near)
};

/// A perspective projection from a vertical field of view in degrees (focal length
/// f = 1/tan(fovy/2)). Throws motor::Error unless 0 < fovy < 180, aspect > 0 and
/// 0 < near < far, all finite.
Projection perspective_fov(float fovy_degrees, float aspect, float near, float far);

/// An orthographic projection whose view volume is 2·half_height tall and
/// 2·half_height·aspect wide. Throws motor::Error unless half_height > 0, aspect > 0 and
/// 0 < near < far, all finite.
Projection orthographic(float half_height, float aspect, float near, float far);

/// The 4×4 camera→clip matrix; equals glm::perspective / glm::ortho for the same values.
glm::mat4 projection_matrix(const Projection& projection);

/// The report's perspective projection of one camera-space point onto the image plane:
/// x' = x·f/−z, y' = y·f/−z (before the viewport; NDC x is x'/aspect). Undefined for z ≥ 0.
glm::vec2 project_point(const glm::vec3& camera_point, float focal);

/// A corner of a clipped polygon: its clip-space position and its barycentric weights on
/// the original triangle, so every attribute of the triangle can be interpolated after
/// clipping without the clipper knowing what the attributes are.
struct ClipVertex {
    glm::vec4 clip;  ///< clip-space position
    glm::vec3 bary;  ///< weights of the original triangle's corners 0, 1, 2 (sum 1)
};

/// A convex polygon of at most 5 corners (a triangle cut by two planes).
struct ClippedPolygon {
    std::array<ClipVertex, 5> corners;  ///< the first `count` are valid, in order
    int count = 0;                      ///< 0 (nothing visible), or 3 to 5
};

/// Smallest w a clipped corner may have. Inside the near plane of a perspective projection
/// w ≥ near, and an orthographic one has w = 1, so this only matters for clip coordinates
/// that no projection matrix makes (the line z = w = 0, where the divide is 0/0).
inline constexpr float min_clip_w = 1e-30f;

/// Cuts a clip-space triangle by the near plane (z ≥ −w) and the far plane (z ≤ w).
/// A corner behind the eye never survives; a triangle crossing a plane is cut, not dropped.
/// Every corner of the result satisfies −w ≤ z ≤ w and w ≥ min_clip_w exactly, so the
/// perspective divide of every corner is finite. A cut corner is computed in double
/// precision from the edge's inside end, so two triangles sharing an edge get the same
/// corner bit for bit (no crack along the cut). A corner that is not finite gives an empty
/// polygon, and so does a triangle that reaches the line z = w = 0.
/// x and y are not clipped: the rasterizer clamps to the device, which is exact.
ClippedPolygon clip_triangle(const std::array<glm::vec4, 3>& clip);

/// The same for clip coordinates made by `projection`. For a perspective one, a corner far
/// off (|w| more than 4096 times the plane's distance) is measured against the near and far
/// planes from its w, which is exact, rather than from z + w, which a float z of its size
/// cannot resolve: a triangle of extent 1e9 around a near plane of 0.01 is cut where it
/// should be (tests/stress/near_plane_test.cpp), where z + w clipped away every triangle of
/// extent 1e8 times the near distance. Ordinary triangles are cut bit for bit as above.
ClippedPolygon clip_triangle(const std::array<glm::vec4, 3>& clip, const Projection& projection);

/// True when a clip-space point is inside the whole view volume: −w ≤ x, y, z ≤ w, w > 0.
bool in_view_volume(const glm::vec4& clip);

/// The device: width × height pixels, origin at the top-left corner, y growing downward
/// (report Fig. 1). Pixel (i, j) covers [i, i+1) × [j, j+1); its centre is (i+½, j+½).
struct Viewport {
    int width = 400;   ///< pixels per row
    int height = 400;  ///< rows
};

/// A vertex on the device, ready for scan conversion.
struct ScreenVertex {
    float x = 0;      ///< device x in pixels (0 at the left edge)
    float y = 0;      ///< device y in pixels (0 at the top edge, growing downward)
    float depth = 0;  ///< depth key, affine on the screen, larger = nearer: 1/z for perspective
    float inv_w = 1;  ///< 1/w, for perspective-correct interpolation (1 for orthographic)
};

/// Perspective divide and viewport: NDC (−1..1, y up) to device pixels (y down):
/// x_d = (x_ndc + 1)·width/2, y_d = (1 − y_ndc)·height/2, so NDC (−1, 1) is the device's
/// top-left corner (0, 0) and NDC (1, −1) its bottom-right corner (width, height), exactly.
/// The depth key is 1/w (the report's 1/z: w = −z for a perspective projection) and
/// −z_ndc for an orthographic one, where 1/z would not be affine on the screen.
/// `clip.w` must be positive (clip_triangle guarantees it). Inline: the fast renderer's vertex loop
/// calls it too.
// [to_screen]
inline ScreenVertex to_screen(const glm::vec4& clip, const Viewport& viewport, ProjectionKind kind) {
    // BEGIN SOLUTION chapter-03
    // Divided, not multiplied by 1/w, so that x = ±w lands exactly on ±1.
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    ScreenVertex v;
    v.x = (ndc.x + 1.0f) * 0.5f * static_cast<float>(viewport.width);
    v.y = (1.0f - ndc.y) * 0.5f * static_cast<float>(viewport.height);  // y down
    v.inv_w = 1.0f / clip.w;
    v.depth = kind == ProjectionKind::perspective ? v.inv_w : -ndc.z;
    return v;
    // END SOLUTION
}
// [to_screen]

}  // namespace motor
