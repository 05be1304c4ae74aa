// Chapter 01's classic mistakes, one named test each. Each test holds the loader to a
// hand-computed answer. The mistakes themselves are tests/mutants/chapter-01.toml: `make
// mutants` makes each in the solution and checks that these tests fail.

#include <array>
#include <sstream>
#include <string>

#include "motor/mesh.hpp"
#include "motor/obj.hpp"
#include "test_support.hpp"

namespace {

using Corners = std::array<int, 3>;

/// The position indices of a triangle.
Corners positions_of(const motor::Triangle& t) {
    return {t.corners[0].position, t.corners[1].position, t.corners[2].position};
}

std::string show(const Corners& c) {
    std::ostringstream s;
    s << "(" << c[0] << ", " << c[1] << ", " << c[2] << ")";
    return s.str();
}

/// The triangle has these corners.
::testing::AssertionResult names_positions(const Corners& actual, const Corners& expected, const char* face) {
    if (actual == expected) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "face \"" << face << "\": 0-based positions " << show(actual)
                                         << ", expected " << show(expected);
}

}  // namespace

// OBJ counts from 1: "f 2 3 4" is positions 1, 2, 3 of a 0-based array. Reading the
// numbers as 0-based takes each corner's neighbour, and 4 reads past the last vertex.
TEST(ClassicMistakes, ObjIndicesOffByOne) {
    motor::test::points(4);
    const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 2 3 4\n";
    const motor::Mesh mesh = motor::parse_obj(text, "off_by_one.obj");
    ASSERT_EQ(mesh.triangles.size(), 1u) << "\"f 2 3 4\" gives " << mesh.triangles.size() << " triangles, expected 1";
    const Corners expected{1, 2, 3};
    EXPECT_TRUE(names_positions(positions_of(mesh.triangles[0]), expected, "f 2 3 4"));
    EXPECT_EQ(mesh.positions[static_cast<std::size_t>(mesh.triangles[0].corners[0].position)], glm::vec3(1, 0, 0))
        << "the first corner of \"f 2 3 4\" is at "
        << mesh.positions[static_cast<std::size_t>(mesh.triangles[0].corners[0].position)]
        << ", expected the second v line, (1, 0, 0): OBJ counts from 1";
}

// A negative index counts back from the face's own line (−1 is the last vertex defined so
// far), not from the end of the file. The second face here comes after a fourth vertex.
TEST(ClassicMistakes, ObjNegativeIndicesCountFromTheFaceLine) {
    motor::test::points(4);
    const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 1 1 0\nf -3 -2 -1\n";
    const motor::Mesh mesh = motor::parse_obj(text, "negative.obj");
    ASSERT_EQ(mesh.triangles.size(), 2u) << "two \"f -3 -2 -1\" lines give " << mesh.triangles.size()
                                         << " triangles, expected 2";
    EXPECT_TRUE(names_positions(positions_of(mesh.triangles[0]), Corners{0, 1, 2}, "first f -3 -2 -1"));
    EXPECT_TRUE(names_positions(positions_of(mesh.triangles[1]), Corners{1, 2, 3}, "second f -3 -2 -1"));
}

// OBJ's v grows upward (v = 0 is the bottom of the image), and so does Motor's uv: the
// loader stores vt as written. Flipping it here (1 − v) as well as in the sampler turns
// every texture upside down; chapter 07 flips once, where a row of the image is chosen.
TEST(ClassicMistakes, ObjUvStoredAsWrittenNotVFlipped) {
    motor::test::points(3);
    const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.25 0.125\nvt 1 0.75\nvt 0 1\nf 1/1 2/2 3/3\n";
    const motor::Mesh mesh = motor::parse_obj(text, "uv.obj");
    ASSERT_EQ(mesh.uvs.size(), 3u) << mesh.uvs.size() << " uvs loaded, expected the 3 vt lines";
    const auto stored_as_written = [](const std::vector<glm::vec2>& uvs) {
        return uvs[0] == glm::vec2(0.25f, 0.125f) && uvs[1] == glm::vec2(1.0f, 0.75f) && uvs[2] == glm::vec2(0.0f, 1.0f);
    };
    EXPECT_TRUE(stored_as_written(mesh.uvs)) << "uv 0 is (" << mesh.uvs[0].x << ", " << mesh.uvs[0].y
                                             << "), expected (0.25, 0.125) as in the file";
    EXPECT_EQ(mesh.triangles[0].corners[1].uv, 1) << "the second corner of \"f 1/1 2/2 3/3\" has uv index "
                                                  << mesh.triangles[0].corners[1].uv << ", expected 1 (vt 2, 0-based)";
}
