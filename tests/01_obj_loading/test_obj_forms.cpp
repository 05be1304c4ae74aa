// Chapter 01: the OBJ loader on small hand-written meshes whose every number is known.

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>

#include <glm/geometric.hpp>

#include "motor/mesh.hpp"
#include "motor/obj.hpp"
#include "test_support.hpp"

namespace {

using motor::Corner;
using motor::Mesh;

Mesh load(const std::string& relative) { return motor::load_obj(motor::test::asset(relative)); }

// The z component of (p1 − p0) × (p2 − p0), in double: twice the signed area seen from +z.
double signed_double_area_z(const Mesh& mesh, const motor::Triangle& t) {
    const glm::dvec3 p0 = mesh.positions[t.corners[0].position];
    const glm::dvec3 p1 = mesh.positions[t.corners[1].position];
    const glm::dvec3 p2 = mesh.positions[t.corners[2].position];
    return glm::cross(p1 - p0, p2 - p0).z;
}

// Volume enclosed by a closed mesh, by the divergence theorem: Σ p0 · (p1 × p2) / 6.
// Positive when every triangle is counter-clockwise seen from outside.
double signed_volume(const Mesh& mesh) {
    double volume = 0;
    for (const motor::Triangle& t : mesh.triangles) {
        const glm::dvec3 p0 = mesh.positions[t.corners[0].position];
        const glm::dvec3 p1 = mesh.positions[t.corners[1].position];
        const glm::dvec3 p2 = mesh.positions[t.corners[2].position];
        volume += glm::dot(p0, glm::cross(p1, p2)) / 6.0;
    }
    return volume;
}

// True when every directed edge appears once and its reverse once: a closed, consistently
// wound surface.
bool closed_and_consistent(const Mesh& mesh) {
    std::map<std::pair<int, int>, int> directed;
    for (const motor::Triangle& t : mesh.triangles)
        for (int i = 0; i < 3; ++i) ++directed[{t.corners[i].position, t.corners[(i + 1) % 3].position}];
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        if (count != 1 || reverse == directed.end() || reverse->second != 1) return false;
    }
    return true;
}

// The unit square of the quad_*.obj files: 4 positions, 2 triangles fanned from corner 0
// (positions 0 1 2 and 0 2 3), counter-clockwise seen from +z, total area 1.
void expect_unit_square(const Mesh& mesh) {
    ASSERT_EQ(mesh.positions.size(), 4u);
    ASSERT_EQ(mesh.triangles.size(), 2u);
    const std::array<std::array<int, 3>, 2> fan = {{{0, 1, 2}, {0, 2, 3}}};
    double area = 0;
    for (std::size_t t = 0; t < 2; ++t) {
        for (int i = 0; i < 3; ++i) EXPECT_EQ(mesh.triangles[t].corners[i].position, fan[t][i]);
        EXPECT_GT(signed_double_area_z(mesh, mesh.triangles[t]), 0.0) << "triangle " << t << " is clockwise";
        area += signed_double_area_z(mesh, mesh.triangles[t]) / 2;
    }
    EXPECT_DOUBLE_EQ(area, 1.0);
    ASSERT_EQ(mesh.groups.size(), 1u);
    for (const motor::Triangle& t : mesh.triangles) EXPECT_EQ(t.group, 0);
}

// At every corner the uv is the (x, y) of the corner's position (the files are written so).
void expect_uv_is_xy(const Mesh& mesh) {
    for (const motor::Triangle& t : mesh.triangles)
        for (const Corner& c : t.corners) {
            ASSERT_GE(c.uv, 0);
            ASSERT_LT(c.uv, static_cast<int>(mesh.uvs.size()));
            EXPECT_EQ(mesh.uvs[c.uv].x, mesh.positions[c.position].x);
            EXPECT_EQ(mesh.uvs[c.uv].y, mesh.positions[c.position].y);
        }
}

// Every corner uses normal 2 of the file (index 1), +z; normal 1 is the decoy −z.
void expect_normal_is_plus_z(const Mesh& mesh) {
    ASSERT_EQ(mesh.normals.size(), 2u);
    EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, -1));
    for (const motor::Triangle& t : mesh.triangles)
        for (const Corner& c : t.corners) {
            EXPECT_EQ(c.normal, 1);
            EXPECT_EQ(mesh.normals[1], glm::vec3(0, 0, 1));
        }
}

TEST(ObjFaceForms, PositionsOnly) {
    motor::test::points(2);
    const Mesh mesh = load("meshes/quad_v.obj");
    expect_unit_square(mesh);
    EXPECT_TRUE(mesh.uvs.empty());
    EXPECT_TRUE(mesh.normals.empty());
    for (const motor::Triangle& t : mesh.triangles)
        for (const Corner& c : t.corners) {
            EXPECT_EQ(c.uv, -1);
            EXPECT_EQ(c.normal, -1);
        }
}

TEST(ObjFaceForms, PositionAndUv) {
    motor::test::points(3);
    const Mesh mesh = load("meshes/quad_vt.obj");
    expect_unit_square(mesh);
    ASSERT_EQ(mesh.uvs.size(), 4u);
    expect_uv_is_xy(mesh);  // fails if the vt index is taken from the v index
    for (const motor::Triangle& t : mesh.triangles)
        for (const Corner& c : t.corners) EXPECT_EQ(c.normal, -1);
}

TEST(ObjFaceForms, PositionAndNormal) {
    motor::test::points(3);
    const Mesh mesh = load("meshes/quad_vn.obj");
    expect_unit_square(mesh);
    EXPECT_TRUE(mesh.uvs.empty());
    expect_normal_is_plus_z(mesh);  // fails if "v//vn" is read as "v/vt"
    for (const motor::Triangle& t : mesh.triangles)
        for (const Corner& c : t.corners) EXPECT_EQ(c.uv, -1);
}

TEST(ObjFaceForms, PositionUvAndNormal) {
    motor::test::points(3);
    const Mesh mesh = load("meshes/quad_vtvn.obj");
    expect_unit_square(mesh);
    ASSERT_EQ(mesh.uvs.size(), 4u);
    expect_uv_is_xy(mesh);
    expect_normal_is_plus_z(mesh);
}

TEST(ObjFaceForms, NegativeIndicesCountBackFromTheFaceLine) {
    motor::test::points(3);
    const Mesh mesh = load("meshes/negative_indices.obj");
    ASSERT_EQ(mesh.positions.size(), 4u);
    ASSERT_EQ(mesh.uvs.size(), 4u);
    ASSERT_EQ(mesh.triangles.size(), 2u);
    // Resolved by hand in the file's header: f 1/1 2/2 3/3 and f 2/2 4/4 3/3.
    const std::array<std::array<int, 3>, 2> expected = {{{0, 1, 2}, {1, 3, 2}}};
    for (std::size_t t = 0; t < 2; ++t)
        for (int i = 0; i < 3; ++i) {
            EXPECT_EQ(mesh.triangles[t].corners[i].position, expected[t][i]);
            EXPECT_EQ(mesh.triangles[t].corners[i].uv, expected[t][i]);
        }
    expect_uv_is_xy(mesh);
    for (const motor::Triangle& t : mesh.triangles) EXPECT_GT(signed_double_area_z(mesh, t), 0.0);
}

TEST(ObjTriangulation, PentagonIsAFanOfThreeTrianglesOfArea8) {
    motor::test::points(2);
    const Mesh mesh = load("meshes/pentagon.obj");
    ASSERT_EQ(mesh.positions.size(), 5u);
    ASSERT_EQ(mesh.triangles.size(), 3u);  // n − 2 for n = 5
    // The fan (c0, ci, ci+1) and each triangle's area by the shoelace formula, by hand:
    // (0,0) (2,0) (3,2) → 2; (0,0) (3,2) (1,3) → 3.5; (0,0) (1,3) (−1,2) → 2.5.
    const std::array<std::array<int, 3>, 3> fan = {{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}};
    const std::array<double, 3> area = {2.0, 3.5, 2.5};
    double total = 0;
    for (std::size_t t = 0; t < 3; ++t) {
        for (int i = 0; i < 3; ++i) EXPECT_EQ(mesh.triangles[t].corners[i].position, fan[t][i]);
        const double a = signed_double_area_z(mesh, mesh.triangles[t]) / 2;
        EXPECT_DOUBLE_EQ(a, area[t]);  // positive: the winding of the polygon is kept
        total += a;
    }
    EXPECT_DOUBLE_EQ(total, 8.0);
}

TEST(ObjGroups, GroupsAndMaterialNames) {
    motor::test::points(3);
    const Mesh mesh = load("meshes/groups.obj");
    ASSERT_EQ(mesh.groups.size(), 2u);
    EXPECT_EQ(mesh.groups[0].name, "a");
    EXPECT_EQ(mesh.groups[0].material, "red");
    EXPECT_EQ(mesh.groups[1].name, "b");
    EXPECT_EQ(mesh.groups[1].material, "blue");
    ASSERT_EQ(mesh.triangles.size(), 3u);
    EXPECT_EQ(mesh.triangles[0].group, 0);
    EXPECT_EQ(mesh.triangles[1].group, 1);
    EXPECT_EQ(mesh.triangles[2].group, 1);
}

TEST(ObjGroups, UsemtlSplitsAGroupAndRepeatingItDoesNot) {
    motor::test::points(2);
    const Mesh mesh = motor::parse_obj(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
        "o thing\nf 1 2 3\nusemtl m1\nf 1 2 3\nusemtl m1\nf 1 2 3\nusemtl m2\nf 1 2 3\n"
        "g two names\nf 1 2 3\n",
        "memory.obj");
    ASSERT_EQ(mesh.groups.size(), 4u);
    const std::array<std::pair<const char*, const char*>, 4> expected = {
        {{"thing", ""}, {"thing", "m1"}, {"thing", "m2"}, {"two names", "m2"}}};
    for (std::size_t g = 0; g < 4; ++g) {
        EXPECT_EQ(mesh.groups[g].name, expected[g].first);
        EXPECT_EQ(mesh.groups[g].material, expected[g].second);
    }
    const std::array<int, 5> group_of = {0, 1, 1, 2, 3};
    ASSERT_EQ(mesh.triangles.size(), 5u);
    for (std::size_t t = 0; t < 5; ++t) EXPECT_EQ(mesh.triangles[t].group, group_of[t]);
}

TEST(ObjMeshes, CubeSharesEightPositionsAndFourUvs) {
    motor::test::points(4);
    const Mesh mesh = load("meshes/cube.obj");
    EXPECT_EQ(mesh.positions.size(), 8u);
    EXPECT_EQ(mesh.triangles.size(), 12u);
    EXPECT_EQ(mesh.uvs.size(), 4u);  // 4 shared vt lines, not 24
    EXPECT_TRUE(mesh.normals.empty());
    const std::array<const char*, 6> names = {"px", "nx", "py", "ny", "pz", "nz"};
    ASSERT_EQ(mesh.groups.size(), 6u);
    for (std::size_t g = 0; g < 6; ++g) EXPECT_EQ(mesh.groups[g].name, names[g]);
    // Each group's two triangles face out along its axis: px → +x, nx → −x, ...
    const std::array<glm::dvec3, 6> outward = {{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
    std::array<int, 6> per_group{};
    for (const motor::Triangle& t : mesh.triangles) {
        ASSERT_GE(t.group, 0);
        ASSERT_LT(t.group, 6);
        ++per_group[t.group];
        const glm::dvec3 p0 = mesh.positions[t.corners[0].position];
        const glm::dvec3 p1 = mesh.positions[t.corners[1].position];
        const glm::dvec3 p2 = mesh.positions[t.corners[2].position];
        const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
        EXPECT_EQ(n / glm::length(n), outward[t.group]) << "group " << names[t.group];
        for (const Corner& c : t.corners) EXPECT_GE(c.uv, 0);
    }
    for (int count : per_group) EXPECT_EQ(count, 2);
    EXPECT_TRUE(closed_and_consistent(mesh));
    EXPECT_DOUBLE_EQ(signed_volume(mesh), 1.0);
}

TEST(ObjMeshes, TetrahedronIsClosedWithVolumeEightThirds) {
    motor::test::points(3);
    const Mesh mesh = load("meshes/tetrahedron.obj");
    EXPECT_EQ(mesh.positions.size(), 4u);
    EXPECT_EQ(mesh.triangles.size(), 4u);
    EXPECT_TRUE(closed_and_consistent(mesh));
    EXPECT_NEAR(signed_volume(mesh), 8.0 / 3.0, 1e-12);
}

TEST(ObjSyntax, AcceptedVariants) {
    motor::test::points(2);
    // CRLF and lone CR line endings, a byte order mark, tabs, '+' signs, exponents, a
    // vertex colour, a vt with w, comments, and statements Motor skips (s, mtllib, l, p).
    const std::string text =
        "\xEF\xBB\xBF# comment\r\n"
        "mtllib scene.mtl\r\n"
        "v\t+1.0 0 0\r"
        "v -1.5e+0 2.5E-1 .5 1 0 0\n"
        "v 0. -.25 3e1\n"
        "vt 0.5 0.25 0\n"
        "vn 0 0 2\n"
        "s off\n"
        "l 1 2\n"
        "p 3\n"
        "   f 1/1/1\t2/1/1 3/1/1   \n";
    const Mesh mesh = motor::parse_obj(text, "variants.obj");
    ASSERT_EQ(mesh.positions.size(), 3u);
    EXPECT_EQ(mesh.positions[0], glm::vec3(1, 0, 0));
    EXPECT_EQ(mesh.positions[1], glm::vec3(-1.5f, 0.25f, 0.5f));
    EXPECT_EQ(mesh.positions[2], glm::vec3(0, -0.25f, 30));
    ASSERT_EQ(mesh.uvs.size(), 1u);
    EXPECT_EQ(mesh.uvs[0], glm::vec2(0.5f, 0.25f));
    ASSERT_EQ(mesh.normals.size(), 1u);
    EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1));  // made unit length
    ASSERT_EQ(mesh.triangles.size(), 1u);
}

// Real files have faces of more than 255 corners, which tinyobjloader counts in one byte
// (a 1024-gon says 0): the loader takes the count from its own pass, up to the cap.
TEST(ObjTriangulation, LargestPolygonTheCapAllows) {
    motor::test::points(1);
    // A convex n-gon on the unit circle: n − 2 fan triangles, area n/2 · sin(2π/n).
    const int n = motor::max_obj_face_corners;
    std::string text, face = "f";
    for (int i = 0; i < n; ++i) {
        const double a = 2 * 3.14159265358979323846 * i / n;
        text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
        face.append(" ").append(std::to_string(i + 1));  // not " " + ...: a false -Wrestrict in GCC 12
    }
    const Mesh mesh = motor::parse_obj(text + face + "\n", "polygon.obj");
    ASSERT_EQ(mesh.triangles.size(), static_cast<std::size_t>(n - 2));
    double area = 0;
    for (const motor::Triangle& t : mesh.triangles) {
        EXPECT_EQ(t.corners[0].position, 0);
        area += signed_double_area_z(mesh, t) / 2;
    }
    // std::to_string keeps 6 decimals and float rounding adds < 6e-8: each vertex moves by
    // less than 1e-6, so the area changes by less than perimeter (< 2π) × 1e-6 < 1e-5.
    EXPECT_NEAR(area, n / 2.0 * std::sin(2 * 3.14159265358979323846 / n), 1e-5);
}

}  // namespace
