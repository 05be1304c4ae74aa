// Chapter 01: the program chapter-01, run as a student runs it.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "motor/image.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

const motor::Rgb8 background{18, 20, 26};  // the colour chapter 01's README gives

// The bunny's positions, read here with strtof from its `v` lines.
std::vector<std::array<double, 3>> bunny_positions() {
    std::vector<std::array<double, 3>> v;
    std::ifstream in(motor::test::asset("meshes/bunny.obj"));
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("v ", 0) != 0) continue;
        const char* p = line.c_str() + 2;
        std::array<double, 3> xyz{};
        for (double& c : xyz) {
            char* end = nullptr;
            c = std::strtof(p, &end);
            p = end;
        }
        v.push_back(xyz);
    }
    return v;
}

// Columns and rows that hold any pixel other than the background.
struct PixelBox {
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
PixelBox drawn_box(const motor::Image& image) {
    PixelBox box;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            if (!(image.at(x, y) == background)) {
                box.x0 = std::min(box.x0, x);
                box.x1 = std::max(box.x1, x);
                box.y0 = std::min(box.y0, y);
                box.y1 = std::max(box.y1, y);
            }
    return box;
}

// Where the bunny must land, from the chapter text's mapping: normalise (box centre to the
// origin, farthest vertex at distance 1), then x → 200 + 180·x, y → 200 − 180·y. Computed
// here in double from the independently read positions.
PixelBox expected_box() {
    const auto v = bunny_positions();
    std::array<double, 3> lo = v[0], hi = v[0];
    for (const auto& p : v)
        for (int c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], p[c]);
            hi[c] = std::max(hi[c], p[c]);
        }
    const std::array<double, 3> centre = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    double radius = 0;
    for (const auto& p : v)
        radius = std::max(radius, std::hypot(p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]));
    const double s = 180 / radius;
    PixelBox box;
    box.x0 = static_cast<int>(std::floor(200 + s * (lo[0] - centre[0])));
    box.x1 = static_cast<int>(std::floor(200 + s * (hi[0] - centre[0])));
    box.y0 = static_cast<int>(std::floor(200 - s * (hi[1] - centre[1])));  // the top: largest y
    box.y1 = static_cast<int>(std::floor(200 - s * (lo[1] - centre[1])));
    return box;
}

// Runs the default program once for the suite: the tests below look at what it made.
struct DefaultRun {
    fs::path out;
    motor::test::ProgramRun run;
};
const DefaultRun& default_run() {
    static const DefaultRun result = [] {
        DefaultRun r;
        r.out = motor::test::process_dir("chapter-01-default");
        r.run = motor::test::run_chapter("--out '" + r.out.string() + "'");
        return r;
    }();
    return result;
}

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        lines.push_back(text.substr(start, end - start));
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return lines;
}

TEST(Chapter01Program, DefaultRunPrintsTheBunnyStatistics) {
    motor::test::points(2);
    const DefaultRun& d = default_run();
    ASSERT_EQ(d.run.exit_code, 0) << "chapter-01 exits with " << d.run.exit_code << ", expected 0: " << d.run.err;
    EXPECT_EQ(d.run.err, "") << "chapter-01 wrote to stderr on a good run: " << d.run.err;
    const std::string& out = d.run.out;
    // assets/README.md: the bunny's counts, its box, 5,511 edges.
    for (const char* line : {"vertices               1839\n", "triangles              3674\n",
                             "normals                0 stored", "degenerate triangles   0\n",
                             "unreferenced vertices  0\n", "min (-4.958475, -0.003149, -3.729833)", "5511 edges",
                             "  load "})
        EXPECT_NE(out.find(line), std::string::npos)
            << "chapter-01 does not print \"" << line << "\" for the bunny (assets/README.md's numbers); it printed:\n"
            << out;
}

TEST(Chapter01Program, WritesBothImagesAndSaysSo) {
    motor::test::points(2);
    const DefaultRun& d = default_run();
    ASSERT_EQ(d.run.exit_code, 0) << "chapter-01 exits with " << d.run.exit_code << ", expected 0: " << d.run.err;
    for (const char* name : {"bunny_points.png", "bunny_wireframe.png"}) {
        const fs::path path = d.out / name;
        ASSERT_TRUE(fs::exists(path)) << "chapter-01 did not write " << path;
        EXPECT_GT(fs::file_size(path), 0u) << name << " is empty";
        EXPECT_NE(d.run.out.find("wrote " + path.string() + "\n"), std::string::npos)
            << "chapter-01 does not say \"wrote " << path.string() << "\"; it printed:\n" << d.run.out;
        const motor::Image image = motor::read_image(path);
        EXPECT_EQ(image.width, 400) << name << " is " << image.width << " x " << image.height << ", expected 400 x 400";
        EXPECT_EQ(image.height, 400) << name << " is " << image.width << " x " << image.height
                                     << ", expected 400 x 400";
    }
}

TEST(Chapter01Program, BunnyIsWhereTheMappingPutsItUpright) {
    motor::test::points(4);
    const DefaultRun& d = default_run();
    ASSERT_EQ(d.run.exit_code, 0) << "chapter-01 exits with " << d.run.exit_code << ", expected 0: " << d.run.err;
    const PixelBox want = expected_box();
    // A wireframe line covers exactly the pixels of its end points, so the drawn box is the
    // vertices' box (±1 for rounding); a point is a disc of radius 1.5, so ±2 there.
    const std::array<std::pair<const char*, int>, 2> images = {{{"bunny_wireframe.png", 1}, {"bunny_points.png", 2}}};
    for (const auto& [name, slack] : images) {
        const motor::Image image = motor::read_image(d.out / name);
        const PixelBox got = drawn_box(image);
        const std::string boxes = std::string(name) + ": the drawn pixels span columns " + std::to_string(got.x0) +
                                  ".." + std::to_string(got.x1) + ", rows " + std::to_string(got.y0) + ".." +
                                  std::to_string(got.y1) + "; the vertices mapped by hand span columns " +
                                  std::to_string(want.x0) + ".." + std::to_string(want.x1) + ", rows " +
                                  std::to_string(want.y0) + ".." + std::to_string(want.y1) + " (+-" +
                                  std::to_string(slack) + ")";
        EXPECT_NEAR(got.x0, want.x0, slack) << boxes;
        EXPECT_NEAR(got.x1, want.x1, slack) << boxes;
        EXPECT_NEAR(got.y0, want.y0, slack) << boxes << ": is y flipped (row 0 at the top)?";
        EXPECT_NEAR(got.y1, want.y1, slack) << boxes << ": is y flipped (row 0 at the top)?";
        // Upright: the bunny sits on y ≈ 0 and its ears reach up, so its lowest pixel row is
        // far below the centre of the image and its top row far above it.
        EXPECT_GT(got.y1, 300) << boxes << ": the bunny's feet should be below row 300 (upright, y flipped)";
        EXPECT_LT(got.y0, 100) << boxes << ": the bunny's ears should reach above row 100 (upright, y flipped)";
        // Nothing in the corners: the unit disc maps inside a circle of radius 180.
        for (int y = 0; y < 40; ++y)
            for (int x = 0; x < 40; ++x)
                for (const auto& [cx, cy] : std::array<std::pair<int, int>, 4>{{{x, y}, {399 - x, y}, {x, 399 - y}, {399 - x, 399 - y}}})
                    ASSERT_EQ(image.at(cx, cy), background)
                        << name << ": corner pixel (" << cx << ", " << cy
                        << ") is drawn, expected background: the unit disc maps inside a circle of radius 180";
    }
}

TEST(Chapter01Program, WireframeMatchesGolden) {
    motor::test::points(3);
    const DefaultRun& d = default_run();
    ASSERT_EQ(d.run.exit_code, 0) << "chapter-01 exits with " << d.run.exit_code << ", expected 0: " << d.run.err;
    // Integer Bresenham from the same float end points: identical on any x86-64 build, so
    // the threshold only allows a handful of lines to move by one pixel.
    motor::test::expect_matches_golden(motor::read_image(d.out / "bunny_wireframe.png"),
                                       "01_obj_loading_bunny_wireframe", {2.0, 0.5});
}

TEST(Chapter01Program, OtherMeshNamesItsImages) {
    motor::test::points(1);
    const fs::path out = motor::test::output_dir();
    const auto run = motor::test::run_chapter("--mesh meshes/cube.obj --out '" + out.string() + "'");
    ASSERT_EQ(run.exit_code, 0) << "chapter-01 --mesh meshes/cube.obj exits with " << run.exit_code
                                << ", expected 0: " << run.err;
    for (const char* line : {"vertices               8\n", "triangles              12\n",
                             "uvs                    4 stored, at every corner: yes", "groups                 6\n"})
        EXPECT_NE(run.out.find(line), std::string::npos)
            << "chapter-01 --mesh meshes/cube.obj does not print \"" << line << "\"; it printed:\n" << run.out;
    EXPECT_TRUE(fs::exists(out / "cube_points.png"))
        << "chapter-01 --mesh meshes/cube.obj did not write cube_points.png (images are named after the mesh)";
    EXPECT_TRUE(fs::exists(out / "cube_wireframe.png"))
        << "chapter-01 --mesh meshes/cube.obj did not write cube_wireframe.png (images are named after the mesh)";
}

// A bad --mesh: exit status 1, one line on stderr that names the file (and the line), and
// no output written at all.
void expect_bad_mesh(const std::string& mesh, const std::string& words) {
    const fs::path out = motor::test::output_dir() / "out";
    const auto run = motor::test::run_chapter("--mesh '" + mesh + "' --out '" + out.string() + "'");
    const std::string which = "chapter-01 --mesh " + mesh;
    EXPECT_EQ(run.exit_code, 1) << which << " exits with " << run.exit_code << ", expected 1 (bad input)";
    const auto err = lines_of(run.err);
    ASSERT_EQ(err.size(), 1u) << which << " writes " << err.size() << " lines on stderr, expected one: " << run.err;
    EXPECT_EQ(err[0].rfind("chapter-01: error: ", 0), 0u)
        << which << " should say \"chapter-01: error: ...\", it says: " << err[0];
    EXPECT_NE(err[0].find(words), std::string::npos)
        << which << ": the error should name \"" << words << "\" (the file, the line, the reason); it says: " << err[0];
    EXPECT_FALSE(fs::exists(out) && !fs::is_empty(out)) << which << ": output written for a bad mesh";
}

TEST(Chapter01Program, BadMeshExitsWithOneLine) {
    motor::test::points(3);
    const std::string bad = motor::test::asset("meshes/bad").string();
    expect_bad_mesh(bad + "/nan_vertex.obj", bad + "/nan_vertex.obj:2: coordinate 'nan' is not a finite number");
    expect_bad_mesh(bad + "/missing_index.obj", "missing_index.obj:5: vertex index 9");
    expect_bad_mesh(bad + "/garbage.bin", "garbage.bin:1: ");
    expect_bad_mesh(bad + "/empty.obj", "empty.obj: no triangles");
    expect_bad_mesh(bad, "is a directory");
    expect_bad_mesh(bad + "/no_such.obj", "no_such.obj");
}

TEST(Chapter01Program, UnknownOptionIsRefused) {
    motor::test::points(1);
    const fs::path out = motor::test::output_dir() / "out";
    const auto run = motor::test::run_chapter("--meshh meshes/cube.obj --out '" + out.string() + "'");
    EXPECT_EQ(run.exit_code, 1) << "chapter-01 --meshh exits with " << run.exit_code << ", expected 1";
    EXPECT_EQ(lines_of(run.err).size(), 1u) << "chapter-01 --meshh should write one line on stderr, it writes: "
                                            << run.err;
    EXPECT_NE(run.err.find("--meshh"), std::string::npos)
        << "chapter-01's error for an unknown option should name it (--meshh); it says: " << run.err;
    EXPECT_FALSE(fs::exists(out)) << "chapter-01 --meshh refused its options but still made " << out;
}

}  // namespace
