// Chapter 07: the chapter program. What it writes, its options and errors, and its figures
// against the golden images (which guard regressions; the other suites check correctness).

#include <filesystem>
#include <string>

#include "motor/texture.hpp"
#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

/// The program's default run, once for the whole suite.
class Program : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        out_ = motor::test::process_dir("chapter-07-default");
        run_ = motor::test::run_chapter("--out '" + out_.string() + "'");
    }
    static fs::path out_;
    static motor::test::ProgramRun run_;
};
fs::path Program::out_;
motor::test::ProgramRun Program::run_;

const char* const figures[] = {"fig4_affine_vs_perspective.png", "fig5_material1_texture.png",
                               "fig6_material2_texture.png", "cube_textured.png", "bunny_textured.png"};

TEST_F(Program, DefaultRunWritesEveryFigure) {
    motor::test::points(2);
    ASSERT_EQ(run_.exit_code, 0)
        << "the chapter program stopped with exit code " << run_.exit_code << ", expected 0; it said: "
        << run_.err;
    EXPECT_TRUE(run_.err.empty()) << "a run that succeeds writes nothing to standard error; it wrote: " << run_.err;
    for (const char* name : figures) {
        ASSERT_TRUE(fs::exists(out_ / name)) << "the program did not write " << name;
        EXPECT_NE(run_.out.find(name), std::string::npos) << "the program should say it wrote " << name;
        const motor::Image image = motor::read_image(out_ / name);
        const int width = std::string(name).rfind("fig4", 0) == 0 ? 800 : 400;
        EXPECT_EQ(image.width, width) << name << " should be " << width << " x 400 pixels, seen " << image.width
                                      << " x " << image.height;
        EXPECT_EQ(image.height, 400) << name << " should be " << width << " x 400 pixels, seen " << image.width
                                     << " x " << image.height;
    }
    EXPECT_NE(run_.out.find("72 of 3674 faces textured"), std::string::npos)
        << "the program should report \"72 of 3674 faces textured\" (the patch); it printed:\n" << run_.out;
}

void expect_figure(const fs::path& dir, const std::string& name) {
    const fs::path path = dir / (name + ".png");
    ASSERT_TRUE(fs::exists(path)) << "the program did not write " << path;
    motor::test::expect_matches_golden(motor::read_image(path), "07_textures_" + name);
}

TEST_F(Program, Fig4AffineVsPerspectiveMatchesGolden) {
    motor::test::points(1);
    expect_figure(out_, "fig4_affine_vs_perspective");
}

TEST_F(Program, Fig5Material1TextureMatchesGolden) {
    motor::test::points(1);
    expect_figure(out_, "fig5_material1_texture");
}

TEST_F(Program, Fig6Material2TextureMatchesGolden) {
    motor::test::points(1);
    expect_figure(out_, "fig6_material2_texture");
}

TEST_F(Program, TexturedCubeMatchesGolden) {
    motor::test::points(1);
    expect_figure(out_, "cube_textured");
}

TEST_F(Program, TexturedBunnyMatchesGolden) {
    motor::test::points(1);
    expect_figure(out_, "bunny_textured");
}

TEST(ProgramOptions, WriteAssetsRemakesTheCommittedTextures) {
    motor::test::points(2);
    const fs::path dir = motor::test::output_dir();
    const auto run = motor::test::run_chapter("--write-assets '" + dir.string() + "'");
    ASSERT_EQ(run.exit_code, 0)
        << "the chapter program stopped with exit code " << run.exit_code << ", expected 0; it said: "
        << run.err;
    for (const char* name : {"checker.png", "material1.png", "material2.png"}) {
        ASSERT_TRUE(fs::exists(dir / name)) << "chapter-07 --write-assets did not write " << name;
        const motor::Image made = motor::read_image(dir / name);
        const motor::Image committed = motor::read_image(motor::test::asset(std::string("textures/") + name));
        ASSERT_EQ(made.width, committed.width) << name << " written " << made.width << " wide, committed "
                                               << committed.width;
        ASSERT_EQ(made.height, committed.height) << name << " written " << made.height << " high, committed "
                                                 << committed.height;
        const int max_abs = motor::compare_images(made, committed).max_abs;
        EXPECT_LE(max_abs, 1) << name << " as written differs from the committed one by up to " << max_abs
                              << " levels (8-bit), expected at most 1";
    }
}

TEST(ProgramOptions, BadOptionsAndMissingTexturesFailWithOneLine) {
    motor::test::points(2);
    const fs::path dir = motor::test::output_dir();
    for (const std::string& arguments :
         {std::string("--filter cubic"), std::string("--faces 0"), std::string("--no-such-option 1"),
          "--assets '" + dir.string() + "' --out '" + (dir / "out").string() + "'"}) {
        const auto run = motor::test::run_chapter(arguments);
        EXPECT_EQ(run.exit_code, 1) << "chapter-07 " << arguments << " should stop with exit code 1, seen "
                                    << run.exit_code;
        EXPECT_EQ(run.err.rfind("chapter-07: error: ", 0), 0u)
            << "chapter-07 " << arguments << ": the error should start \"chapter-07: error: \"; it said: " << run.err;
        EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1)
            << "chapter-07 " << arguments << ": the error should be one line; it said: " << run.err;
    }
    EXPECT_FALSE(fs::exists(dir / "out" / "bunny_textured.png"))
        << "with its textures missing, the program should stop before writing bunny_textured.png";
}

TEST(ProgramOptions, FacesAndFilterOptions) {
    motor::test::points(1);
    const fs::path dir = motor::test::output_dir();
    const auto run = motor::test::run_chapter("--faces 10 --filter nearest --out '" + dir.string() + "'");
    ASSERT_EQ(run.exit_code, 0)
        << "the chapter program stopped with exit code " << run.exit_code << ", expected 0; it said: "
        << run.err;
    EXPECT_NE(run.out.find("10 of 3674 faces textured"), std::string::npos)
        << "--faces 10: the program should report \"10 of 3674 faces textured\"; it printed:\n" << run.out;
}

}  // namespace
