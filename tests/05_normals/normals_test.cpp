// Chapter 05's graded suite: face normals, area- and angle-weighted vertex normals, normals
// from the OBJ file, and the chapter program.

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "motor/image.hpp"
#include "motor/mesh.hpp"
#include "motor/normals.hpp"
#include "motor/obj.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace motor;

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Triangle tri(int a, int b, int c) {
    Triangle t;
    t.corners = {Corner{a, -1, -1}, Corner{b, -1, -1}, Corner{c, -1, -1}};
    return t;
}

/// The unit cube of assets/meshes/cube.obj (corners at ±½), 0-based, its six squares
/// counter-clockwise seen from outside, as the file lists them.
const std::array<glm::vec3, 8> cube_corners = {{{-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -0.5f},
                                                {0.5f, 0.5f, -0.5f},   {-0.5f, 0.5f, -0.5f},
                                                {-0.5f, -0.5f, 0.5f},  {0.5f, -0.5f, 0.5f},
                                                {0.5f, 0.5f, 0.5f},    {-0.5f, 0.5f, 0.5f}}};
const std::array<std::array<int, 4>, 6> cube_squares = {
    {{5, 1, 2, 6}, {0, 4, 7, 3}, {7, 6, 2, 3}, {0, 1, 5, 4}, {4, 5, 6, 7}, {1, 0, 3, 2}}};
const std::array<glm::vec3, 6> cube_square_normal = {
    {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

/// The cube with each square cut as a fan from its first corner, as the OBJ loader does:
/// (a, b, c) and (a, c, d). Corners a and c touch both halves, b and d one.
Mesh fan_cube() {
    Mesh m;
    m.positions.assign(cube_corners.begin(), cube_corners.end());
    for (const auto& q : cube_squares) {
        m.triangles.push_back(tri(q[0], q[1], q[2]));
        m.triangles.push_back(tri(q[0], q[2], q[3]));
    }
    return m;
}

/// The cube with each square cut into four triangles around an added centre vertex: every
/// corner of a square then touches exactly one of its triangles, of area ¼.
Mesh star_cube() {
    Mesh m;
    m.positions.assign(cube_corners.begin(), cube_corners.end());
    for (std::size_t f = 0; f < cube_squares.size(); ++f) {
        const auto& q = cube_squares[f];
        const int centre = static_cast<int>(m.positions.size());
        m.positions.push_back(0.5f * cube_square_normal[f]);
        for (int k = 0; k < 4; ++k) m.triangles.push_back(tri(q[k], q[(k + 1) % 4], centre));
    }
    return m;
}

/// A UV sphere of radius 1 around the origin: poles on ±z, `stacks` bands of latitude and
/// `slices` of longitude, each band quad cut into two triangles, outward (counter-clockwise
/// seen from outside): with e_θ pointing south and e_φ east, e_θ × e_φ is outward, so the
/// corners run (i, j), (i+1, j), (i, j+1).
Mesh uv_sphere(int stacks, int slices) {
    Mesh m;
    auto index = [&](int i, int j) {
        if (i == 0) return 0;
        if (i == stacks) return 1 + (stacks - 1) * slices;
        return 1 + (i - 1) * slices + (j % slices);
    };
    m.positions.push_back({0, 0, 1});
    for (int i = 1; i < stacks; ++i) {
        const double theta = std::numbers::pi * i / stacks;
        for (int j = 0; j < slices; ++j) {
            const double phi = 2 * std::numbers::pi * j / slices;
            m.positions.emplace_back(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                                     std::cos(theta));
        }
    }
    m.positions.push_back({0, 0, -1});
    for (int i = 0; i < stacks; ++i)
        for (int j = 0; j < slices; ++j) {
            // The polar caps keep the one of the quad's two triangles that is not degenerate.
            if (i != 0) m.triangles.push_back(tri(index(i, j), index(i + 1, j), index(i, j + 1)));
            if (i != stacks - 1) m.triangles.push_back(tri(index(i + 1, j), index(i + 1, j + 1), index(i, j + 1)));
        }
    return m;
}

/// Circumradius of a triangle, abc / (4·area), in double.
double circumradius(const std::array<glm::vec3, 3>& p) {
    const glm::dvec3 a(p[0]), b(p[1]), c(p[2]);
    const double area = 0.5 * glm::length(glm::cross(b - a, c - a));
    return glm::length(b - a) * glm::length(c - b) * glm::length(a - c) / (4.0 * area);
}

Mesh reversed(Mesh m) {
    for (Triangle& t : m.triangles) std::swap(t.corners[1], t.corners[2]);
    return m;
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Face normals

TEST(FaceNormal, RightHandedUnitAndExact) {
    test::points(4);
    // Counter-clockwise seen from +z: the normal is +z, whatever the triangle's size.
    EXPECT_EQ(face_normal({glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}), glm::vec3(0, 0, 1))
        << "corners (0,0,0), (1,0,0), (0,1,0) run counter-clockwise seen from +z: the unit normal is exactly "
           "(0, 0, 1) = (p1 - p0) x (p2 - p0), normalised";
    EXPECT_EQ(face_normal({glm::vec3(0, 0, 0), glm::vec3(0, 1, 0), glm::vec3(1, 0, 0)}), glm::vec3(0, 0, -1))
        << "corners (0,0,0), (0,1,0), (1,0,0) run clockwise seen from +z: the normal is exactly (0, 0, -1)";
    EXPECT_EQ(face_normal({glm::vec3(0, 0, 0), glm::vec3(1e-20f, 0, 0), glm::vec3(0, 1e-20f, 0)}),
              glm::vec3(0, 0, 1))
        << "a triangle with legs 1e-20: its float cross product (0, 0, 1e-40) underflows to zero; "
           "compute the cross product in double (or scale the edges first)";
    EXPECT_EQ(face_normal({glm::vec3(0, 0, 0), glm::vec3(1e30f, 0, 0), glm::vec3(0, 1e30f, 0)}),
              glm::vec3(0, 0, 1))
        << "a triangle with legs 1e30: its float cross product (0, 0, 1e60) overflows to infinity; "
           "compute the cross product in double";
    // A tilted triangle: (1,0,0), (0,1,0), (0,0,1) has normal (1,1,1)/√3.
    const glm::vec3 n = face_normal({glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)});
    const float s = 1.0f / std::sqrt(3.0f);
    EXPECT_NEAR(n.x, s, 1e-7f) << "the triangle (1,0,0), (0,1,0), (0,0,1) has normal (1,1,1)/√3 = "
                               << "(0.5774, 0.5774, 0.5774); seen " << n;
    EXPECT_NEAR(n.y, s, 1e-7f) << "the triangle (1,0,0), (0,1,0), (0,0,1): y of (1,1,1)/√3; seen " << n;
    EXPECT_NEAR(n.z, s, 1e-7f) << "the triangle (1,0,0), (0,1,0), (0,0,1): z of (1,1,1)/√3; seen " << n;
}

TEST(FaceNormal, CubeFacesAreAxisAlignedAndOutward) {
    test::points(5);
    const Mesh cube = fan_cube();
    const std::vector<glm::vec3> n = face_normals(cube);
    ASSERT_EQ(n.size(), 12u) << "face_normals() gives one normal per triangle: the cube has 12 triangles, "
                             << "seen " << n.size() << " normals";
    for (std::size_t t = 0; t < n.size(); ++t) {
        // Exactly the axis of the square the triangle came from (its cross product has two
        // zero components, and the third is ±1 after normalising).
        EXPECT_EQ(n[t], cube_square_normal[t / 2])
            << "triangle " << t << " of the cube: its normal is the axis of its square, " << cube_square_normal[t / 2]
            << ", seen " << n[t];
        // Outward: pointing away from the centre, towards the triangle's centroid.
        const auto p = triangle_positions(cube, cube.triangles[t]);
        EXPECT_GT(glm::dot(n[t], p[0] + p[1] + p[2]), 0.0f)
            << "triangle " << t << ": the normal " << n[t] << " points into the cube (towards its centre); "
            << "counter-clockwise corners seen from outside give an outward normal: is it (p1 - p0) x (p2 - p0)?";
    }
}

// ---------------------------------------------------------------------------------------
// Vertex normals on the cube: where the two weightings differ

TEST(VertexNormals, CubeCornersAngleWeightedAreTheDiagonals) {
    test::points(6);
    // At a cube corner three squares meet, each with a right angle there however it is cut
    // into triangles: angle weighting gives each face π/2, so the normal is (±1,±1,±1)/√3.
    for (const Mesh& cube : {fan_cube(), star_cube()}) {
        const std::vector<glm::vec3> n = vertex_normals(cube, NormalWeighting::angle);
        for (int v = 0; v < 8; ++v) {
            const glm::vec3 expected = glm::normalize(glm::sign(cube.positions[v]));
            const char* cut = cube.positions.size() == 8 ? "cut as fans" : "cut around square centres";
            EXPECT_NEAR(n[v].x, expected.x, 1e-6f)
                << "corner " << v << " (" << cut << "): angle weighting gives each of the three squares the "
                << "weight π/2, so the normal is the diagonal " << expected << "; seen " << n[v];
            EXPECT_NEAR(n[v].y, expected.y, 1e-6f) << "corner " << v << " (" << cut << "): expected the diagonal "
                                                   << expected << ", seen " << n[v];
            EXPECT_NEAR(n[v].z, expected.z, 1e-6f) << "corner " << v << " (" << cut << "): expected the diagonal "
                                                   << expected << ", seen " << n[v];
        }
    }
}

TEST(VertexNormals, CubeCornersAreaWeightedDependOnTheTriangulation) {
    test::points(7);
    // Cut around a centre, each square gives each of its corners one triangle of area ¼:
    // equal weights, so the diagonal again.
    {
        const Mesh cube = star_cube();
        const std::vector<glm::vec3> n = vertex_normals(cube, NormalWeighting::area);
        for (int v = 0; v < 8; ++v)
            EXPECT_LT(angle_between(n[v], glm::sign(cube.positions[v])), 1e-6)
                << "cube cut around square centres, corner " << v << ": each square gives it one triangle of "
                << "area ¼, so the area-weighted normal is the diagonal " << glm::sign(cube.positions[v])
                << "/√3; seen " << n[v] << ", " << angle_between(n[v], glm::sign(cube.positions[v])) << " rad away";
        for (int f = 0; f < 6; ++f)
            EXPECT_EQ(n[8 + f], cube_square_normal[f])
                << "the centre vertex of square " << f << " touches four triangles of that square alone: its "
                << "normal is the square's " << cube_square_normal[f] << ", seen " << n[8 + f];
    }
    // Cut as fans, a square gives its corners a and c both halves (weight 2·½) and b and d
    // one half (weight ½): the corner's sum is Σ k_f·n_f with k_f = 2 or 1.
    const Mesh cube = fan_cube();
    const std::vector<glm::vec3> n = vertex_normals(cube, NormalWeighting::area);
    for (int v = 0; v < 8; ++v) {
        glm::vec3 sum(0.0f);
        for (int f = 0; f < 6; ++f)
            for (int k = 0; k < 4; ++k)
                if (cube_squares[f][k] == v) sum += (k % 2 == 0 ? 2.0f : 1.0f) * cube_square_normal[f];
        EXPECT_LT(angle_between(n[v], sum), 1e-6)
            << "cube cut as fans, corner " << v << ": the area-weighted sum is " << sum << " (a square gives "
            << "its corners a and c both halves, b and d one), so the normal is along it; seen " << n[v] << ", "
            << angle_between(n[v], sum) << " rad away (the diagonal would be angle weighting)";
    }
    // By hand, corner 6 = (½,½,½): it is d of square px, b of py and c of pz, so the sum is
    // (1, 1, 2) and the normal (1,1,2)/√6, 19.47° (acos(4/√18)) away from the diagonal.
    EXPECT_NEAR(n[6].x, 1.0 / std::sqrt(6.0), 1e-6)
        << "fan cube, corner 6 = (½,½,½): the area-weighted sum is (1, 1, 2), the normal (1,1,2)/√6 = "
           "(0.4082, 0.4082, 0.8165); seen " << n[6];
    EXPECT_NEAR(n[6].y, 1.0 / std::sqrt(6.0), 1e-6) << "fan cube, corner 6: expected (0.4082, 0.4082, 0.8165), seen "
                                                    << n[6];
    EXPECT_NEAR(n[6].z, 2.0 / std::sqrt(6.0), 1e-6) << "fan cube, corner 6: expected (0.4082, 0.4082, 0.8165), seen "
                                                    << n[6];
    EXPECT_NEAR(angle_between(n[6], glm::vec3(1, 1, 1)), std::acos(4.0 / std::sqrt(18.0)), 1e-6)
        << "fan cube, corner 6: (1,1,2)/√6 is acos(4/√18) = 0.3398 rad (19.47°) from the diagonal; seen "
        << angle_between(n[6], glm::vec3(1, 1, 1)) << " rad";
}

TEST(VertexNormals, FanOfUnequalTrianglesWeighsAsTheMathSays) {
    test::points(8);
    // Apex at the origin, two triangles meeting along +x at a fold: A in the plane z = 0
    // (normal +z, angle 90° at the apex, area 8: legs 4 and 4) and B in the plane y = 0
    // (normal −y, angle 45° at the apex, area 2). Hand-computed weighted sums at the apex:
    //   area:  2·8·(0,0,1) + 2·2·(0,−1,0) = (0, −4, 16) → direction (0, −1, 4)
    //   angle: (π/2)·(0,0,1) + (π/4)·(0,−1,0)          → direction (0, −1, 2)
    // 12.5° apart: B is half as wide as A at the apex but only a quarter of its area.
    Mesh m;
    m.positions = {{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {1, 0, 1}};
    m.triangles = {tri(0, 1, 2), tri(0, 1, 3)};
    ASSERT_EQ(face_normal(triangle_positions(m, m.triangles[1])), glm::vec3(0, -1, 0))
        << "this test needs face_normal(), which is broken: triangle (0,0,0), (4,0,0), (1,0,1) should have the "
           "normal (0, -1, 0); see the FaceNormal tests";
    const double apex_a = corner_angle(triangle_positions(m, m.triangles[0]), 0);
    const double apex_b = corner_angle(triangle_positions(m, m.triangles[1]), 0);
    EXPECT_NEAR(apex_a, std::numbers::pi / 2, 1e-6)
        << "corner_angle() of triangle A at the apex: its legs run along +x and +y, a right angle π/2 = 1.5708 rad; "
        << "seen " << apex_a << " rad (the angle between the two edges leaving corner k, from acos of their "
        << "normalised dot product)";
    EXPECT_NEAR(apex_b, std::numbers::pi / 4, 1e-6)
        << "corner_angle() of triangle B at the apex: edges (4,0,0) and (1,0,1), π/4 = 0.7854 rad; seen " << apex_b
        << " rad";
    const glm::vec3 area = vertex_normals(m, NormalWeighting::area)[0];
    const glm::vec3 angle = vertex_normals(m, NormalWeighting::angle)[0];
    EXPECT_LT(angle_between(area, glm::vec3(0, -1, 4)), 1e-6)
        << "area weighting at the apex: 2·8·(0,0,1) + 2·2·(0,-1,0) points along (0, -1, 4); seen " << area << ", "
        << angle_between(area, glm::vec3(0, -1, 4)) << " rad away"
        << (angle_between(area, glm::vec3(0, -1, 2)) < 1e-4 ? " (it is the angle-weighted normal: the weights "
                                                              "are swapped?)" : "");
    EXPECT_LT(angle_between(angle, glm::vec3(0, -1, 2)), 1e-6)
        << "angle weighting at the apex: (π/2)·(0,0,1) + (π/4)·(0,-1,0) points along (0, -1, 2); seen " << angle
        << ", " << angle_between(angle, glm::vec3(0, -1, 2)) << " rad away"
        << (angle_between(angle, glm::vec3(0, -1, 4)) < 1e-4 ? " (it is the area-weighted normal: the weights "
                                                               "are swapped?)" : "");
    EXPECT_NEAR(glm::length(area), 1.0f, 1e-6f)
        << "the area-weighted vertex normal " << area << " has length " << glm::length(area)
        << ", expected 1: normalise the weighted sum";
    EXPECT_NEAR(glm::length(angle), 1.0f, 1e-6f)
        << "the angle-weighted vertex normal " << angle << " has length " << glm::length(angle)
        << ", expected 1: normalise the weighted sum";
}

// ---------------------------------------------------------------------------------------
// Convergence on a sphere, against a bound derived from the geometry
//
// A triangle whose corners lie on the unit sphere has a plane at some distance d from the
// centre; the plane cuts the sphere in the triangle's circumcircle, of radius R = √(1 − d²),
// and its outward unit normal n_f satisfies n_f·v = d for each corner v. So the face normal is
// at angle acos(d) = asin(R_f) from the exact normal v at each of its corners. A vertex normal
// is a positive combination of the normals of the faces around v, which all lie in the cone of
// half-angle α_v = max_f asin(R_f) < 90° around v; a positive combination of vectors in a
// convex cone stays in it, so
//     angle(vertex normal, v) ≤ α_v = max over faces f at v of asin(R_f),
// for either weighting. Refining the sphere shrinks every R_f, hence the bound. The bound
// says nothing about length, so the test checks that each normal is unit as well.

TEST(VertexNormals, SphereNormalsConvergeWithinTheDerivedBound) {
    test::points(9);
    for (NormalWeighting w : {NormalWeighting::area, NormalWeighting::angle}) {
        double previous_error = 1e9, previous_bound = 1e9;
        for (int level = 0; level < 5; ++level) {
            const int stacks = 4 << level, slices = 8 << level;
            const Mesh sphere = uv_sphere(stacks, slices);
            const std::vector<glm::vec3> n = vertex_normals(sphere, w);
            std::vector<double> bound(sphere.positions.size(), 0.0);
            for (const Triangle& t : sphere.triangles) {
                const double a = std::asin(std::min(1.0, circumradius(triangle_positions(sphere, t))));
                for (const Corner& c : t.corners) bound[c.position] = std::max(bound[c.position], a);
            }
            double worst_error = 0, worst_bound = 0;
            for (std::size_t v = 0; v < n.size(); ++v) {
                // The bound is on the direction alone (any positive mix of the face normals
                // is inside the cone), so the length is checked on its own: unit, as promised.
                const double length = glm::length(glm::dvec3(n[v]));
                ASSERT_NEAR(length, 1.0, 1e-6)
                    << "level " << level << " vertex " << v << ": the vertex normal has length " << length
                    << ", expected 1 (normalise the weighted sum of the face normals)";
                const double error = angle_between(n[v], sphere.positions[v]);
                // 1e-6 rad: the rounding of the float positions, far below any bound here.
                EXPECT_LE(error, bound[v] + 1e-6)
                    << "level " << level << " vertex " << v << ": the normal is " << error
                    << " rad from the exact normal (the vertex's position), more than the bound " << bound[v]
                    << " rad of its widest face";
                worst_error = std::max(worst_error, error);
                worst_bound = std::max(worst_bound, bound[v]);
            }
            EXPECT_LT(worst_error, previous_error)
                << "level " << level << " (" << stacks << " x " << slices << " sphere): the worst normal is "
                << worst_error << " rad off, not better than the coarser level's " << previous_error
                << " rad; a finer sphere should give normals closer to the exact ones";
            EXPECT_LT(worst_bound, previous_bound)
                << "level " << level << ": the bound of the test's own geometry did not shrink (" << worst_bound
                << " rad, coarser level " << previous_bound << " rad); the test's sphere is wrong, not your code";
            RecordProperty("max_error_level_" + std::to_string(level) +
                               (w == NormalWeighting::area ? "_area" : "_angle"),
                           std::to_string(worst_error));
            previous_error = worst_error;
            previous_bound = worst_bound;
        }
    }
}

// ---------------------------------------------------------------------------------------
// Degenerate input

TEST(VertexNormals, DegenerateFacesChangeNothingAndGiveNoNaN) {
    test::points(5);
    const Mesh clean = uv_sphere(6, 12);
    Mesh dirty = clean;
    const int a = 3, b = 10, c = 17;
    dirty.triangles.insert(dirty.triangles.begin() + 5, tri(a, a, b));  // repeated corner
    dirty.positions.push_back(dirty.positions[b]);                      // a copy of b
    const int b_copy = static_cast<int>(dirty.positions.size()) - 1;
    dirty.triangles.push_back(tri(b, b_copy, c));                       // zero-length edge
    // Collinear, exactly: a's position p with 2p and 4p (scaling by powers of two is exact).
    dirty.positions.push_back(2.0f * dirty.positions[a]);
    dirty.positions.push_back(4.0f * dirty.positions[a]);
    const int last = static_cast<int>(dirty.positions.size()) - 1;
    dirty.triangles.push_back(tri(a, last - 1, last));
    dirty.positions.push_back({std::nanf(""), 0, 0});
    dirty.triangles.push_back(tri(a, b, static_cast<int>(dirty.positions.size()) - 1));  // NaN corner

    for (std::size_t t = 0; t < dirty.triangles.size(); ++t) {
        const glm::vec3 fn = face_normal(triangle_positions(dirty, dirty.triangles[t]));
        EXPECT_TRUE(finite(fn)) << "triangle " << t << ": face_normal() gave " << fn
                                << "; a degenerate triangle (repeated corner, zero-length edge, collinear or NaN "
                                   "corners) has the normal (0, 0, 0), never NaN or inf";
    }
    EXPECT_EQ(face_normal(triangle_positions(dirty, dirty.triangles[5])), glm::vec3(0.0f))
        << "triangle (3, 3, 10) repeats a corner: its area is zero, its face normal (0, 0, 0) (do not divide by a "
           "zero length)";
    for (NormalWeighting w : {NormalWeighting::area, NormalWeighting::angle}) {
        const std::vector<glm::vec3> with = vertex_normals(dirty, w);
        const std::vector<glm::vec3> without = vertex_normals(clean, w);
        const char* weighting = w == NormalWeighting::area ? "area" : "angle";
        for (std::size_t v = 0; v < without.size(); ++v)
            EXPECT_EQ(with[v], without[v])
                << weighting << " weighting, vertex " << v << ": the degenerate faces changed its normal from "
                << without[v] << " to " << with[v] << "; a face of zero area must add nothing (weight 0)";
        for (std::size_t v = 0; v < with.size(); ++v)
            EXPECT_TRUE(finite(with[v])) << weighting << " weighting, vertex " << v << ": the normal " << with[v]
                                         << " is not finite; skip a face whose normal is zero or not finite";
    }
}

TEST(VertexNormals, VertexWithoutAValidFaceGetsPlusZ) {
    test::points(3);
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}, {7, 7, 7}, {0, 0, 0}, {0, 1, 0}, {1, 0, 0}};
    // 3: used by nothing; 4: only in a degenerate face; 5, 6, 7: two faces that cancel out
    // (the same triangle both ways round, a sheet folded flat).
    m.triangles = {tri(0, 1, 2), tri(4, 4, 0), tri(5, 7, 6), tri(5, 6, 7)};
    for (NormalWeighting w : {NormalWeighting::area, NormalWeighting::angle}) {
        const std::vector<glm::vec3> n = vertex_normals(m, w);
        const char* weighting = w == NormalWeighting::area ? "area" : "angle";
        ASSERT_EQ(n.size(), m.positions.size()) << "vertex_normals() gives one normal per position: expected "
                                                << m.positions.size() << ", seen " << n.size();
        EXPECT_EQ(n[0], glm::vec3(0, 0, 1))  // a real +z from the face (0, 1, 2)
            << weighting << " weighting, vertex 0: its one real face (0, 1, 2) gives (0, 0, 1); seen " << n[0];
        EXPECT_EQ(n[3], glm::vec3(0, 0, 1))
            << weighting << " weighting, vertex 3 is used by no face: it gets the fallback (0, 0, 1); seen " << n[3];
        EXPECT_EQ(n[4], glm::vec3(0, 0, 1)) << weighting << " weighting, vertex 4 is only in a degenerate face: it "
                                            << "gets the fallback (0, 0, 1); seen " << n[4];
        for (int v = 5; v < 8; ++v)
            EXPECT_EQ(n[v], glm::vec3(0, 0, 1))
                << weighting << " weighting, vertex " << v << ": its two faces cancel (a sheet folded flat), the "
                << "sum is zero, so it gets the fallback (0, 0, 1); seen " << n[v];
    }
    // A mesh with no triangles at all.
    Mesh lonely;
    lonely.positions = {{1, 2, 3}};
    const std::vector<glm::vec3> alone = vertex_normals(lonely, NormalWeighting::angle);
    EXPECT_EQ(alone, std::vector<glm::vec3>{glm::vec3(0, 0, 1)})
        << "a mesh of one position and no triangles: one normal, the fallback (0, 0, 1); seen " << alone.size()
        << " normal(s)" << (alone.empty() ? "" : ", the first ") << (alone.empty() ? glm::vec3(0) : alone[0]);
}

TEST(Normals, ReversedWindingFlipsEveryNormal) {
    test::points(5);
    // Swapping corners 1 and 2 keeps corner 0, so every cross product is exactly negated and
    // every corner angle unchanged: the normals flip bit for bit. (The classic symptom of a
    // mesh wound the wrong way: lit from the side opposite the light, a dark bunny.)
    const Mesh m = uv_sphere(8, 16);
    const Mesh r = reversed(m);
    const auto f = face_normals(m), fr = face_normals(r);
    for (std::size_t t = 0; t < f.size(); ++t)
        EXPECT_EQ(fr[t], -f[t]) << "triangle " << t << " with corners 1 and 2 swapped: its normal must be exactly "
                                << "the negated " << -f[t] << ", seen " << fr[t];
    for (NormalWeighting w : {NormalWeighting::area, NormalWeighting::angle}) {
        const auto n = vertex_normals(m, w), nr = vertex_normals(r, w);
        for (std::size_t v = 0; v < n.size(); ++v) {
            EXPECT_EQ(nr[v], -n[v]) << (w == NormalWeighting::area ? "area" : "angle") << " weighting, vertex " << v
                                    << " of the sphere wound the other way: expected the negated " << -n[v]
                                    << ", seen " << nr[v];
            EXPECT_LT(glm::dot(nr[v], m.positions[v]), 0.0f)  // now inward
                << "vertex " << v << " of the sphere wound inward: its normal " << nr[v]
                << " should point into the sphere (a negative dot product with the position " << m.positions[v]
                << ")";
        }
    }
}

// ---------------------------------------------------------------------------------------
// Normals from the OBJ file

TEST(EnsureVertexNormals, KeepsTheObjNormalsUnlessAskedToRecompute) {
    test::points(5);
    // A square in z = 0 whose file normals are deliberately not the geometric +z, so that
    // keeping them and recomputing them give visibly different results.
    const std::string text =
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 1 0\nvn 1 0 0\nf 1//1 2//1 3//2 4//2\n";
    Mesh m = parse_obj(text, "square.obj");
    const std::vector<glm::vec3> file_normals = m.normals;
    const Mesh before = m;
    ensure_vertex_normals(m, NormalWeighting::area);
    EXPECT_EQ(m.normals, file_normals) << "every corner has a file normal (vn): ensure_vertex_normals() without "
                                          "recompute keeps the file's normals (0,1,0) and (1,0,0) as they are";
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(m.triangles[t].corners[k].normal, before.triangles[t].corners[k].normal)
                << "triangle " << t << " corner " << k << ": without recompute its normal index stays "
                << before.triangles[t].corners[k].normal << " (the file's), seen " << m.triangles[t].corners[k].normal;

    ensure_vertex_normals(m, NormalWeighting::area, /*recompute=*/true);
    ASSERT_EQ(m.normals.size(), m.positions.size())
        << "recomputed: one normal per position (4), seen " << m.normals.size();
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
        for (const Corner& c : m.triangles[t].corners) {
            EXPECT_EQ(c.normal, c.position) << "recomputed, triangle " << t << ": a corner's normal index is its "
                                            << "position index " << c.position << ", seen " << c.normal;
            EXPECT_EQ(m.normals[c.normal], glm::vec3(0, 0, 1))
                << "recomputed, triangle " << t << ": the square lies in z = 0, counter-clockwise, so every "
                << "normal is (0, 0, 1); seen " << m.normals[c.normal]
                << (m.normals[c.normal] == glm::vec3(0, 1, 0) || m.normals[c.normal] == glm::vec3(1, 0, 0)
                        ? " (the file's normal: recompute=true must replace them)" : "");
        }
}

TEST(EnsureVertexNormals, ComputesThemWhenSomeCornerHasNone) {
    test::points(4);
    // One face with normals, one without: the file's normals cannot serve every corner, so
    // all are recomputed (mixing the two would shade the faces inconsistently).
    Mesh m = parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 1 0\nf 1//1 2//1 3//1\nf 1 3 4\n", "mixed.obj");
    EXPECT_FALSE(every_corner_has_normal(m)) << "the face `f 1 3 4` has no normals, so not every corner has one";
    ensure_vertex_normals(m, NormalWeighting::angle);
    EXPECT_TRUE(every_corner_has_normal(m)) << "after ensure_vertex_normals() every corner must have a normal";
    ASSERT_EQ(m.normals.size(), 4u) << "some corner had no file normal, so all are recomputed: one per position "
                                       "(4), seen "
                                    << m.normals.size();
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
        for (const Corner& c : m.triangles[t].corners) {
            EXPECT_EQ(c.normal, c.position) << "triangle " << t << ": a recomputed corner's normal index is its "
                                            << "position index " << c.position << ", seen " << c.normal;
            EXPECT_EQ(m.normals[c.normal], glm::vec3(0, 0, 1))
                << "triangle " << t << ": the square lies in z = 0, so every recomputed normal is (0, 0, 1); seen "
                << m.normals[c.normal] << " (mixing in the file's (0, 1, 0) would shade the faces differently)";
        }
}

TEST(VertexNormals, BunnyHasUnitNormalsPointingOutward) {
    test::points(6);
    // An independent check on real data: the bunny is closed and wound outward, so the
    // normal-weighted "flux" Σ n_v·(p_v − centre) over its vertices is positive, every
    // vertex normal is unit, and it agrees in direction with most of its faces.
    Mesh bunny = load_obj(test::asset("meshes/bunny.obj"));
    normalize_to_unit_radius(bunny, 1.0f);
    const auto faces = face_normals(bunny);
    for (NormalWeighting w : {NormalWeighting::area, NormalWeighting::angle}) {
        const auto n = vertex_normals(bunny, w);
        const char* weighting = w == NormalWeighting::area ? "area" : "angle";
        ASSERT_EQ(n.size(), 1839u) << "the bunny has 1839 positions, so 1839 vertex normals; seen " << n.size();
        for (std::size_t v = 0; v < n.size(); ++v)
            EXPECT_NEAR(glm::length(n[v]), 1.0f, 1e-6f)
                << weighting << " weighting, bunny vertex " << v << ": the normal " << n[v] << " has length "
                << glm::length(n[v]) << ", expected 1";
        double flux = 0;
        for (std::size_t v = 0; v < n.size(); ++v) flux += glm::dot(n[v], bunny.positions[v]);
        EXPECT_GT(flux, 0.0) << weighting << " weighting: Σ n·p over the bunny's vertices is " << flux
                             << ", expected > 0 (outward normals); the normals point inward: cross product "
                                "operands swapped?";
        // Each face normal is within 90° of the vertex normals at its corners, save at a few
        // sharp creases: demand it for 99% of the corners.
        std::size_t agree = 0, corners = 0;
        for (std::size_t t = 0; t < bunny.triangles.size(); ++t)
            for (const Corner& c : bunny.triangles[t].corners) {
                ++corners;
                agree += glm::dot(faces[t], n[c.position]) > 0.0f;
            }
        EXPECT_GE(static_cast<double>(agree), 0.99 * static_cast<double>(corners))
            << weighting << " weighting: only " << agree << " of " << corners << " corners have a vertex normal "
            << "within 90° of their face's normal, expected at least 99%; is each face's weight added to the "
               "vertices of that face?";
    }
}

// ---------------------------------------------------------------------------------------
// The chapter program

TEST(Program, WritesItsFiles) {
    test::points(4);
    const fs::path dir = test::output_dir();
    const test::ProgramRun run = test::run_chapter("--out '" + dir.string() + "'");
    ASSERT_EQ(run.exit_code, 0)
        << "the chapter program stopped with exit code " << run.exit_code << ", expected 0; it said: "
        << run.err;
    for (const char* name : {"bunny_flat_lit.png", "bunny_normals.png", "cube_area_vs_angle.png",
                             "bunny_area_vs_angle.png", "cube_area_vs_angle.csv"}) {
        EXPECT_TRUE(fs::exists(dir / name)) << "the program did not write " << name;
        EXPECT_NE(run.out.find(name), std::string::npos) << "the program should say it wrote " << name;
    }
    const Image flat = read_image(dir / "bunny_flat_lit.png");
    ASSERT_EQ(flat.width, 400) << "bunny_flat_lit.png should be 400 x 400 pixels, seen " << flat.width << " x "
                               << flat.height;
    ASSERT_EQ(flat.height, 400) << "bunny_flat_lit.png should be 400 x 400 pixels, seen " << flat.width << " x "
                                << flat.height;
    // Grey (a white light on a white surface), with the corners of the image background.
    long long covered = 0;
    long long coloured = 0;
    for (const Rgb8& p : flat.pixels) {
        coloured += !(p.r == p.g && p.g == p.b);
        covered += p.r != 0;
    }
    EXPECT_EQ(coloured, 0) << coloured << " pixels of bunny_flat_lit.png are not grey; a white light on a white "
                           << "surface gives r = g = b everywhere";
    EXPECT_EQ(flat.at(0, 0), Rgb8{}) << "the top-left corner of bunny_flat_lit.png is background, expected black";
    EXPECT_EQ(flat.at(399, 399), Rgb8{}) << "the bottom-right corner of bunny_flat_lit.png is background, expected "
                                            "black";
    EXPECT_GT(covered, 20000)  // the bunny fills a good part of the view from camera 1
        << "only " << covered << " lit pixels in bunny_flat_lit.png, expected more than 20000: the bunny fills a "
        << "good part of the view; are the faces lit from the wrong side (normals inward)?";
    // The normals image: every covered pixel decodes to a unit vector (up to 8-bit rounding,
    // at most 1/255 per channel), facing the camera (+z in camera 1's world) mostly.
    const Image normals = read_image(dir / "bunny_normals.png");
    long long facing = 0, seen = 0;
    for (const Rgb8& p : normals.pixels) {
        if (p == Rgb8{}) continue;
        const glm::vec3 n = glm::vec3(p.r, p.g, p.b) / 255.0f * 2.0f - 1.0f;
        EXPECT_NEAR(glm::length(n), 1.0f, 0.015f)
            << "a pixel of bunny_normals.png, " << ::testing::PrintToString(p) << ", decodes (c/255·2 − 1) to "
            << n << " of length " << glm::length(n) << ", expected a unit vector (±0.015 for 8-bit rounding)";
        ++seen;
        facing += n.z > 0.0f;
    }
    EXPECT_GT(facing, seen * 9 / 10) << "only " << facing << " of " << seen << " covered pixels of "
                                     << "bunny_normals.png face the camera (z > 0), expected more than 90%";
    EXPECT_NE(run.out.find("ms"), std::string::npos) << "the program should print each stage's time in ms";
}

TEST(Program, FlatLitBunnyMatchesItsGolden) {
    test::points(5);
    const fs::path dir = test::output_dir();
    const test::ProgramRun run = test::run_chapter("--out '" + dir.string() + "'");
    ASSERT_EQ(run.exit_code, 0)
        << "the chapter program stopped with exit code " << run.exit_code << ", expected 0; it said: "
        << run.err;
    // The picture is lit by face normals: face_normal() is checked first, so that a broken one
    // is named as such rather than as a picture that differs.
    ASSERT_EQ(face_normal({glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}), glm::vec3(0, 0, 1))
        << "this test needs face_normal(), which is broken: see FaceNormal.RightHandedUnitAndExact (the bunny "
           "is lit by its face normals)";
    // Threshold: RMSE ≤ 1 (8-bit units) and ≤ 0.5% of pixels off by more than 1, which lets a
    // handful of edge pixels change with a legitimate rounding change, no more.
    test::expect_matches_golden(read_image(dir / "bunny_flat_lit.png"), "05_normals_bunny_flat_lit",
                                {1.0, 0.5});
}

TEST(Program, RefusesBadOptions) {
    test::points(2);
    const test::ProgramRun bad = test::run_chapter("--weighting volume --out /tmp/unused-ch05");
    EXPECT_EQ(bad.exit_code, 1) << "--weighting volume is not a weighting (area or angle): the program should "
                                   "stop with exit code 1, seen "
                                << bad.exit_code;
    EXPECT_NE(bad.err.find("chapter-05: error:"), std::string::npos)
        << "--weighting volume: the error should start \"chapter-05: error:\"; it said: " << bad.err;
    const test::ProgramRun missing = test::run_chapter("--mesh no/such/file.obj --out /tmp/unused-ch05");
    EXPECT_EQ(missing.exit_code, 1) << "--mesh no/such/file.obj does not exist: the program should stop with exit "
                                       "code 1, seen "
                                    << missing.exit_code;
    EXPECT_NE(missing.err.find("chapter-05: error:"), std::string::npos)
        << "--mesh no/such/file.obj: the error should start \"chapter-05: error:\"; it said: " << missing.err;
}
