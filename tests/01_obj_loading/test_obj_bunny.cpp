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
    EXPECT_EQ(mesh.positions.size(), 1839u);
    EXPECT_EQ(mesh.triangles.size(), 3674u);
    EXPECT_TRUE(mesh.normals.empty());
    EXPECT_TRUE(mesh.uvs.empty());
    ASSERT_EQ(mesh.groups.size(), 1u);
    EXPECT_EQ(mesh.groups[0].name, "");
    EXPECT_EQ(mesh.groups[0].material, "");
    for (const motor::Triangle& t : mesh.triangles) EXPECT_EQ(t.group, 0);
}

TEST(ObjBunny, SameDataAsAnIndependentReader) {
    motor::test::points(3);
    const motor::Mesh mesh = motor::load_obj(motor::test::asset("meshes/bunny.obj"));
    const PlainMesh plain = read_bunny_plainly();
    ASSERT_EQ(plain.v.size(), 1839u);  // the independent reader itself sees the whole file
    ASSERT_EQ(plain.f.size(), 3674u);
    ASSERT_EQ(mesh.positions.size(), plain.v.size());
    ASSERT_EQ(mesh.triangles.size(), plain.f.size());
    // Exact: every coordinate has at most 7 significant digits (assets/README.md), so
    // tinyobjloader's parser and strtof give the same float.
    for (std::size_t i = 0; i < plain.v.size(); ++i)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(mesh.positions[i][c], plain.v[i][c]) << "vertex " << i + 1;
    for (std::size_t t = 0; t < plain.f.size(); ++t)
        for (int c = 0; c < 3; ++c) {
            ASSERT_EQ(mesh.triangles[t].corners[c].position, plain.f[t][c]) << "face " << t + 1;
            ASSERT_EQ(mesh.triangles[t].corners[c].normal, -1);
            ASSERT_EQ(mesh.triangles[t].corners[c].uv, -1);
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
        EXPECT_EQ(s.box.min[c], lo[c]);
        EXPECT_EQ(s.box.max[c], hi[c]);
    }
    // The box printed in assets/README.md when the asset was made, to its 7 digits.
    EXPECT_FLOAT_EQ(lo[0], -4.958475f);
    EXPECT_FLOAT_EQ(hi[1], 9.654748f);
    EXPECT_EQ(s.degenerate, 0u);
    EXPECT_EQ(s.unreferenced, 0u);
    EXPECT_FALSE(s.every_corner_has_normal);
    EXPECT_FALSE(s.every_corner_has_uv);
}

}  // namespace
