#pragma once
/// \file normals.hpp
/// \brief Face normals and vertex normals (report section 6.1), the inputs of every
/// shading model from chapter 06 on.
///
/// Conventions: a triangle's front is the side from which its corners run counter-clockwise,
/// and its normal points out of the front (right-handed: (p1 − p0) × (p2 − p0)). Every normal
/// returned here is unit length or, for a degenerate face only, exactly zero; none is NaN.

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "motor/mesh.hpp"

namespace motor {

/// How the faces around a vertex are weighted when their normals are averaged.
enum class NormalWeighting {
    area,   ///< by the face's area: the plain sum of the edge cross products
    angle,  ///< by the face's angle at the vertex: independent of how a polygon was triangulated
};

/// Unit normal of a triangle (counter-clockwise front); (0,0,0) for a degenerate one
/// (zero area, or a non-finite corner).
glm::vec3 face_normal(const std::array<glm::vec3, 3>& p);

/// The centroid of a triangle, (p0 + p1 + p2) / 3: where flat shading lights a face.
inline glm::vec3 face_centroid(const std::array<glm::vec3, 3>& p) {
    return (p[0] + p[1] + p[2]) / 3.0f;
}

/// One face normal per triangle of the mesh, in the order of Mesh::triangles.
std::vector<glm::vec3> face_normals(const Mesh& mesh);

/// The interior angle, in radians (0…π), of triangle `p` at its corner `k` (0, 1 or 2);
/// 0 when an edge at that corner has zero length.
float corner_angle(const std::array<glm::vec3, 3>& p, int k);

/// One unit normal per position; a position no valid face touches gets (0,0,1), and so does
/// one whose faces cancel out (a sheet folded flat). Never NaN.
std::vector<glm::vec3> vertex_normals(const Mesh& mesh, NormalWeighting weighting);

/// True when every corner of every triangle has a normal index (the OBJ gave `vn` everywhere).
bool every_corner_has_normal(const Mesh& mesh);

/// Gives every corner a normal: keeps the OBJ's when every corner has one (unless `recompute`),
/// else stores vertex_normals() in mesh.normals and points each corner's normal at its position's.
void ensure_vertex_normals(Mesh& mesh, NormalWeighting weighting, bool recompute = false);

/// The angle in radians between two non-zero vectors, accurate also for tiny angles
/// (atan2 of |a×b| and a·b, in double precision): how the tests and figures measure normals.
double angle_between(const glm::vec3& a, const glm::vec3& b);

}  // namespace motor
