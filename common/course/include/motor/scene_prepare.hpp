#pragma once
/// \file scene_prepare.hpp
/// \brief A mesh made ready to draw, once, when a scene is loaded (scene.hpp): resized,
/// given the normals it is to be shaded with, uvs on the faces that carry the texture, and
/// the distinct (position, normal) vertices that Gouraud shading lights once each.
///
/// The scene file says what to do (its schema, scene.hpp); this file does it, on plain data.

#include <array>
#include <vector>

#include <glm/vec3.hpp>

#include "motor/enum_names.hpp"
#include "motor/mesh.hpp"

namespace motor {

/// How a mesh is resized when it is loaded.
enum class Normalization {
    none,         ///< positions as the file gives them
    unit_radius,  ///< bounding-box centre to the origin, farthest vertex at `radius`
                  ///< (normalize_to_unit_radius)
};

/// Which normals a mesh is shaded with.
enum class NormalSource {
    area,   ///< vertex normals, faces weighted by area (kept from the OBJ when it has them
            ///< everywhere)
    angle,  ///< vertex normals, faces weighted by their angle at the vertex (the same)
    faces,  ///< every corner gets its own face's normal: sharp edges, as a cube wants
};

/// The names of Normalization in a scene file ("normalize").
template <>
struct EnumNames<Normalization> {
    static constexpr std::string_view what = "normalization";  ///< for messages
    /// Both with their names.
    static constexpr std::array<EnumName<Normalization>, 2> table{
        {{Normalization::none, "none"}, {Normalization::unit_radius, "unit_radius"}}};
};

/// The names of NormalSource in a scene file ("normals").
template <>
struct EnumNames<NormalSource> {
    static constexpr std::string_view what = "normal source";  ///< for messages
    /// The three with their names.
    static constexpr std::array<EnumName<NormalSource>, 3> table{
        {{NormalSource::area, "area"}, {NormalSource::angle, "angle"}, {NormalSource::faces, "faces"}}};
};

/// Which faces of a mesh carry the texture.
enum class TexturedChoice {
    as_read,  ///< the faces that have uvs in the OBJ file keep them
    all,      ///< every face (given planar uvs where the file has none)
    none,     ///< no face: every uv dropped
    listed,   ///< the faces in MeshPreparation::textured_list
    nearest,  ///< the MeshPreparation::textured_count faces nearest to textured_near
};

/// What is done to a mesh after it is read, in this order.
struct MeshPreparation {
    Normalization normalization = Normalization::none;  ///< resize or not
    float radius = 1.0f;                     ///< the farthest vertex's distance, for unit_radius
    NormalSource normals = NormalSource::area;  ///< the normals it is shaded with
    bool recompute_normals = false;  ///< vertex normals made anew even when the OBJ has them
    TexturedChoice textured = TexturedChoice::as_read;  ///< which faces carry the texture
    std::vector<int> textured_list;  ///< triangle indices, for TexturedChoice::listed
    glm::vec3 textured_near{0.0f};   ///< for TexturedChoice::nearest (after normalisation)
    int textured_count = 0;          ///< for TexturedChoice::nearest; more than the mesh has: all
};

/// A vertex as the shading stage sees it: one position with one normal. Corners of
/// different triangles that share both are one vertex, lit once in Gouraud shading.
struct ShadingVertex {
    int position = 0;  ///< index into Mesh::positions
    int normal = 0;    ///< index into Mesh::normals
    /// Equality of both indices.
    friend bool operator==(const ShadingVertex&, const ShadingVertex&) = default;
};

/// Does what `how` says to `mesh`: normalises it, gives every corner a normal, and keeps (or
/// makes planar) uvs on the faces that carry the texture while dropping every other face's.
/// Throws motor::Error for a listed triangle the mesh does not have.
void prepare_mesh(Mesh& mesh, const MeshPreparation& how);

/// Gives every corner its own face's normal, so each face is shaded as the plane it is.
/// Faces with the same normal share one entry (a cube's two triangles of one side), so
/// their common corners stay one vertex.
void use_face_normals(Mesh& mesh);

/// Keeps uvs on the triangles `faces` only (giving them planar uvs when one of them has
/// none) and drops every other triangle's, so the renderer never samples those.
void choose_textured_faces(Mesh& mesh, const std::vector<int>& faces);

/// The distinct (position, normal) pairs of a mesh whose every corner has a normal, and
/// each triangle's three indices into them.
void build_shading_vertices(const Mesh& mesh, std::vector<ShadingVertex>& vertices,
                            std::vector<std::array<int, 3>>& triangle_vertices);

}  // namespace motor
