// Chapter 03's program: the bunny through the report's cameras, the near-plane figure,
// and Fig. 1 of the device.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <glm/trigonometric.hpp>

#include "motor/mesh.hpp"
#include "motor/obj.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

/// The program runs once for the whole suite; each test reads what it wrote.
class Chapter03 : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir_ = motor::test::process_dir("chapter-03-default");
        run_ = motor::test::run_chapter("--out '" + dir_.string() + "'");
    }
    static motor::Image image(const std::string& name) { return motor::read_image(dir_ / (name + ".png")); }
    static fs::path dir_;
    static motor::test::ProgramRun run_;
};
fs::path Chapter03::dir_;
motor::test::ProgramRun Chapter03::run_;

bool black(const motor::Rgb8& p) { return p == motor::Rgb8{0, 0, 0}; }

const char* const kImages[] = {
    "bunny_camera1_points",         "bunny_camera1_wireframe", "bunny_camera2_points",
    "bunny_camera2_wireframe",      "bunny_camera3_points",    "bunny_camera3_wireframe",
    "bunny_camera2_printed_points", "bunny_camera2_printed_wireframe",
    "bunny_ortho_points",           "bunny_ortho_wireframe",   "near_plane_clipped",
    "near_plane_unclipped",
};

std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// The normalised bunny's vertices on the 400×400 device, computed here in double with the
/// report's formula x' = x·f/−z after camera 1's translation (0, 0, −2): independent of
/// camera.cpp and projection.cpp.
std::vector<glm::dvec2> camera1_vertices_on_device() {
    motor::Mesh bunny = motor::load_obj(motor::test::asset("meshes/bunny.obj"));
    motor::normalize_to_unit_radius(bunny, 1.0f);
    const double f = 1.0 / std::tan(glm::radians(30.0));
    std::vector<glm::dvec2> out;
    for (const glm::vec3& p : bunny.positions) {
        const double x = p.x, y = p.y, z = double(p.z) - 2.0;
        const double xp = x * f / -z, yp = y * f / -z;
        out.push_back({(xp + 1) * 200.0, (1 - yp) * 200.0});
    }
    return out;
}

}  // namespace

TEST_F(Chapter03, WritesEveryFigure) {
    motor::test::points(2);
    ASSERT_EQ(run_.exit_code, 0) << "chapter-03 exits with " << run_.exit_code << ", expected 0: " << run_.err;
    EXPECT_EQ(run_.err, "") << "chapter-03 wrote to stderr on a good run: " << run_.err;
    for (const char* name : kImages) {
        const fs::path p = dir_ / (std::string(name) + ".png");
        ASSERT_TRUE(fs::exists(p)) << "chapter-03 did not write " << p;
        EXPECT_NE(run_.out.find(p.string()), std::string::npos) << "chapter-03 does not say it wrote " << p;
        const motor::Image im = image(name);
        EXPECT_EQ(im.width, 400) << name << ".png is " << im.width << " x " << im.height << ", expected 400 x 400";
        EXPECT_EQ(im.height, 400) << name << ".png is " << im.width << " x " << im.height << ", expected 400 x 400";
    }
    for (const char* name : {"fig1_device_axes.svg", "fig_w_zero.svg"}) {
        ASSERT_TRUE(fs::exists(dir_ / name)) << "chapter-03 did not write " << name;
        EXPECT_EQ(slurp(dir_ / name).rfind("<svg", 0), 0u) << name << " does not start with <svg";
    }
}

TEST_F(Chapter03, ImagesMatchTheirGoldens) {
    motor::test::points(4);
    ASSERT_EQ(run_.exit_code, 0) << "chapter-03 exits with " << run_.exit_code << ", expected 0: " << run_.err;
    for (const char* name : kImages) {
        motor::test::expect_matches_golden(image(name), std::string("03_projection_") + name);
    }
}

TEST_F(Chapter03, PointsLandWhereAnIndependentProjectionPutsThem) {
    motor::test::points(4);
    ASSERT_EQ(run_.exit_code, 0) << "chapter-03 exits with " << run_.exit_code << ", expected 0: " << run_.err;
    const motor::Image im = image("bunny_camera1_points");
    const std::vector<glm::dvec2> vertices = camera1_vertices_on_device();
    // Every vertex lights the pixel it falls in ...
    for (const glm::dvec2& v : vertices) {
        const int x = static_cast<int>(std::floor(v.x)), y = static_cast<int>(std::floor(v.y));
        ASSERT_TRUE(im.contains(x, y)) << "camera 1: a bunny vertex lands at (" << v.x << ", " << v.y
                                       << ") by x' = x f / -z, off the 400 x 400 device";
        EXPECT_FALSE(black(im.at(x, y))) << "camera 1: a bunny vertex lands at (" << motor::test::fixed(v.x) << ", "
                                         << motor::test::fixed(v.y) << ") by x' = x f / -z, but pixel (" << x << ", "
                                         << y << ") of bunny_camera1_points.png is black";
    }
    // ... and nothing is lit farther than the disc radius (1.1 px) from every vertex.
    int stray = 0, lit = 0;
    for (int y = 0; y < im.height; ++y)
        for (int x = 0; x < im.width; ++x) {
            if (black(im.at(x, y))) continue;
            ++lit;
            double nearest = 1e30;
            for (const glm::dvec2& v : vertices)
                nearest = std::min(nearest, std::hypot(x + 0.5 - v.x, y + 0.5 - v.y));
            stray += nearest > 1.1 + 1e-3;
        }
    EXPECT_EQ(stray, 0) << stray << " lit pixels of bunny_camera1_points.png are farther than 1.1 px from every "
                        << "vertex projected by x' = x f / -z: points drawn in the wrong place";
    EXPECT_GT(lit, 1839) << "only " << lit << " lit pixels in bunny_camera1_points.png, expected more than the 1839 "
                         << "vertices";
}

TEST_F(Chapter03, CameraTwoAsPrintedSeesNothingAndAsIntendedCutsTheEars) {
    motor::test::points(2);
    ASSERT_EQ(run_.exit_code, 0) << "chapter-03 exits with " << run_.exit_code << ", expected 0: " << run_.err;
    for (const char* name : {"bunny_camera2_printed_points", "bunny_camera2_printed_wireframe"}) {
        const motor::Image im = image(name);
        int lit = 0;
        for (const motor::Rgb8& p : im.pixels) lit += !black(p);
        EXPECT_EQ(lit, 0) << name << ".png has " << lit
                          << " lit pixels, expected none: camera 2 as printed, translation (0, 5, -2), sees nothing";
    }
    EXPECT_NE(run_.out.find("project camera2_printed"), std::string::npos)
        << "chapter-03 prints no \"project camera2_printed\" line in:\n" << run_.out;
    EXPECT_NE(run_.out.find("0 vertices in view"), std::string::npos)
        << "chapter-03 does not say \"0 vertices in view\" for camera 2 as printed in:\n" << run_.out;
    // Read as (0, 0.5, −2), the bunny is in view but reaches past the top edge: the top
    // row is lit, the bottom rows are not.
    const motor::Image intended = image("bunny_camera2_wireframe");
    int top = 0, bottom = 0;
    for (int x = 0; x < 400; ++x) {
        top += !black(intended.at(x, 0));
        for (int y = 300; y < 400; ++y) bottom += !black(intended.at(x, y));
    }
    EXPECT_GT(top, 0) << "bunny_camera2_wireframe.png: no pixel of the top row is lit, expected the ears to reach "
                      << "past the top edge (the bunny sits 14 degrees above camera 2's axis)";
    EXPECT_EQ(bottom, 0) << "bunny_camera2_wireframe.png: " << bottom
                         << " pixels of rows 300..399 are lit, expected none (the bunny is above the axis)";
}

// The floor of the near-plane figure (x ∈ [−3, 3] by 1, z from −4 by 1.1 to 4.8: six
// squares, twelve triangles a row) seen by camera 1 at z = 2 with its near plane at 0.1, so
// at world z = 1.9. Counted here row by row: a row of squares wholly in front of that line
// is twelve whole triangles, one wholly behind it twelve dropped, the row across it twelve
// cut, whether a triangle keeps one corner (a smaller triangle) or two (a quadrilateral).
TEST_F(Chapter03, FloorTrianglesAreCountedWholeCutAndDropped) {
    motor::test::points(1);
    ASSERT_EQ(run_.exit_code, 0) << "chapter-03 exits with " << run_.exit_code << ", expected 0: " << run_.err;
    int whole = 0, cut = 0, dropped = 0;
    for (int k = 0; k < 8; ++k) {
        const double z0 = -4.0 + 1.1 * k, z1 = -4.0 + 1.1 * (k + 1), near_z = 2.0 - 0.1;
        (z1 < near_z ? whole : z0 > near_z ? dropped : cut) += 12;
    }
    const std::string want = "triangles " + std::to_string(whole) + " whole, " + std::to_string(cut) + " cut, " +
                             std::to_string(dropped) + " dropped";
    const std::size_t at = run_.out.find("floor behind the eye");
    ASSERT_NE(at, std::string::npos) << "chapter-03 prints no \"floor behind the eye\" line in:\n" << run_.out;
    const std::string line = run_.out.substr(at, run_.out.find('\n', at) - at);
    EXPECT_NE(line.find(want), std::string::npos)
        << "the floor's line says \"" << line << "\", expected \"" << want << "\": a triangle cut down to a "
        << "smaller triangle (two corners behind the near plane) is cut too, though it still has three corners";
}

TEST_F(Chapter03, NoLineComesFromBehindTheEye) {
    motor::test::points(2);
    ASSERT_EQ(run_.exit_code, 0) << "chapter-03 exits with " << run_.exit_code << ", expected 0: " << run_.err;
    // The floor is below the eye (y = the bunny's lowest point < 0), so, clipped, every
    // floor pixel is below the horizon, row 200; divided without clipping, the floor
    // behind the eye comes back mirrored above it, drawn red.
    const motor::Rgb8 floor{120, 230, 140}, red{255, 80, 60};
    const motor::Image clipped = image("near_plane_clipped"), naive = image("near_plane_unclipped");
    int floor_above = 0, floor_pixels = 0, red_clipped = 0, red_naive_above = 0;
    for (int y = 0; y < 400; ++y)
        for (int x = 0; x < 400; ++x) {
            if (clipped.at(x, y) == floor) {
                ++floor_pixels;
                floor_above += y < 200;
            }
            red_clipped += clipped.at(x, y) == red;
            red_naive_above += y < 200 && naive.at(x, y) == red;
        }
    EXPECT_GT(floor_pixels, 1000) << "near_plane_clipped.png shows only " << floor_pixels
                                  << " floor pixels, expected over 1000";
    EXPECT_EQ(floor_above, 0) << "near_plane_clipped.png: " << floor_above << " floor pixels above row 200, the "
                              << "horizon, expected none: the floor behind the eye came back mirrored (clip before "
                                 "the divide)";
    EXPECT_EQ(red_clipped, 0) << "near_plane_clipped.png: " << red_clipped
                              << " red pixels (lines from behind the eye), expected none";
    EXPECT_GT(red_naive_above, 400) << "near_plane_unclipped.png: only " << red_naive_above
                                    << " red pixels above the horizon, expected over 400 (the mistake drawn on purpose)";
}

TEST_F(Chapter03, DeviceFigureNamesTheMappedCorners) {
    motor::test::points(1);
    ASSERT_EQ(run_.exit_code, 0) << "chapter-03 exits with " << run_.exit_code << ", expected 0: " << run_.err;
    const std::string svg = slurp(dir_ / "fig1_device_axes.svg");
    for (const char* label : {"NDC (-1, 1) → (0, 0)", "NDC (1, 1) → (400, 0)", "NDC (-1, -1) → (0, 400)",
                              "NDC (1, -1) → (400, 400)", "NDC (0, 0) → (200, 200)", "(0.5, 0.5)"})
        EXPECT_NE(svg.find(label), std::string::npos) << "fig1_device_axes.svg has no label \"" << label << "\"";
}

TEST(Chapter03Options, SizeAndBadOptions) {
    motor::test::points(1);
    const fs::path dir = motor::test::output_dir();
    const motor::test::ProgramRun run = motor::test::run_chapter("--out '" + dir.string() + "' --size 200x100");
    ASSERT_EQ(run.exit_code, 0) << "chapter-03 --size 200x100 exits with " << run.exit_code << ", expected 0: "
                                << run.err;
    const motor::Image im = motor::read_image(dir / "bunny_camera1_wireframe.png");
    EXPECT_EQ(im.width, 200) << "with --size 200x100 the image is " << im.width << " x " << im.height;
    EXPECT_EQ(im.height, 100) << "with --size 200x100 the image is " << im.width << " x " << im.height;
    const motor::test::ProgramRun bad = motor::test::run_chapter("--out '" + dir.string() + "' --size 0x5");
    EXPECT_EQ(bad.exit_code, 1) << "chapter-03 --size 0x5 exits with " << bad.exit_code << ", expected 1";
    EXPECT_EQ(bad.err.rfind("chapter-03: error: ", 0), 0u)
        << "chapter-03 --size 0x5 should say \"chapter-03: error: ...\", it says: " << bad.err;
    const motor::test::ProgramRun unknown = motor::test::run_chapter("--camera 4");
    EXPECT_EQ(unknown.exit_code, 1) << "chapter-03 --camera 4 exits with " << unknown.exit_code << ", expected 1";
    EXPECT_EQ(unknown.err.rfind("chapter-03: error: ", 0), 0u)
        << "chapter-03 --camera 4 should say \"chapter-03: error: ...\", it says: " << unknown.err;
}
