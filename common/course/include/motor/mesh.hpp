#pragma once
/// \file mesh.hpp
/// \brief The triangle mesh every chapter draws: plain arrays, indexed per corner.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace motor {

/// One corner of a triangle: indices into Mesh::positions, Mesh::normals and Mesh::uvs.
/// A corner without a normal or a uv has -1 there (OBJ allows `v`, `v/vt`, `v//vn`, `v/vt/vn`).
struct Corner {
    int position = -1;  ///< index into Mesh::positions, always valid in a loaded mesh
    int normal = -1;    ///< index into Mesh::normals, or -1
    int uv = -1;        ///< index into Mesh::uvs, or -1
};

/// A triangle: three corners in counter-clockwise order seen from its front, and its group.
struct Triangle {
    std::array<Corner, 3> corners;  ///< counter-clockwise seen from the front
    int group = 0;                  ///< index into Mesh::groups
};

/// A named run of faces (OBJ `g`/`o`), with the material name its faces asked for (`usemtl`).
struct Group {
    std::string name;      ///< the group or object name, "" when the file gave none
    std::string material;  ///< the `usemtl` name, "" when none
};

/// An indexed triangle mesh. Positions, normals and uvs are independent arrays, as in OBJ,
/// so a cube can share 8 positions among faces whose corners have different normals and uvs.
struct Mesh {
    std::vector<glm::vec3> positions;  ///< object-space positions
    std::vector<glm::vec3> normals;    ///< unit normals, possibly empty
    std::vector<glm::vec2> uvs;        ///< texture coordinates, possibly empty
    std::vector<Triangle> triangles;   ///< the faces, polygons already triangulated
    std::vector<Group> groups;         ///< at least one group when there are triangles
};

/// An axis-aligned box; empty (min > max) when it holds no point.
struct Bounds {
    glm::vec3 min{1e30f};   ///< smallest x, y, z
    glm::vec3 max{-1e30f};  ///< largest x, y, z
};

/// Smallest box around every position of the mesh.
Bounds bounds(const Mesh& mesh);

/// The three positions of a triangle.
std::array<glm::vec3, 3> triangle_positions(const Mesh& mesh, const Triangle& triangle);

/// Twice the area of a triangle in object space (the length of its edge cross product).
float double_area(const std::array<glm::vec3, 3>& p);

/// What chapter 01's program prints about a mesh.
struct MeshStats {
    std::size_t vertices = 0;          ///< positions
    std::size_t triangles = 0;         ///< faces after triangulation
    std::size_t normals = 0;           ///< normals stored in the mesh
    std::size_t uvs = 0;               ///< texture coordinates stored in the mesh
    std::size_t groups = 0;            ///< groups
    std::size_t degenerate = 0;        ///< triangles of zero area (repeated or collinear corners)
    std::size_t unreferenced = 0;      ///< positions no triangle uses
    bool every_corner_has_normal = false;  ///< true when the OBJ gave a normal at every corner
    bool every_corner_has_uv = false;      ///< true when the OBJ gave a uv at every corner
    Bounds box;                        ///< bounding box of the positions
};

/// Counts and measures a mesh.
MeshStats mesh_stats(const Mesh& mesh);

/// Moves the mesh so its bounding-box centre is at the origin and scales it so the vertex
/// farthest from that centre is at distance `radius` (the benchmark scene's normalisation).
void normalize_to_unit_radius(Mesh& mesh, float radius = 1.0f);

}  // namespace motor
