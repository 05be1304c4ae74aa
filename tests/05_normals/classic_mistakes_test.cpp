// Chapter 05's classic mistakes, one named test each. Each test holds the normals to a
// hand-computed answer and feeds the mistaken computation into the same check, which must
// refuse it.

#include <array>
#include <cmath>

#include <glm/geometric.hpp>

#include "motor/mesh.hpp"
#include "motor/normals.hpp"
#include "test_support.hpp"

namespace {

/// The check: `n` is unit length and points along `direction` (within 1e-5).
::testing::AssertionResult unit_along(const glm::vec3& n, const glm::dvec3& direction) {
    const glm::dvec3 want = glm::normalize(direction);
    const double length = glm::length(glm::dvec3(n));
    if (std::abs(length - 1.0) < 1e-5 && glm::length(glm::dvec3(n) - want) < 1e-5)
        return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "normal (" << n.x << ", " << n.y << ", " << n.z << "), length " << length
                                         << "; expected the unit vector (" << want.x << ", " << want.y << ", " << want.z << ")";
}

/// Two triangles sharing vertex 0 at the origin: a large one in the xy-plane (normal +z,
/// area 8) and a small one in the plane x = 0 (normal +x, area 0.5), both counter-clockwise.
motor::Mesh two_unequal_faces() {
    motor::Mesh m;
    m.positions = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {0, 0, 1}, {0, -1, 0}};
    m.triangles.push_back({{motor::Corner{0}, motor::Corner{1}, motor::Corner{2}}, 0});
    m.triangles.push_back({{motor::Corner{0}, motor::Corner{3}, motor::Corner{4}}, 0});
    m.groups.push_back({});
    return m;
}

}  // namespace

// The cross product has the length of twice the area: a face normal must be divided by it.
// Unnormalised, big faces come out brighter than small ones under the same light.
TEST(ClassicMistakes, FaceNormalNotNormalised) {
    motor::test::points(6);
    const std::array<glm::vec3, 3> p{glm::vec3(0, 0, 0), glm::vec3(6, 0, 0), glm::vec3(0, 4, 0)};
    EXPECT_TRUE(unit_along(motor::face_normal(p), {0, 0, 1}));
    EXPECT_FALSE(unit_along(glm::cross(p[1] - p[0], p[2] - p[0]), {0, 0, 1})) << "(0, 0, 24) passes the check";
}

// A vertex normal is the weighted sum of its faces' normals, then normalised. The sum
// itself is as long as the faces are large: lighting then depends on the mesh's size.
TEST(ClassicMistakes, VertexNormalNotNormalised) {
    motor::test::points(6);
    const motor::Mesh m = two_unequal_faces();
    const std::vector<glm::vec3> n = motor::vertex_normals(m, motor::NormalWeighting::area);
    ASSERT_EQ(n.size(), m.positions.size());
    // By hand: area weighting sums the cross products, (0, 0, 16) + (1, 0, 0).
    EXPECT_TRUE(unit_along(n[0], {1, 0, 16}));
    EXPECT_FALSE(unit_along(glm::vec3(1, 0, 16), {1, 0, 16}));
    for (std::size_t v = 0; v < n.size(); ++v) EXPECT_NEAR(glm::length(n[v]), 1.0f, 1e-6f) << "vertex " << v;
}

// The face normal is (p1 − p0) × (p2 − p0) for a counter-clockwise face: swapped operands
// turn every normal inward, and the lit side faces away from the light.
TEST(ClassicMistakes, CrossProductOperandsSwapped) {
    motor::test::points(5);
    const std::array<glm::vec3, 3> p{glm::vec3(1, 1, 2), glm::vec3(3, 1, 2), glm::vec3(1, 2, 2)};
    EXPECT_TRUE(unit_along(motor::face_normal(p), {0, 0, 1}));
    EXPECT_FALSE(unit_along(glm::normalize(glm::cross(p[2] - p[0], p[1] - p[0])), {0, 0, 1}));
}

// Area weighting sums the un-normalised cross products. Normalising each face normal first
// and then summing weighs every face the same, a different normal where faces differ in size.
TEST(ClassicMistakes, FaceNormalsNormalisedBeforeTheAreaSum) {
    motor::test::points(5);
    const motor::Mesh m = two_unequal_faces();
    const glm::vec3 n = motor::vertex_normals(m, motor::NormalWeighting::area)[0];
    EXPECT_TRUE(unit_along(n, {1, 0, 16}));
    // The mistake: (0, 0, 1) + (1, 0, 0), the 45° bisector.
    EXPECT_FALSE(unit_along(glm::normalize(glm::vec3(1, 0, 1)), {1, 0, 16}));
}
