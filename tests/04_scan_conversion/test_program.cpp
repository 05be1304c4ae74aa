// Chapter 04: the program chapter-04, run as a student runs it.

#include <algorithm>
#include <filesystem>
#include <string>

#include "motor/image.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

long long covered_pixels(const motor::Image& image) {
    long long n = 0;
    for (const motor::Rgb8& p : image.pixels) n += !(p == motor::Rgb8{});
    return n;
}

}  // namespace

// The default run writes its five files and reports its stages; the flat-shaded bunny is
// held against its golden image: at most 0.1 % of pixels may differ and RMSE ≤ 4 (with a
// colour per face, one pixel won by another triangle differs by ~100 levels, so this allows
// about 160 such pixels and nothing systematic). The depth image covers exactly the same
// pixels as the colour image.
TEST(Program, WritesItsFilesAndMatchesGolden) {
    motor::test::points(4);
    const fs::path out = motor::test::output_dir() / "out";
    const motor::test::ProgramRun run = motor::test::run_chapter("--out '" + out.string() + "' --frames 3");
    ASSERT_EQ(run.exit_code, 0) << "chapter-04 exits with " << run.exit_code << ", expected 0: " << run.err;
    EXPECT_EQ(run.err, "") << "chapter-04 wrote to stderr on a good run: " << run.err;
    for (const char* stage : {"load", "transform", "scan conversion", "truncation demo"})
        EXPECT_NE(run.out.find(stage), std::string::npos) << "no stage " << stage << " in\n" << run.out;
    for (const char* file : {"bunny_flat.png", "bunny_depth.png", "report_truncation_gaps.png", "top_left_rule.png",
                             "fig2_edge_buffer.svg"}) {
        ASSERT_TRUE(fs::exists(out / file)) << "chapter-04 did not write " << file << " into --out";
        EXPECT_GT(fs::file_size(out / file), 200u) << file << " is only " << fs::file_size(out / file)
                                                   << " bytes, expected over 200";
        EXPECT_NE(run.out.find(file), std::string::npos) << "the program does not say it wrote " << file;
    }
    const motor::Image flat = motor::read_image(out / "bunny_flat.png");
    const motor::Image depth = motor::read_image(out / "bunny_depth.png");
    ASSERT_EQ(flat.width, 400) << "bunny_flat.png is " << flat.width << " pixels wide, expected 400";
    ASSERT_EQ(flat.height, 400) << "bunny_flat.png is " << flat.height << " pixels high, expected 400";
    for (std::size_t i = 0; i < flat.pixels.size(); ++i)
        ASSERT_EQ(flat.pixels[i] == motor::Rgb8{}, depth.pixels[i] == motor::Rgb8{})
            << "pixel (" << i % 400 << ", " << i / 400 << ") is "
            << (flat.pixels[i] == motor::Rgb8{} ? "background" : "covered") << " in bunny_flat.png but "
            << (depth.pixels[i] == motor::Rgb8{} ? "background" : "covered")
            << " in bunny_depth.png: both images come from the same fragments";
    // The normalised bunny seen from 2 units away with a 60° field of view fills a good part.
    EXPECT_GT(covered_pixels(flat), 30000)
        << "the bunny covers " << covered_pixels(flat) << " of the 400 x 400 pixels, expected 30000 to 120000"
        << (covered_pixels(flat) == 0 ? ": nothing is drawn; see test EdgeBuffer.KnownTriangleMatchesHandComputedRows"
                                      : "");
    EXPECT_LT(covered_pixels(flat), 120000) << "the bunny covers " << covered_pixels(flat)
                                            << " of the 400 x 400 pixels, expected 30000 to 120000";
    motor::test::expect_matches_golden(flat, "04_scan_conversion_bunny_flat", {4.0, 0.1});
    // The SVG figure names the edges and their sides.
    EXPECT_GT(fs::file_size(out / "fig2_edge_buffer.svg"), 2000u)
        << "fig2_edge_buffer.svg is only " << fs::file_size(out / "fig2_edge_buffer.svg")
        << " bytes, expected over 2000 (the figure names the edges and their sides)";
}

// The bunny is closed: every eye ray that meets it enters through a face turned towards
// the eye, so dropping the back faces cannot change which pixels are covered.
TEST(Program, CullingDoesNotChangeTheClosedBunnysCoverage) {
    motor::test::points(3);
    const fs::path dir = motor::test::output_dir();
    const auto on = motor::test::run_chapter("--out '" + (dir / "on").string() + "' --frames 1 --cull on");
    const auto off = motor::test::run_chapter("--out '" + (dir / "off").string() + "' --frames 1 --cull off");
    ASSERT_EQ(on.exit_code, 0) << "chapter-04 exits with " << on.exit_code << ", expected 0: " << on.err;
    ASSERT_EQ(off.exit_code, 0) << "chapter-04 exits with " << off.exit_code << ", expected 0: " << off.err;
    const motor::Image a = motor::read_image(dir / "on" / "bunny_depth.png");
    const motor::Image b = motor::read_image(dir / "off" / "bunny_depth.png");
    long long differ = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        differ += (a.pixels[i] == motor::Rgb8{}) != (b.pixels[i] == motor::Rgb8{});
    EXPECT_EQ(differ, 0) << differ << " pixels are covered with --cull on and not with --cull off, or the other way: "
                         << "the bunny is closed, so culling the faces turned away may not change its outline";
}

// Bad options and a missing mesh: one line on stderr, exit status 1, nothing written.
TEST(Program, RefusesBadInputWithOneLine) {
    motor::test::points(1);
    const fs::path dir = motor::test::output_dir() / "out";
    for (const std::string args : {"--frames 0", "--subpixel 40", "--stepping sideways", "--mesh no/such.obj",
                                   "--size 0x10", "--colour index"}) {
        const auto run = motor::test::run_chapter("--out '" + dir.string() + "' " + args);
        EXPECT_EQ(run.exit_code, 1) << "chapter-04 " << args << " exits with " << run.exit_code
                                    << ", expected 1 (bad input)";
        EXPECT_EQ(run.err.rfind("chapter-04: error: ", 0), 0u)
            << "chapter-04 " << args << " should say \"chapter-04: error: ...\" on stderr, it says: " << run.err;
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1)
            << "chapter-04 " << args << " should write one line on stderr, it writes: " << run.err;
        EXPECT_FALSE(fs::exists(dir)) << "chapter-04 " << args << " refused its input but still made " << dir;
    }
}
