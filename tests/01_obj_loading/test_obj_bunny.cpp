// Chapter 01: the bunny, held against a tiny reader written here that knows only the two
// line forms bunny.obj uses ("v x y z" and "f a b c"). It shares no code with load_obj.

#include <algorithm>
#include <array>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "motor/mesh.hpp"
#include "motor/obj.hpp"
#include "test_support.hpp"

namespace {

struct PlainMesh {
    std::vector<std::array<float, 3>> v;
    std::vector<std::array<int, 3>> f;  // 0-based
};

// bunny.obj by strtof and istringstream, line by line.
PlainMesh read_bunny_plainly() {
    PlainMesh plain;
    std::ifstream in(motor::test::asset("meshes/bunny.obj"));
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("v ", 0) == 0) {
            const char* p = line.c_str() + 2;
            std::array<float, 3> xyz{};
            for (float& c : xyz) {
                char* end = nullptr;
                c = std::strtof(p, &end);
                p = end;
            }
            plain.v.push_back(xyz);
        } else if (line.rfind("f ", 0) == 0) {
            std::istringstream words(line.substr(2));
            std::array<int, 3> abc{};
            for (int& i : abc) {
                words >> i;
                --i;
            }
            plain.f.push_back(abc);
        }
    }
    return plain;
}

TEST(ObjBunny, CountsAndGroups) {
    motor::test::points(3);
    const motor::Mesh mesh = motor::load_obj(motor::test::asset("meshes/bunny.obj"));
    EXPECT_EQ(mesh.positions.size(), 1839u) << "bunny.obj: " << mesh.positions.size()
                                            << " positions, expected its 1839 v lines";
    EXPECT_EQ(mesh.triangles.size(), 3674u) << "bunny.obj: " << mesh.triangles.size()
                                            << " triangles, expected its 3674 f lines";
    EXPECT_TRUE(mesh.normals.empty()) << "bunny.obj has no vn line, but " << mesh.normals.size()
                                      << " normals were loaded";
    EXPECT_TRUE(mesh.uvs.empty()) << "bunny.obj has no vt line, but " << mesh.uvs.size() << " uvs were loaded";
    ASSERT_EQ(mesh.groups.size(), 1u) << "bunny.obj: " << mesh.groups.size()
                                      << " groups, expected 1 (a file with no g or o line has one group)";
    EXPECT_EQ(mesh.groups[0].name, "") << "bunny.obj's one group is called \"" << mesh.groups[0].name
                                       << "\", expected no name";
    EXPECT_EQ(mesh.groups[0].material, "") << "bunny.obj's one group has material \"" << mesh.groups[0].material
                                           << "\", expected none";
    for (const motor::Triangle& t : mesh.triangles)
        EXPECT_EQ(t.group, 0) << "bunny.obj: a triangle is in group " << t.group << ", expected 0";
}

TEST(ObjBunny, SameDataAsAnIndependentReader) {
    motor::test::points(3);
    const motor::Mesh mesh = motor::load_obj(motor::test::asset("meshes/bunny.obj"));
    const PlainMesh plain = read_bunny_plainly();
    ASSERT_EQ(plain.v.size(), 1839u)  // the independent reader itself sees the whole file
        << "the test's own reader finds " << plain.v.size() << " v lines in bunny.obj, expected 1839";
    ASSERT_EQ(plain.f.size(), 3674u) << "the test's own reader finds " << plain.f.size()
                                     << " f lines in bunny.obj, expected 3674";
    ASSERT_EQ(mesh.positions.size(), plain.v.size()) << "load_obj gives " << mesh.positions.size()
                                                     << " positions, bunny.obj has " << plain.v.size() << " v lines";
    ASSERT_EQ(mesh.triangles.size(), plain.f.size()) << "load_obj gives " << mesh.triangles.size()
                                                     << " triangles, bunny.obj has " << plain.f.size() << " f lines";
    // Exact: every coordinate has at most 7 significant digits (assets/README.md), so
    // tinyobjloader's parser and strtof give the same float.
    for (std::size_t i = 0; i < plain.v.size(); ++i)
        for (int c = 0; c < 3; ++c)
            ASSERT_EQ(mesh.positions[i][c], plain.v[i][c])
                << "v line " << i + 1 << " of bunny.obj: position " << i << " is " << mesh.positions[i]
                << ", the file says (" << plain.v[i][0] << ", " << plain.v[i][1] << ", " << plain.v[i][2]
                << "): positions in file order, each coordinate as written";
    for (std::size_t t = 0; t < plain.f.size(); ++t)
        for (int c = 0; c < 3; ++c) {
            ASSERT_EQ(mesh.triangles[t].corners[c].position, plain.f[t][c])
                << "f line " << t + 1 << " of bunny.obj: corner " << c << " is position "
                << mesh.triangles[t].corners[c].position << ", the file says " << plain.f[t][c] + 1
                << " (1-based), so " << plain.f[t][c] << ": faces in file order, corners in their order";
            ASSERT_EQ(mesh.triangles[t].corners[c].normal, -1)
                << "f line " << t + 1 << ": corner " << c << " has normal index "
                << mesh.triangles[t].corners[c].normal << ", expected -1 (the bunny's faces give none)";
            ASSERT_EQ(mesh.triangles[t].corners[c].uv, -1)
                << "f line " << t + 1 << ": corner " << c << " has uv index " << mesh.triangles[t].corners[c].uv
                << ", expected -1 (the bunny's faces give none)";
        }
}

TEST(ObjBunny, BoundingBoxAndStatistics) {
    motor::test::points(3);
    const motor::Mesh mesh = motor::load_obj(motor::test::asset("meshes/bunny.obj"));
    const PlainMesh plain = read_bunny_plainly();
    std::array<float, 3> lo = plain.v[0], hi = plain.v[0];
    for (const auto& p : plain.v)
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], p[c]);
            hi[c] = std::max(hi[c], p[c]);
        }
    const motor::MeshStats s = motor::mesh_stats(mesh);
    for (int c = 0; c < 3; ++c) {
        const std::string box = "mesh_stats' box is " + motor::test::fixed(s.box.min, 6) + " .. " +
                                motor::test::fixed(s.box.max, 6) + ", the file's vertices span (" +
                                motor::test::fixed(lo[0], 6) + ", " + motor::test::fixed(lo[1], 6) + ", " +
                                motor::test::fixed(lo[2], 6) + ") .. (" + motor::test::fixed(hi[0], 6) + ", " +
                                motor::test::fixed(hi[1], 6) + ", " + motor::test::fixed(hi[2], 6) + ")";
        EXPECT_EQ(s.box.min[c], lo[c]) << box << ": the smallest coordinate of each axis over every position";
        EXPECT_EQ(s.box.max[c], hi[c]) << box << ": the largest coordinate of each axis over every position";
    }
    // The box printed in assets/README.md when the asset was made, to its 7 digits.
    EXPECT_FLOAT_EQ(lo[0], -4.958475f) << "the test's reader finds the bunny's smallest x " << lo[0]
                                       << ", assets/README.md says -4.958475";
    EXPECT_FLOAT_EQ(hi[1], 9.654748f) << "the test's reader finds the bunny's largest y " << hi[1]
                                      << ", assets/README.md says 9.654748";
    EXPECT_EQ(s.degenerate, 0u) << "mesh_stats counts " << s.degenerate
                                << " degenerate triangles in the bunny, expected 0 (none has two corners alike)";
    EXPECT_EQ(s.unreferenced, 0u) << "mesh_stats counts " << s.unreferenced
                                  << " positions no triangle uses, expected 0 in the bunny";
    EXPECT_FALSE(s.every_corner_has_normal) << "mesh_stats says every corner has a normal, but bunny.obj has none";
    EXPECT_FALSE(s.every_corner_has_uv) << "mesh_stats says every corner has a uv, but bunny.obj has none";
}

}  // namespace
