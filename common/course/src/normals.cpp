#include "motor/normals.hpp"

#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "motor/error.hpp"

namespace motor {

namespace {

/// The edge cross product (p1 − p0) × (p2 − p0) in double precision. Its length is twice the
/// area; double keeps it exact enough for slivers and free of float overflow and underflow
/// (a float product never leaves double's range).
glm::dvec3 double_cross(const std::array<glm::vec3, 3>& p) {
    const glm::dvec3 a(p[0]), b(p[1]), c(p[2]);
    return glm::cross(b - a, c - a);
}

/// `v` scaled to unit length, or nothing usable (false) when its length is zero or not finite.
bool unit(const glm::dvec3& v, glm::dvec3& out) {
    const double length = glm::length(v);
    if (!(length > 0.0) || !std::isfinite(length)) return false;
    out = v / length;
    return true;
}

double corner_angle_double(const std::array<glm::vec3, 3>& p, int k) {
    // BEGIN SOLUTION chapter-05
    const glm::dvec3 o(p[k]);
    const glm::dvec3 e1 = glm::dvec3(p[(k + 1) % 3]) - o;
    const glm::dvec3 e2 = glm::dvec3(p[(k + 2) % 3]) - o;
    // atan2 stays accurate near 0 and π, where acos of a normalised dot product does not;
    // atan2(0, 0) is 0, so a zero-length edge gives a zero weight.
    const double angle = std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
    return std::isfinite(angle) ? angle : 0.0;
    // END SOLUTION
}

void check_positions(const Mesh& mesh) {
    const int count = static_cast<int>(mesh.positions.size());
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
        for (const Corner& c : mesh.triangles[t].corners)
            if (c.position < 0 || c.position >= count)
                throw Error("", "triangle " + std::to_string(t) + ": position index " +
                                    std::to_string(c.position) + " out of range (mesh has " +
                                    std::to_string(count) + " positions)");
}

}  // namespace

glm::vec3 face_normal(const std::array<glm::vec3, 3>& p) {
    // BEGIN SOLUTION chapter-05
    glm::dvec3 n;
    return unit(double_cross(p), n) ? glm::vec3(n) : glm::vec3(0.0f);
    // END SOLUTION
}

std::vector<glm::vec3> face_normals(const Mesh& mesh) {
    check_positions(mesh);
    std::vector<glm::vec3> normals;
    normals.reserve(mesh.triangles.size());
    for (const Triangle& t : mesh.triangles) normals.push_back(face_normal(triangle_positions(mesh, t)));
    return normals;
}

float corner_angle(const std::array<glm::vec3, 3>& p, int k) {
    return static_cast<float>(corner_angle_double(p, k));
}

// [vertex_normals]
std::vector<glm::vec3> vertex_normals(const Mesh& mesh, NormalWeighting weighting) {
    // BEGIN SOLUTION chapter-05
    check_positions(mesh);
    std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
    for (const Triangle& t : mesh.triangles) {
        const std::array<glm::vec3, 3> p = triangle_positions(mesh, t);
        const glm::dvec3 cross = double_cross(p);
        glm::dvec3 n;
        if (!unit(cross, n)) continue;  // a degenerate face has no direction to give
        for (int k = 0; k < 3; ++k) {
            // |cross| is twice the area, so the area weighting is the cross product itself.
            const glm::dvec3 weighted =
                weighting == NormalWeighting::area ? cross : corner_angle_double(p, k) * n;
            sum[t.corners[k].position] += weighted;
        }
    }
    std::vector<glm::vec3> normals(sum.size());
    for (std::size_t v = 0; v < sum.size(); ++v) {
        glm::dvec3 n;
        normals[v] = unit(sum[v], n) ? glm::vec3(n) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    return normals;
    // END SOLUTION
}
// [vertex_normals]

bool every_corner_has_normal(const Mesh& mesh) {
    const int count = static_cast<int>(mesh.normals.size());
    for (const Triangle& t : mesh.triangles)
        for (const Corner& c : t.corners)
            if (c.normal < 0 || c.normal >= count) return false;
    return !mesh.triangles.empty();
}

void ensure_vertex_normals(Mesh& mesh, NormalWeighting weighting, bool recompute) {
    if (!recompute && every_corner_has_normal(mesh)) return;
    mesh.normals = vertex_normals(mesh, weighting);
    for (Triangle& t : mesh.triangles)
        for (Corner& c : t.corners) c.normal = c.position;
}

double angle_between(const glm::vec3& a, const glm::vec3& b) {
    const glm::dvec3 x(a), y(b);
    return std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y));
}

}  // namespace motor
