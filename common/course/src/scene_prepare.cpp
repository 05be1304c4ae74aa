#include "motor/scene_prepare.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <utility>

#include "motor/error.hpp"
#include "motor/normals.hpp"
#include "motor/texture.hpp"

namespace motor {

void use_face_normals(Mesh& mesh) {
    const std::vector<glm::vec3> per_face = face_normals(mesh);
    mesh.normals.clear();
    std::map<std::array<float, 3>, int> index_of;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::vec3 n = per_face[t];
        const auto [it, added] = index_of.try_emplace({n.x, n.y, n.z}, static_cast<int>(mesh.normals.size()));
        if (added) mesh.normals.push_back(n);
        for (Corner& c : mesh.triangles[t].corners) c.normal = it->second;
    }
}

void choose_textured_faces(Mesh& mesh, const std::vector<int>& faces) {
    const int count = static_cast<int>(mesh.triangles.size());
    for (int f : faces)
        if (f < 0 || f >= count)
            throw Error("", "textured face " + std::to_string(f) + ": the mesh has " + std::to_string(count) +
                                " triangles");
    std::vector<char> chosen(mesh.triangles.size(), 0);
    for (int f : faces) chosen[static_cast<std::size_t>(f)] = 1;
    bool all_have_uvs = true;
    for (int f : faces) all_have_uvs = all_have_uvs && carries_texture(mesh.triangles[f]);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        if (!chosen[t])
            for (Corner& c : mesh.triangles[t].corners) c.uv = -1;
    if (!all_have_uvs) generate_planar_uvs(mesh, faces);
}

namespace {

// The faces `how` chooses, once the mesh is normalised (a nearest point is in its units).
std::vector<int> textured_faces(const Mesh& mesh, const MeshPreparation& how) {
    switch (how.textured) {
        case TexturedChoice::listed:
            return how.textured_list;
        case TexturedChoice::nearest:
            return faces_nearest(mesh, how.textured_near, how.textured_count);
        default: {
            std::vector<int> all(mesh.triangles.size());
            for (std::size_t t = 0; t < all.size(); ++t) all[t] = static_cast<int>(t);
            return all;
        }
    }
}

}  // namespace

void prepare_mesh(Mesh& mesh, const MeshPreparation& how) {
    if (how.normalization == Normalization::unit_radius) normalize_to_unit_radius(mesh, how.radius);
    if (how.normals == NormalSource::faces)
        use_face_normals(mesh);
    else
        ensure_vertex_normals(mesh, how.normals == NormalSource::angle ? NormalWeighting::angle : NormalWeighting::area,
                              how.recompute_normals);
    if (how.textured == TexturedChoice::none) {
        for (Triangle& t : mesh.triangles)
            for (Corner& c : t.corners) c.uv = -1;
    } else if (how.textured != TexturedChoice::as_read) {
        choose_textured_faces(mesh, textured_faces(mesh, how));
    }
}

void build_shading_vertices(const Mesh& mesh, std::vector<ShadingVertex>& vertices,
                            std::vector<std::array<int, 3>>& triangle_vertices) {
    // BEGIN SOLUTION chapter-08
    vertices.clear();
    triangle_vertices.assign(mesh.triangles.size(), {0, 0, 0});
    // Usually a position has one normal; a map finds the rare other pairs (a cube's corners).
    std::vector<int> first(mesh.positions.size(), -1);  // the first vertex made for a position
    std::map<std::pair<int, int>, int> others;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            const Corner& c = mesh.triangles[t].corners[k];
            const ShadingVertex v{c.position, c.normal};
            int& f = first[static_cast<std::size_t>(c.position)];
            int id;
            if (f < 0) {
                f = id = static_cast<int>(vertices.size());
                vertices.push_back(v);
            } else if (vertices[static_cast<std::size_t>(f)] == v) {
                id = f;
            } else {
                const auto [it, added] =
                    others.try_emplace({v.position, v.normal}, static_cast<int>(vertices.size()));
                if (added) vertices.push_back(v);
                id = it->second;
            }
            triangle_vertices[t][k] = id;
        }
    // END SOLUTION
}

}  // namespace motor
