#pragma once
/// \file reference.hpp
/// \brief The reference renderer: the ground truth every faster way of drawing a scene is
/// measured against.
///
/// It draws the same scene as render() the slow, direct way, sharing none of its
/// arithmetic: double precision throughout; no edge buffer and no incremental stepping —
/// every pixel centre in a triangle's bounding box is tested against the triangle's three
/// edge functions, evaluated afresh, with the top-left rule for centres exactly on an edge;
/// no sub-pixel snapping; weights perspective-correct; the illumination model evaluated
/// at every pixel (Phong shading) with the interpolated, renormalised normal. Textures are
/// sampled with the scene's sampler at the exactly interpolated uv.

#include "motor/framebuffer.hpp"
#include "motor/scene.hpp"

namespace motor {

/// What the reference renderer produced.
struct ReferenceImage {
    Image image;                  ///< 8-bit, clamped and rounded to nearest as Framebuffer::to_image
    std::vector<bool> covered;    ///< per pixel: did any triangle cover its centre
    long long pixels_covered = 0; ///< how many are covered
};

/// Draws `scene` from camera `camera` (index into scene.cameras) at width × height.
/// Throws motor::Error for a camera index out of range.
ReferenceImage render_reference(const Scene& scene, int camera, int width, int height);

}  // namespace motor
