#pragma once
/// \file pipeline.hpp
/// \brief One mesh through the stages of chapters 02–04: transform every position once,
/// then clip, project and scan-convert every triangle, handing each covered pixel to the
/// caller's shading code together with the index of its triangle.

#include <span>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "motor/mesh.hpp"
#include "motor/raster.hpp"

namespace motor {

/// Every position of the mesh in clip space: model_to_clip · (p, 1).
std::vector<glm::vec4> transform_positions(const Mesh& mesh, const glm::mat4& model_to_clip);

/// Draws every triangle of `mesh`, whose positions are already in clip space (`clip`, from
/// transform_positions), through the triangle stage (draw_triangle), calling
/// `shade(int triangle, const Fragment& fragment)` for each pixel centre a triangle covers.
/// The depth test is the shading code's to do, so that a chapter can show what happens
/// without it. Returns how many triangles met each fate.
template <class Shade>
TriangleCounts draw_mesh(const Mesh& mesh, std::span<const glm::vec4> clip, ProjectionKind kind,
                         const Viewport& viewport, const RasterOptions& options, Shade&& shade) {
    EdgeBuffer edges;
    TriangleCounts counts;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const auto& c = mesh.triangles[t].corners;
        const int index = static_cast<int>(t);
        counts.add(draw_triangle({clip[c[0].position], clip[c[1].position], clip[c[2].position]}, kind,
                                 viewport, options, edges,
                                 [&](const Fragment& fragment) { shade(index, fragment); }));
    }
    return counts;
}

}  // namespace motor
