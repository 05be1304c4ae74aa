// The chapter program: its default run, the report's keys on the command line, and how it
// refuses bad input.

#include <filesystem>
#include <cstdio>
#include <sstream>

#include "motor/image.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;
using motor::test::run_chapter;

/// Runs chapter-08 with `arguments` and `--out DIR/name`, expects success, returns the image.
motor::Image render_to(const fs::path& dir, const std::string& name, const std::string& arguments) {
    const fs::path file = dir / name;
    const motor::test::ProgramRun run = run_chapter(arguments + " --out '" + file.string() + "'");
    EXPECT_EQ(run.exit_code, 0) << arguments << "\n" << run.err;
    if (run.exit_code != 0) return {};
    return motor::read_image(file);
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
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err, "");
    for (const char* name : {"fig8_cube_phong_texture.png", "fig9_bunny_camera1_material2.png",
                             "fig10_bunny_camera2_material2.png"}) {
        const fs::path file = dir / name;
        ASSERT_TRUE(fs::exists(file)) << file;
        const motor::Image image = motor::read_image(file);
        EXPECT_EQ(image.width, 400);
        EXPECT_EQ(image.height, 400);
        long long lit = 0;
        for (const motor::Rgb8& p : image.pixels) lit += !(p == motor::Rgb8{});
        EXPECT_GT(lit, 20000) << name;
        EXPECT_NE(run.out.find("wrote " + file.string()), std::string::npos);
    }
    for (const char* stage :
         {"load scene", "vertices", "raster and shade", "frame", "write png", "stats: triangles"})
        EXPECT_NE(run.out.find(stage), std::string::npos) << stage;
    EXPECT_EQ(fs::exists(dir / "view.png"), false);
}

// Key 2 is camera 2; RRR is a turn of 90°; twelve Rs come back to the start exactly (see
// transform_test: the angle is reduced in degrees, so the tolerance is zero); B is --blue off.
TEST(Program, KeysEqualTheirOptions) {
    motor::test::points(4);
    const fs::path dir = motor::test::output_dir();
    const motor::Image start = render_to(dir, "start.png", "");
    EXPECT_EQ(render_to(dir, "k2.png", "--keys 2").pixels,
              render_to(dir, "c2.png", "--camera 2").pixels);
    EXPECT_EQ(render_to(dir, "k31.png", "--keys 31").pixels, start.pixels);
    const motor::Image rrr = render_to(dir, "rrr.png", "--keys RRR");
    EXPECT_EQ(rrr.pixels, render_to(dir, "r90.png", "--rotate-y 90").pixels);
    EXPECT_NE(rrr.pixels, start.pixels);
    EXPECT_EQ(render_to(dir, "r12.png", "--keys RRRRRRRRRRRR").pixels, start.pixels);
    EXPECT_EQ(render_to(dir, "kb.png", "--keys B").pixels,
              render_to(dir, "boff.png", "--blue off").pixels);
    EXPECT_EQ(render_to(dir, "kbb.png", "--keys bB").pixels, start.pixels);
}

// --blue off changes the blue channel only (the light is (0, 0, 1)), on camera 2 and with
// material 1 as well.
TEST(Program, BlueOffChangesOnlyBlue) {
    motor::test::points(2);
    const fs::path dir = motor::test::output_dir();
    const motor::Image on = render_to(dir, "on.png", "--camera 2 --material 1");
    const motor::Image off = render_to(dir, "off.png", "--camera 2 --material 1 --blue off");
    ASSERT_EQ(on.pixels.size(), off.pixels.size());
    long long changed = 0;
    for (std::size_t i = 0; i < on.pixels.size(); ++i) {
        ASSERT_EQ(on.pixels[i].r, off.pixels[i].r);
        ASSERT_EQ(on.pixels[i].g, off.pixels[i].g);
        changed += on.pixels[i].b != off.pixels[i].b;
    }
    EXPECT_GT(changed, 1000);
}

// Options that pick another view: --size sets the image, --shading and --material change it.
TEST(Program, SizeShadingAndMaterialOptions) {
    motor::test::points(2);
    const fs::path dir = motor::test::output_dir();
    const motor::Image wide = render_to(dir, "wide.png", "--size 320x200");
    EXPECT_EQ(wide.width, 320);
    EXPECT_EQ(wide.height, 200);
    const motor::Image phong = render_to(dir, "phong.png", "");
    EXPECT_NE(render_to(dir, "flat.png", "--shading flat").pixels, phong.pixels);
    EXPECT_NE(render_to(dir, "m1.png", "--material 1").pixels, phong.pixels);
    EXPECT_EQ(render_to(dir, "m2.png", "--material 2").pixels, phong.pixels);  // the scene's own
    const motor::Image cube = render_to(dir, "cube.png", "--mesh meshes/cube.obj");
    EXPECT_NE(cube.pixels, phong.pixels);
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
        EXPECT_EQ(run.exit_code, 1) << c.arguments;
        EXPECT_EQ(count_lines(run.err), 1) << c.arguments << ": " << run.err;
        EXPECT_EQ(run.err.rfind("chapter-08: error: ", 0), 0u) << run.err;
        EXPECT_NE(run.err.find(c.says), std::string::npos) << c.arguments << ": " << run.err;
        EXPECT_FALSE(fs::exists(file)) << c.arguments;
    }
}

// --frames N prints one timing line (render only), in a fixed format a script can read.
TEST(Program, FramesPrintsOneTimingLine) {
    motor::test::points(1);
    const auto run = run_chapter("--frames 3 --size 100x100");
    ASSERT_EQ(run.exit_code, 0) << run.err;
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
            EXPECT_EQ(frames, 3);
            EXPECT_LE(lo, median);
            EXPECT_LE(median, hi);
            EXPECT_GT(lo, 0.0);
        }
    }
    EXPECT_EQ(matches, 1) << run.out;
}
