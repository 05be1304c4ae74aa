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

/// A triangle's position indices for a message: "(0, 2, 3)".
std::string indices_text(const motor::Triangle& t) {
    std::string text = "(";  // appended, not a chain of operator+ (on which GCC 12 warns falsely, -Wrestrict)
    for (int i = 0; i < 3; ++i) text.append(i ? ", " : "").append(std::to_string(t.corners[i].position));
    return text.append(")");
}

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
    ASSERT_EQ(mesh.positions.size(), 4u) << "the unit square: " << mesh.positions.size()
                                         << " positions loaded, expected its 4 v lines";
    ASSERT_EQ(mesh.triangles.size(), 2u) << "the unit square: " << mesh.triangles.size()
                                         << " triangles, expected 2 (one quad face split into n - 2 = 2)";
    const std::array<std::array<int, 3>, 2> fan = {{{0, 1, 2}, {0, 2, 3}}};
    double area = 0;
    for (std::size_t t = 0; t < 2; ++t) {
        for (int i = 0; i < 3; ++i)
            EXPECT_EQ(mesh.triangles[t].corners[i].position, fan[t][i])
                << "the unit square: triangle " << t << " has positions " << indices_text(mesh.triangles[t])
                << ", expected (" << fan[t][0] << ", " << fan[t][1] << ", " << fan[t][2]
                << "): a fan from corner 0, indices 0-based (the file's 1 is position 0)";
        EXPECT_GT(signed_double_area_z(mesh, mesh.triangles[t]), 0.0)
            << "the unit square: triangle " << t << " " << indices_text(mesh.triangles[t])
            << " is clockwise seen from +z: the fan must keep the face's order";
        area += signed_double_area_z(mesh, mesh.triangles[t]) / 2;
    }
    EXPECT_DOUBLE_EQ(area, 1.0) << "the unit square's two triangles have signed area " << area << ", expected 1";
    ASSERT_EQ(mesh.groups.size(), 1u) << "the unit square: " << mesh.groups.size()
                                      << " groups, expected 1 (a file with no g or o line has one group)";
    for (const motor::Triangle& t : mesh.triangles)
        EXPECT_EQ(t.group, 0) << "the unit square: a triangle is in group " << t.group << ", expected 0";
}

// At every corner the uv is the (x, y) of the corner's position (the files are written so).
void expect_uv_is_xy(const Mesh& mesh) {
    for (const motor::Triangle& t : mesh.triangles)
        for (const Corner& c : t.corners) {
            ASSERT_GE(c.uv, 0) << "a corner of position " << c.position << " has no uv (index " << c.uv
                               << "), but the face gives one (v/vt)";
            ASSERT_LT(c.uv, static_cast<int>(mesh.uvs.size()))
                << "a corner has uv index " << c.uv << ", but only " << mesh.uvs.size() << " vt lines were read";
            const std::string seen = "the corner at position " + std::to_string(c.position) + " " +
                                     motor::test::fixed(mesh.positions[c.position]) + " has uv " +
                                     std::to_string(c.uv) + " " + motor::test::fixed(mesh.uvs[c.uv]) +
                                     ", expected the position's (x, y): is the vt index read from its own slot?";
            EXPECT_EQ(mesh.uvs[c.uv].x, mesh.positions[c.position].x) << seen;
            EXPECT_EQ(mesh.uvs[c.uv].y, mesh.positions[c.position].y) << seen;
        }
}

// Every corner uses normal 2 of the file (index 1), +z; normal 1 is the decoy −z.
void expect_normal_is_plus_z(const Mesh& mesh) {
    ASSERT_EQ(mesh.normals.size(), 2u) << mesh.normals.size() << " normals loaded, expected the file's 2 vn lines";
    EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, -1)) << "the first vn is " << mesh.normals[0]
                                                    << ", expected the file's (0, 0, -1), in file order";
    for (const motor::Triangle& t : mesh.triangles)
        for (const Corner& c : t.corners) {
            EXPECT_EQ(c.normal, 1) << "the corner at position " << c.position << " has normal index " << c.normal
                                   << ", expected 1 (the file's vn 2, 0-based): is the third slot of v/vt/vn or v//vn "
                                      "read for the normal?";
            EXPECT_EQ(mesh.normals[1], glm::vec3(0, 0, 1)) << "the second vn is " << mesh.normals[1]
                                                           << ", expected (0, 0, 1)";
        }
}

TEST(ObjFaceForms, PositionsOnly) {
    motor::test::points(2);
    const Mesh mesh = load("meshes/quad_v.obj");
    expect_unit_square(mesh);
    EXPECT_TRUE(mesh.uvs.empty()) << "quad_v.obj has no vt line, but " << mesh.uvs.size() << " uvs were loaded";
    EXPECT_TRUE(mesh.normals.empty()) << "quad_v.obj has no vn line, but " << mesh.normals.size()
                                      << " normals were loaded";
    for (const motor::Triangle& t : mesh.triangles)
        for (const Corner& c : t.corners) {
            EXPECT_EQ(c.uv, -1) << "a corner of \"f v\" faces has uv index " << c.uv << ", expected -1 (none)";
            EXPECT_EQ(c.normal, -1) << "a corner of \"f v\" faces has normal index " << c.normal
                                    << ", expected -1 (none)";
        }
}

TEST(ObjFaceForms, PositionAndUv) {
    motor::test::points(3);
    const Mesh mesh = load("meshes/quad_vt.obj");
    expect_unit_square(mesh);
    ASSERT_EQ(mesh.uvs.size(), 4u) << "quad_vt.obj: " << mesh.uvs.size() << " uvs loaded, expected its 4 vt lines";
    expect_uv_is_xy(mesh);  // fails if the vt index is taken from the v index
    for (const motor::Triangle& t : mesh.triangles)
        for (const Corner& c : t.corners)
            EXPECT_EQ(c.normal, -1) << "a corner of \"f v/vt\" faces has normal index " << c.normal
                                    << ", expected -1 (none)";
}

TEST(ObjFaceForms, PositionAndNormal) {
    motor::test::points(3);
    const Mesh mesh = load("meshes/quad_vn.obj");
    expect_unit_square(mesh);
    EXPECT_TRUE(mesh.uvs.empty()) << "quad_vn.obj has no vt line, but " << mesh.uvs.size() << " uvs were loaded";
    expect_normal_is_plus_z(mesh);  // fails if "v//vn" is read as "v/vt"
    for (const motor::Triangle& t : mesh.triangles)
        for (const Corner& c : t.corners)
            EXPECT_EQ(c.uv, -1) << "a corner of \"f v//vn\" faces has uv index " << c.uv
                                << ", expected -1 (the empty slot between the slashes): is v//vn read as v/vt?";
}

TEST(ObjFaceForms, PositionUvAndNormal) {
    motor::test::points(3);
    const Mesh mesh = load("meshes/quad_vtvn.obj");
    expect_unit_square(mesh);
    ASSERT_EQ(mesh.uvs.size(), 4u) << "quad_vtvn.obj: " << mesh.uvs.size() << " uvs loaded, expected its 4 vt lines";
    expect_uv_is_xy(mesh);
    expect_normal_is_plus_z(mesh);
}

TEST(ObjFaceForms, NegativeIndicesCountBackFromTheFaceLine) {
    motor::test::points(3);
    const Mesh mesh = load("meshes/negative_indices.obj");
    ASSERT_EQ(mesh.positions.size(), 4u) << "negative_indices.obj: " << mesh.positions.size()
                                         << " positions, expected 4";
    ASSERT_EQ(mesh.uvs.size(), 4u) << "negative_indices.obj: " << mesh.uvs.size() << " uvs, expected 4";
    ASSERT_EQ(mesh.triangles.size(), 2u) << "negative_indices.obj: " << mesh.triangles.size()
                                         << " triangles, expected 2";
    // Resolved by hand in the file's header: f 1/1 2/2 3/3 and f 2/2 4/4 3/3.
    const std::array<std::array<int, 3>, 2> expected = {{{0, 1, 2}, {1, 3, 2}}};
    for (std::size_t t = 0; t < 2; ++t)
        for (int i = 0; i < 3; ++i) {
            const std::string which = "triangle " + std::to_string(t) + ", corner " + std::to_string(i) + ": ";
            const char* rule = ": -1 is the last vertex read so far, so -k on a face line is count - k (0-based)";
            EXPECT_EQ(mesh.triangles[t].corners[i].position, expected[t][i])
                << which << "position " << mesh.triangles[t].corners[i].position << ", expected " << expected[t][i]
                << rule;
            EXPECT_EQ(mesh.triangles[t].corners[i].uv, expected[t][i])
                << which << "uv " << mesh.triangles[t].corners[i].uv << ", expected " << expected[t][i] << rule;
        }
    expect_uv_is_xy(mesh);
    for (const motor::Triangle& t : mesh.triangles)
        EXPECT_GT(signed_double_area_z(mesh, t), 0.0) << "triangle " << indices_text(t)
                                                      << " is clockwise seen from +z, expected counter-clockwise";
}

TEST(ObjTriangulation, PentagonIsAFanOfThreeTrianglesOfArea8) {
    motor::test::points(2);
    const Mesh mesh = load("meshes/pentagon.obj");
    ASSERT_EQ(mesh.positions.size(), 5u) << "pentagon.obj: " << mesh.positions.size() << " positions, expected 5";
    ASSERT_EQ(mesh.triangles.size(), 3u)  // n − 2 for n = 5
        << "pentagon.obj: " << mesh.triangles.size() << " triangles, expected n - 2 = 3 for its 5-corner face";
    // The fan (c0, ci, ci+1) and each triangle's area by the shoelace formula, by hand:
    // (0,0) (2,0) (3,2) → 2; (0,0) (3,2) (1,3) → 3.5; (0,0) (1,3) (−1,2) → 2.5.
    const std::array<std::array<int, 3>, 3> fan = {{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}};
    const std::array<double, 3> area = {2.0, 3.5, 2.5};
    double total = 0;
    for (std::size_t t = 0; t < 3; ++t) {
        for (int i = 0; i < 3; ++i)
            EXPECT_EQ(mesh.triangles[t].corners[i].position, fan[t][i])
                << "pentagon: triangle " << t << " has positions " << indices_text(mesh.triangles[t]) << ", expected ("
                << fan[t][0] << ", " << fan[t][1] << ", " << fan[t][2] << "): the fan (c0, ci, ci+1)";
        const double a = signed_double_area_z(mesh, mesh.triangles[t]) / 2;
        EXPECT_DOUBLE_EQ(a, area[t])  // positive: the winding of the polygon is kept
            << "pentagon: triangle " << t << " has signed area " << a << ", by hand " << area[t]
            << " (a negative area: the fan reversed the winding)";
        total += a;
    }
    EXPECT_DOUBLE_EQ(total, 8.0) << "the pentagon's triangles add up to area " << total << ", by hand 8";
}

TEST(ObjGroups, GroupsAndMaterialNames) {
    motor::test::points(3);
    const Mesh mesh = load("meshes/groups.obj");
    ASSERT_EQ(mesh.groups.size(), 2u) << "groups.obj: " << mesh.groups.size() << " groups, expected 2 (a, b)";
    const auto group_text = [&](std::size_t g) {
        return "group " + std::to_string(g) + " is (" + mesh.groups[g].name + ", material " + mesh.groups[g].material +
               ")";
    };
    EXPECT_EQ(mesh.groups[0].name, "a") << group_text(0) << ", expected (a, material red)";
    EXPECT_EQ(mesh.groups[0].material, "red") << group_text(0) << ", expected (a, material red)";
    EXPECT_EQ(mesh.groups[1].name, "b") << group_text(1) << ", expected (b, material blue)";
    EXPECT_EQ(mesh.groups[1].material, "blue") << group_text(1) << ", expected (b, material blue)";
    ASSERT_EQ(mesh.triangles.size(), 3u) << "groups.obj: " << mesh.triangles.size() << " triangles, expected 3";
    for (int t = 0; t < 3; ++t)
        EXPECT_EQ(mesh.triangles[t].group, t == 0 ? 0 : 1)
            << "groups.obj: triangle " << t << " is in group " << mesh.triangles[t].group << ", expected "
            << (t == 0 ? 0 : 1) << " (a face belongs to the group of the last g line before it)";
}

TEST(ObjGroups, UsemtlSplitsAGroupAndRepeatingItDoesNot) {
    motor::test::points(2);
    const Mesh mesh = motor::parse_obj(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
        "o thing\nf 1 2 3\nusemtl m1\nf 1 2 3\nusemtl m1\nf 1 2 3\nusemtl m2\nf 1 2 3\n"
        "g two names\nf 1 2 3\n",
        "memory.obj");
    std::string groups;
    for (const auto& g : mesh.groups) groups += " (" + g.name + ", " + g.material + ")";
    ASSERT_EQ(mesh.groups.size(), 4u) << mesh.groups.size() << " groups," << groups
                                      << "; expected 4: (thing, ) (thing, m1) (thing, m2) (two names, m2): a new usemtl "
                                         "starts a group, the same one repeated does not";
    const std::array<std::pair<const char*, const char*>, 4> expected = {
        {{"thing", ""}, {"thing", "m1"}, {"thing", "m2"}, {"two names", "m2"}}};
    for (std::size_t g = 0; g < 4; ++g) {
        const std::string seen = "group " + std::to_string(g) + " is (" + mesh.groups[g].name + ", " +
                                 mesh.groups[g].material + "), expected (" + expected[g].first + ", " +
                                 expected[g].second + ")";
        EXPECT_EQ(mesh.groups[g].name, expected[g].first) << seen << ": \"g two names\" keeps its whole name";
        EXPECT_EQ(mesh.groups[g].material, expected[g].second) << seen << ": a new g keeps the current material";
    }
    const std::array<int, 5> group_of = {0, 1, 1, 2, 3};
    ASSERT_EQ(mesh.triangles.size(), 5u) << mesh.triangles.size() << " triangles, expected 5";
    for (std::size_t t = 0; t < 5; ++t)
        EXPECT_EQ(mesh.triangles[t].group, group_of[t]) << "triangle " << t << " is in group " << mesh.triangles[t].group
                                                        << ", expected " << group_of[t];
}

TEST(ObjMeshes, CubeSharesEightPositionsAndFourUvs) {
    motor::test::points(4);
    const Mesh mesh = load("meshes/cube.obj");
    EXPECT_EQ(mesh.positions.size(), 8u) << "cube.obj: " << mesh.positions.size()
                                         << " positions, expected its 8 v lines (shared by the faces, not copied)";
    EXPECT_EQ(mesh.triangles.size(), 12u) << "cube.obj: " << mesh.triangles.size()
                                          << " triangles, expected 12 (6 quads, 2 each)";
    EXPECT_EQ(mesh.uvs.size(), 4u)  // 4 shared vt lines, not 24
        << "cube.obj: " << mesh.uvs.size() << " uvs, expected its 4 shared vt lines, not one a corner";
    EXPECT_TRUE(mesh.normals.empty()) << "cube.obj has no vn line, but " << mesh.normals.size()
                                      << " normals were loaded";
    const std::array<const char*, 6> names = {"px", "nx", "py", "ny", "pz", "nz"};
    ASSERT_EQ(mesh.groups.size(), 6u) << "cube.obj: " << mesh.groups.size() << " groups, expected 6";
    for (std::size_t g = 0; g < 6; ++g)
        EXPECT_EQ(mesh.groups[g].name, names[g]) << "cube.obj: group " << g << " is called " << mesh.groups[g].name
                                                 << ", expected " << names[g];
    // Each group's two triangles face out along its axis: px → +x, nx → −x, ...
    const std::array<glm::dvec3, 6> outward = {{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
    std::array<int, 6> per_group{};
    for (const motor::Triangle& t : mesh.triangles) {
        ASSERT_GE(t.group, 0) << "cube.obj: triangle " << indices_text(t) << " is in group " << t.group;
        ASSERT_LT(t.group, 6) << "cube.obj: triangle " << indices_text(t) << " is in group " << t.group
                              << ", but the cube has 6";
        ++per_group[t.group];
        const glm::dvec3 p0 = mesh.positions[t.corners[0].position];
        const glm::dvec3 p1 = mesh.positions[t.corners[1].position];
        const glm::dvec3 p2 = mesh.positions[t.corners[2].position];
        const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
        EXPECT_EQ(n / glm::length(n), outward[t.group])
            << "cube.obj, group " << names[t.group] << ": triangle " << indices_text(t) << " faces "
            << motor::test::fixed(n / glm::length(n)) << ", expected " << motor::test::fixed(outward[t.group])
            << " (counter-clockwise seen from outside)";
        for (const Corner& c : t.corners)
            EXPECT_GE(c.uv, 0) << "cube.obj: a corner of triangle " << indices_text(t)
                               << " has no uv, but every face gives one";
    }
    for (std::size_t g = 0; g < 6; ++g)
        EXPECT_EQ(per_group[g], 2) << "cube.obj: group " << names[g] << " has " << per_group[g]
                                   << " triangles, expected 2";
    EXPECT_TRUE(closed_and_consistent(mesh))
        << "cube.obj: some edge is not shared by exactly two triangles walking it in opposite directions (the "
           "positions are not shared, or a triangle is wound the other way)";
    EXPECT_DOUBLE_EQ(signed_volume(mesh), 1.0) << "cube.obj encloses a signed volume of " << signed_volume(mesh)
                                               << ", expected 1 (negative: wound inside out)";
}

TEST(ObjMeshes, TetrahedronIsClosedWithVolumeEightThirds) {
    motor::test::points(3);
    const Mesh mesh = load("meshes/tetrahedron.obj");
    EXPECT_EQ(mesh.positions.size(), 4u) << "tetrahedron.obj: " << mesh.positions.size() << " positions, expected 4";
    EXPECT_EQ(mesh.triangles.size(), 4u) << "tetrahedron.obj: " << mesh.triangles.size() << " triangles, expected 4";
    EXPECT_TRUE(closed_and_consistent(mesh))
        << "tetrahedron.obj: some edge is not shared by exactly two triangles walking it in opposite directions";
    EXPECT_NEAR(signed_volume(mesh), 8.0 / 3.0, 1e-12) << "tetrahedron.obj encloses a signed volume of "
                                                       << signed_volume(mesh) << ", expected 8/3 = 2.666667";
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
    ASSERT_EQ(mesh.positions.size(), 3u) << mesh.positions.size()
                                         << " positions, expected 3 (lines end in CRLF, a lone CR or LF)";
    EXPECT_EQ(mesh.positions[0], glm::vec3(1, 0, 0)) << "\"v\\t+1.0 0 0\" read as " << mesh.positions[0]
                                                     << ", expected (1, 0, 0): a tab separates, '+' is a sign";
    EXPECT_EQ(mesh.positions[1], glm::vec3(-1.5f, 0.25f, 0.5f))
        << "\"v -1.5e+0 2.5E-1 .5 1 0 0\" read as " << mesh.positions[1]
        << ", expected (-1.5, 0.25, 0.5): exponents, and a vertex colour after x y z is skipped";
    EXPECT_EQ(mesh.positions[2], glm::vec3(0, -0.25f, 30)) << "\"v 0. -.25 3e1\" read as " << mesh.positions[2]
                                                           << ", expected (0, -0.25, 30)";
    ASSERT_EQ(mesh.uvs.size(), 1u) << mesh.uvs.size() << " uvs, expected 1";
    EXPECT_EQ(mesh.uvs[0], glm::vec2(0.5f, 0.25f)) << "\"vt 0.5 0.25 0\" read as " << mesh.uvs[0]
                                                   << ", expected (0.5, 0.25): a third vt coordinate is skipped";
    ASSERT_EQ(mesh.normals.size(), 1u) << mesh.normals.size() << " normals, expected 1";
    EXPECT_EQ(mesh.normals[0], glm::vec3(0, 0, 1))  // made unit length
        << "\"vn 0 0 2\" read as " << mesh.normals[0] << ", expected (0, 0, 1): normals are made unit length";
    ASSERT_EQ(mesh.triangles.size(), 1u) << mesh.triangles.size()
                                         << " triangles, expected 1 (l and p lines are skipped, not faces)";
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
    ASSERT_EQ(mesh.triangles.size(), static_cast<std::size_t>(n - 2))
        << "a face of " << n << " corners (the cap) gives " << mesh.triangles.size() << " triangles, expected n - 2 = "
        << n - 2 << ": take the corner count from your own pass, not a one-byte count";
    double area = 0;
    for (const motor::Triangle& t : mesh.triangles) {
        EXPECT_EQ(t.corners[0].position, 0) << "a fan triangle " << indices_text(t)
                                            << " does not start at corner 0 of the face";
        area += signed_double_area_z(mesh, t) / 2;
    }
    // std::to_string keeps 6 decimals and float rounding adds < 6e-8: each vertex moves by
    // less than 1e-6, so the area changes by less than perimeter (< 2π) × 1e-6 < 1e-5.
    EXPECT_NEAR(area, n / 2.0 * std::sin(2 * 3.14159265358979323846 / n), 1e-5)
        << "the " << n << "-gon's triangles add up to area " << area << ", expected n/2 sin(2 pi/n) = "
        << n / 2.0 * std::sin(2 * 3.14159265358979323846 / n);
}

}  // namespace
