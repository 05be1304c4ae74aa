#include "motor/mesh.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "motor/error.hpp"

namespace motor {

Bounds bounds(const Mesh& mesh) {
    // BEGIN SOLUTION chapter-01
    Bounds box;
    for (const glm::vec3& p : mesh.positions) {
        box.min = glm::min(box.min, p);
        box.max = glm::max(box.max, p);
    }
    return box;
    // END SOLUTION
}

std::array<glm::vec3, 3> triangle_positions(const Mesh& mesh, const Triangle& triangle) {
    return {mesh.positions[triangle.corners[0].position],
            mesh.positions[triangle.corners[1].position],
            mesh.positions[triangle.corners[2].position]};
}

float double_area(const std::array<glm::vec3, 3>& p) {
    return glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
}

MeshStats mesh_stats(const Mesh& mesh) {
    // BEGIN SOLUTION chapter-01
    MeshStats stats;
    stats.vertices = mesh.positions.size();
    stats.triangles = mesh.triangles.size();
    stats.normals = mesh.normals.size();
    stats.uvs = mesh.uvs.size();
    stats.groups = mesh.groups.size();
    stats.box = bounds(mesh);
    stats.every_corner_has_normal = !mesh.triangles.empty();
    stats.every_corner_has_uv = !mesh.triangles.empty();
    std::vector<bool> used(mesh.positions.size(), false);
    for (const Triangle& t : mesh.triangles) {
        if (double_area(triangle_positions(mesh, t)) == 0.0f) ++stats.degenerate;
        for (const Corner& c : t.corners) {
            used[c.position] = true;
            stats.every_corner_has_normal = stats.every_corner_has_normal && c.normal >= 0;
            stats.every_corner_has_uv = stats.every_corner_has_uv && c.uv >= 0;
        }
    }
    stats.unreferenced = static_cast<std::size_t>(std::count(used.begin(), used.end(), false));
    return stats;
    // END SOLUTION
}

void normalize_to_unit_radius(Mesh& mesh, float radius) {
    if (mesh.positions.empty()) return;
    // In double: in float, min + max overflows for coordinates beyond 1.7e38 and a squared
    // distance overflows beyond 1.8e19 (or underflows below 1e-19), which would collapse a
    // mesh of finite coordinates to a point.
    const Bounds box = bounds(mesh);
    const glm::dvec3 centre = 0.5 * (glm::dvec3(box.min) + glm::dvec3(box.max));
    double farthest = 0.0;
    for (const glm::vec3& p : mesh.positions)
        farthest = std::max(farthest, glm::length(glm::dvec3(p) - centre));
    const double scale = farthest > 0.0 ? radius / farthest : 1.0;
    for (glm::vec3& p : mesh.positions) p = glm::vec3((glm::dvec3(p) - centre) * scale);
}

}  // namespace motor
