// The chapter program: its default run, the report's keys on the command line, and how it
// refuses bad input.

#include <filesystem>
#include <cstdio>
#include <sstream>
#include <string>

#include "motor/image.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using motor::test::run_chapter;

/// Runs chapter-08 with `arguments` and `--out DIR/name`, expects success, returns the image.
motor::Image render_to(const fs::path& dir, const std::string& name, const std::string& arguments) {
    const fs::path file = dir / name;
    const motor::test::ProgramRun run = run_chapter(arguments + " --out '" + file.string() + "'");
    EXPECT_EQ(run.exit_code, 0) << "chapter-08 " << arguments << " stopped with exit code " << run.exit_code
                                << ", expected 0; it said: " << run.err;
    if (run.exit_code != 0) return {};
    return motor::read_image(file);
}

/// The check: `a` and `b` are the same image, pixel for pixel; else how many pixels differ
/// and where the first is.
::testing::AssertionResult same_image(const motor::Image& a, const motor::Image& b) {
    if (a.width != b.width || a.height != b.height)
        return ::testing::AssertionFailure() << "the images are " << a.width << " x " << a.height << " and "
                                             << b.width << " x " << b.height;
    std::size_t differ = 0, first = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
        if (!(a.pixels[i] == b.pixels[i]) && differ++ == 0) first = i;
    if (differ == 0) return ::testing::AssertionSuccess() << "the images are the same, pixel for pixel";
    return ::testing::AssertionFailure() << differ << " pixels differ, the first at (" << first % a.width << ", "
                                         << first / a.width << ")";
}

int count_lines(const std::string& s) {
    int n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

}  // namespace

// With no options: the three figures, each stage's time, the statistics.
TEST(Program, DefaultRunWritesTheThreeFigures) {
    motor::test::points(3);
    const fs::path dir = motor::test::output_dir();
    const auto run = run_chapter("--out '" + dir.string() + "'");
    ASSERT_EQ(run.exit_code, 0)
        << "the chapter program stopped with exit code " << run.exit_code << ", expected 0; it said: "
        << run.err;
    EXPECT_EQ(run.err, "") << "a run that succeeds writes nothing to standard error";
    for (const char* name : {"fig8_cube_phong_texture.png", "fig9_bunny_camera1_material2.png",
                             "fig10_bunny_camera2_material2.png"}) {
        const fs::path file = dir / name;
        ASSERT_TRUE(fs::exists(file)) << "the program did not write " << file;
        const motor::Image image = motor::read_image(file);
        EXPECT_EQ(image.width, 400) << name << " should be 400 x 400 pixels, seen " << image.width << " x "
                                    << image.height;
        EXPECT_EQ(image.height, 400) << name << " should be 400 x 400 pixels, seen " << image.width << " x "
                                     << image.height;
        long long lit = 0;
        for (const motor::Rgb8& p : image.pixels) lit += !(p == motor::Rgb8{});
        EXPECT_GT(lit, 20000) << name << ": only " << lit << " pixels are not black, expected more than 20000 "
                              << "(is the scene drawn with its lights, from its camera?)";
        EXPECT_NE(run.out.find("wrote " + file.string()), std::string::npos)
            << "the program should say \"wrote " << file.string() << "\"";
    }
    for (const char* stage :
         {"load scene", "vertices", "raster and shade", "frame", "write png", "stats: triangles"})
        EXPECT_NE(run.out.find(stage), std::string::npos)
            << "the program should print the time of the stage \"" << stage << "\"; it printed:\n" << run.out;
    EXPECT_EQ(fs::exists(dir / "view.png"), false) << "the default run writes the three figures, not view.png";
}

// Key 2 is camera 2; RRR is a turn of 90°; twelve Rs come back to the start exactly (see
// transform_test: the angle is reduced in degrees, so the tolerance is zero); B is --blue off.
TEST(Program, KeysEqualTheirOptions) {
    motor::test::points(4);
    const fs::path dir = motor::test::output_dir();
    const motor::Image start = render_to(dir, "start.png", "");
    EXPECT_TRUE(same_image(render_to(dir, "k2.png", "--keys 2"), render_to(dir, "c2.png", "--camera 2")))
        << ": key 2 picks camera 2, the same picture as --camera 2";
    EXPECT_TRUE(same_image(render_to(dir, "k31.png", "--keys 31"), start))
        << ": keys 3 then 1 come back to camera 1, the default picture";
    const motor::Image rrr = render_to(dir, "rrr.png", "--keys RRR");
    EXPECT_TRUE(same_image(rrr, render_to(dir, "r90.png", "--rotate-y 90")))
        << ": three presses of R (30° each) are --rotate-y 90, bit for bit (the turn is reduced in degrees)";
    EXPECT_FALSE(same_image(rrr, start)) << ": --keys RRR should turn the object, yet the picture did not change";
    EXPECT_TRUE(same_image(render_to(dir, "r12.png", "--keys RRRRRRRRRRRR"), start))
        << ": twelve presses of R are 360°, the start exactly (see Transform.TwelveTurnsOf30DegreesReturnExactly)";
    EXPECT_TRUE(same_image(render_to(dir, "kb.png", "--keys B"), render_to(dir, "boff.png", "--blue off")))
        << ": key B turns the blue light off, the same picture as --blue off";
    EXPECT_TRUE(same_image(render_to(dir, "kbb.png", "--keys bB"), start))
        << ": b then B toggles the blue light off and on again (either case), the default picture";
}

// --blue off changes the blue channel only (the light is (0, 0, 1)), on camera 2 and with
// material 1 as well.
TEST(Program, BlueOffChangesOnlyBlue) {
    motor::test::points(2);
    const fs::path dir = motor::test::output_dir();
    const motor::Image on = render_to(dir, "on.png", "--camera 2 --material 1");
    const motor::Image off = render_to(dir, "off.png", "--camera 2 --material 1 --blue off");
    ASSERT_EQ(on.pixels.size(), off.pixels.size()) << "--blue off changed the image's size";
    long long changed = 0;
    for (std::size_t i = 0; i < on.pixels.size(); ++i) {
        const std::string where = "pixel (" + std::to_string(i % on.width) + ", " + std::to_string(i / on.width) +
                                  ") of --camera 2 --material 1: ";
        ASSERT_EQ(on.pixels[i].r, off.pixels[i].r)
            << where << "red " << int(on.pixels[i].r) << " with the blue light, " << int(off.pixels[i].r)
            << " without: the blue light (0, 0, 1) adds no red";
        ASSERT_EQ(on.pixels[i].g, off.pixels[i].g)
            << where << "green " << int(on.pixels[i].g) << " with the blue light, " << int(off.pixels[i].g)
            << " without: the blue light (0, 0, 1) adds no green";
        changed += on.pixels[i].b != off.pixels[i].b;
    }
    EXPECT_GT(changed, 1000) << "--blue off changed the blue of only " << changed
                             << " pixels, expected more than 1000: is the light named \"blue\" switched off?";
}

// Options that pick another view: --size sets the image, --shading and --material change it.
TEST(Program, SizeShadingAndMaterialOptions) {
    motor::test::points(2);
    const fs::path dir = motor::test::output_dir();
    const motor::Image wide = render_to(dir, "wide.png", "--size 320x200");
    EXPECT_EQ(wide.width, 320) << "--size 320x200: 320 x 200 pixels, seen " << wide.width << " x " << wide.height;
    EXPECT_EQ(wide.height, 200) << "--size 320x200: 320 x 200 pixels, seen " << wide.width << " x " << wide.height;
    const motor::Image phong = render_to(dir, "phong.png", "");
    EXPECT_FALSE(same_image(render_to(dir, "flat.png", "--shading flat"), phong))
        << ": --shading flat should change the default (Phong) picture";
    EXPECT_FALSE(same_image(render_to(dir, "m1.png", "--material 1"), phong))
        << ": --material 1 should change the picture (the scene's own is material 2)";
    EXPECT_TRUE(same_image(render_to(dir, "m2.png", "--material 2"), phong))  // the scene's own
        << ": --material 2 is the scene's own material, the default picture";
    const motor::Image cube = render_to(dir, "cube.png", "--mesh meshes/cube.obj");
    EXPECT_FALSE(same_image(cube, phong)) << ": --mesh meshes/cube.obj should draw the cube, not the bunny";
}

// Bad input: one line on stderr naming the problem, exit status 1, no image.
TEST(Program, BadInputIsOneLineAndExitOne) {
    motor::test::points(3);
    const fs::path dir = motor::test::output_dir();
    struct Case {
        std::string arguments;
        std::string says;
    };
    const Case cases[] = {
        {"--mesh meshes/bad/nan_vertex.obj", "nan_vertex.obj"},
        {"--mesh meshes/bad/garbage.bin", "garbage.bin"},
        {"--mesh no/such.obj", "no/such.obj"},
        {"--keys 12X", "unknown key 'X'"},
        {"--scene scenes/bench.json --camera 2", "no camera 2"},
        {"--scene scenes/bench.json --keys 3", "no camera 3"},
        {"--camera 4", "--camera"},
        {"--shading toon", "--shading"},
        {"--scene scenes/none.json", "scenes/none.json"},
        {"--frobnicate 1", "--frobnicate"},
    };
    for (const Case& c : cases) {
        const fs::path file = dir / "x.png";
        const auto run = run_chapter(c.arguments + " --out '" + file.string() + "'");
        EXPECT_EQ(run.exit_code, 1) << "chapter-08 " << c.arguments << " should stop with exit code 1, seen "
                                    << run.exit_code;
        EXPECT_EQ(count_lines(run.err), 1) << "chapter-08 " << c.arguments << ": the error should be one line; it "
                                           << "said: " << run.err;
        EXPECT_EQ(run.err.rfind("chapter-08: error: ", 0), 0u)
            << "chapter-08 " << c.arguments << ": the error should start \"chapter-08: error: \"; it said: "
            << run.err;
        EXPECT_NE(run.err.find(c.says), std::string::npos)
            << "chapter-08 " << c.arguments << ": the error should name \"" << c.says << "\"; it said: " << run.err;
        EXPECT_FALSE(fs::exists(file)) << "chapter-08 " << c.arguments << " failed, yet wrote an image";
    }
}

// --frames N prints one timing line (render only), in a fixed format a script can read.
TEST(Program, FramesPrintsOneTimingLine) {
    motor::test::points(1);
    const auto run = run_chapter("--frames 3 --size 100x100");
    ASSERT_EQ(run.exit_code, 0)
        << "the chapter program stopped with exit code " << run.exit_code << ", expected 0; it said: "
        << run.err;
    // frames=3 median_ms=X min_ms=Y max_ms=Z, nothing else on the line, min <= median <= max.
    int matches = 0;
    std::istringstream lines(run.out);
    for (std::string l; std::getline(lines, l);) {
        int frames = 0, used = 0;
        double median = -1, lo = -1, hi = -1;
        if (std::sscanf(l.c_str(), "frames=%d median_ms=%lf min_ms=%lf max_ms=%lf%n", &frames,
                        &median, &lo, &hi, &used) == 4 &&
            used == static_cast<int>(l.size())) {
            ++matches;
            EXPECT_EQ(frames, 3) << "--frames 3: the timing line should say frames=3: " << l;
            EXPECT_LE(lo, median) << "the timing line's min_ms is above its median_ms: " << l;
            EXPECT_LE(median, hi) << "the timing line's median_ms is above its max_ms: " << l;
            EXPECT_GT(lo, 0.0) << "the timing line's min_ms should be above 0: " << l;
        }
    }
    EXPECT_EQ(matches, 1) << "--frames 3 should print exactly one line \"frames=3 median_ms=X min_ms=Y max_ms=Z\", "
                          << "seen " << matches << "; it printed:\n" << run.out;
}
