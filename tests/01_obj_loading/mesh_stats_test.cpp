// Chapter 01: mesh_stats() on a mesh small enough to count by hand, where every statistic
// has a value other than the bunny's (whose degenerate and unreferenced counts are 0).

#include "motor/mesh.hpp"
#include "motor/obj.hpp"
#include "test_support.hpp"

// Six positions: 0–3 make two triangles (one of them collinear: zero area), 4 and 5 are
// used by no face. The second face's corners have a normal, the first's do not; no uvs.
TEST(MeshStats, CountsDegenerateAndUnreferencedOnAKnownMesh) {
    motor::test::points(2);
    const std::string text =
        "v 0 0 0\nv 2 0 0\nv 0 3 0\nv 4 0 0\nv 9 9 9\nv -1 -2 -5\nvn 0 0 1\n"
        "f 1 2 4\n"            // on the x axis: area 0
        "f 1//1 2//1 3//1\n";  // area 3
    const motor::Mesh mesh = motor::parse_obj(text, "known.obj");
    const motor::MeshStats s = motor::mesh_stats(mesh);
    EXPECT_EQ(s.vertices, 6u) << "six v lines";
    EXPECT_EQ(s.triangles, 2u) << "two f lines of three corners";
    EXPECT_EQ(s.normals, 1u) << "one vn line";
    EXPECT_EQ(s.uvs, 0u) << "no vt line";
    EXPECT_EQ(s.degenerate, 1u) << "\"f 1 2 4\" has three corners on the x axis: zero area, one degenerate triangle";
    EXPECT_EQ(s.unreferenced, 2u) << "positions 5 and 6 (0-based 4 and 5) are used by no face";
    EXPECT_FALSE(s.every_corner_has_normal) << "the first face's corners name no normal (the last corner's having one says nothing of the others)";
    EXPECT_FALSE(s.every_corner_has_uv) << "no corner names a uv";
    EXPECT_EQ(s.box.min, glm::vec3(-1, -2, -5)) << "the box holds every position, used or not";
    EXPECT_EQ(s.box.max, glm::vec3(9, 9, 9)) << "the box holds every position, used or not";
}
