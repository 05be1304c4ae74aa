// Chapter 05's classic mistakes, one named test each. Each test holds the normals to a
// hand-computed answer, then checks a second case on which the mistake shows another way
// (a scaled copy, the other winding, the direction the mistake would give).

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
    EXPECT_TRUE(unit_along(motor::face_normal(p), {0, 0, 1}))
        << "the triangle (0,0,0), (6,0,0), (0,4,0): its cross product is (0, 0, 24), twice its area; the face "
           "normal divides it by its length";
    // The same triangle 100 times larger has the same normal: the unnormalised cross product
    // would be (0, 0, 240000) instead of (0, 0, 24).
    const std::array<glm::vec3, 3> big{100.0f * p[0], 100.0f * p[1], 100.0f * p[2]};
    EXPECT_TRUE(unit_along(motor::face_normal(big), {0, 0, 1})) << "the triangle scaled by 100";
}

// A vertex normal is the weighted sum of its faces' normals, then normalised. The sum
// itself is as long as the faces are large: lighting then depends on the mesh's size.
TEST(ClassicMistakes, VertexNormalNotNormalised) {
    motor::test::points(6);
    const motor::Mesh m = two_unequal_faces();
    const std::vector<glm::vec3> n = motor::vertex_normals(m, motor::NormalWeighting::area);
    ASSERT_EQ(n.size(), m.positions.size()) << "vertex_normals() gives one normal per position: expected "
                                            << m.positions.size() << ", seen " << n.size();
    // By hand: area weighting sums the cross products, (0, 0, 16) + (1, 0, 0).
    EXPECT_TRUE(unit_along(n[0], {1, 0, 16}))
        << "vertex 0, area weighting: the cross products (0, 0, 16) + (1, 0, 0), normalised";
    for (std::size_t v = 0; v < n.size(); ++v)
        EXPECT_NEAR(glm::length(n[v]), 1.0f, 1e-6f)
            << "vertex " << v << ": the normal (" << n[v].x << ", " << n[v].y << ", " << n[v].z
            << ") has length " << glm::length(n[v]) << "; divide the weighted sum by its length";
    // The mesh ten times larger: the sums grow a hundredfold, the normals must not change.
    motor::Mesh big = m;
    for (glm::vec3& p : big.positions) p *= 10.0f;
    EXPECT_TRUE(unit_along(motor::vertex_normals(big, motor::NormalWeighting::area)[0], {1, 0, 16}))
        << "the mesh scaled by 10";
}

// The face normal is (p1 − p0) × (p2 − p0) for a counter-clockwise face: swapped operands
// turn every normal inward, and the lit side faces away from the light.
TEST(ClassicMistakes, CrossProductOperandsSwapped) {
    motor::test::points(5);
    const std::array<glm::vec3, 3> p{glm::vec3(1, 1, 2), glm::vec3(3, 1, 2), glm::vec3(1, 2, 2)};
    EXPECT_TRUE(unit_along(motor::face_normal(p), {0, 0, 1}))
        << "corners (1,1,2), (3,1,2), (1,2,2) run counter-clockwise seen from +z: (p1 - p0) x (p2 - p0) is +z; "
           "-z means the operands are swapped";
    // The same corners in the other order run clockwise seen from +z: the normal is -z.
    EXPECT_TRUE(unit_along(motor::face_normal({p[0], p[2], p[1]}), {0, 0, -1})) << "the same corners in the order 0, 2, 1 run clockwise seen from +z: the normal is -z";
}

// Area weighting sums the un-normalised cross products. Normalising each face normal first
// and then summing weighs every face the same, a different normal where faces differ in size.
TEST(ClassicMistakes, FaceNormalsNormalisedBeforeTheAreaSum) {
    motor::test::points(5);
    const motor::Mesh m = two_unequal_faces();
    const glm::vec3 n = motor::vertex_normals(m, motor::NormalWeighting::area)[0];
    EXPECT_TRUE(unit_along(n, {1, 0, 16}))
        << "vertex 0, area weighting: the sum of the un-normalised cross products (0, 0, 16) + (1, 0, 0)";
    // The mistake gives (0, 0, 1) + (1, 0, 0), the 45° bisector; the area sum is 3.6° from +z.
    const double from_bisector = motor::angle_between(n, glm::vec3(1, 0, 1)) * 180.0 / 3.14159265358979;
    EXPECT_GT(from_bisector, 40.0) << "the vertex normal is " << from_bisector
                                   << "° from the bisector (1, 0, 1)/√2 of the two unit normals; the area "
                                      "sum (1, 0, 16) is 41.4° from it: sum the cross products, not unit normals";
}
