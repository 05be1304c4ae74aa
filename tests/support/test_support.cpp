#include "test_support.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace motor::test {

namespace fs = std::filesystem;

fs::path asset(const std::string& relative) { return fs::path(MOTOR_TEST_ASSETS_DIR) / relative; }

fs::path output_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    fs::path dir = fs::path(MOTOR_TEST_OUTPUT_DIR) / info->test_suite_name() / info->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void points(int n) {
    ::testing::Test::RecordProperty("points", n);
    const char* only = std::getenv("MOTOR_POINTS_ONLY");
    // An exception is the one way out of the test body from inside a helper; GoogleTest
    // records it as a failure, which the points pass ignores.
    if (only && std::string(only) == "1") throw std::runtime_error("points only");
}

fs::path failure_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    static std::string emptied;  // one test a process under CTest, but not when run by hand
    const std::string test = std::string(info->test_suite_name()) + "." + info->name();
    const char* chosen = std::getenv("MOTOR_FAILURE_DIR");
    const fs::path base = chosen && *chosen ? fs::path(chosen)
                                            : fs::path(MOTOR_TEST_OUTPUT_DIR).parent_path() / "grade" / "failures";
    const fs::path dir = base / test;
    if (emptied != test) {
        fs::remove_all(dir);
        emptied = test;
    }
    fs::create_directories(dir);
    return dir;
}

fs::path process_dir(const std::string& name) {
    fs::path dir = fs::path(MOTOR_TEST_OUTPUT_DIR) / (name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

void expect_matches_golden(const Image& image, const std::string& name, GoldenThreshold threshold) {
    const fs::path golden = fs::path(MOTOR_TEST_GOLDEN_DIR) / (name + ".png");
    const char* update = std::getenv("MOTOR_UPDATE_GOLDEN");
    if (update && std::string(update) == "1") {
        write_png(image, golden);
        std::cout << "wrote golden image " << golden << " (look at it before committing)\n";
        return;
    }
    ASSERT_TRUE(fs::exists(golden)) << "no golden image " << golden
                                    << " (run with MOTOR_UPDATE_GOLDEN=1 to make it)";
    const Image expected = read_image(golden);
    if (image.width != expected.width || image.height != expected.height) {
        const fs::path dir = failure_dir();
        write_png(image, dir / (name + ".rendered.png"));
        write_png(expected, dir / (name + ".expected.png"));
        FAIL() << name << ": the image is " << image.width << "x" << image.height << " pixels, its golden image "
               << expected.width << "x" << expected.height << "\nimages: " << dir.string() << "/" << name
               << ".{rendered,expected}.png";
    }
    const ImageError e = compare_images(image, expected);
    const bool ok = e.rmse <= threshold.max_rmse && e.pct_diff <= threshold.max_pct_diff;
    if (!ok) {
        const fs::path dir = failure_dir();
        write_png(image, dir / (name + ".rendered.png"));
        write_png(expected, dir / (name + ".expected.png"));
        write_png(difference_image(image, expected), dir / (name + ".diff.png"));
        ADD_FAILURE() << std::setprecision(3) << name << ": rmse " << e.rmse << " (limit " << threshold.max_rmse
                      << "), " << e.pct_diff
                      << " % of the pixels differ (limit " << threshold.max_pct_diff
                      << " %) from the golden image\nimages: " << dir.string() << "/" << name
                      << ".{rendered,expected,diff}.png (the difference is bright where they differ)";
    }
}

namespace {
std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
}  // namespace

ProgramRun run_program(const std::string& program, const std::string& arguments) {
    static int counter = 0;
    const fs::path dir = fs::path(MOTOR_TEST_OUTPUT_DIR) / "runs";
    fs::create_directories(dir);
    const std::string stem = (dir / (std::to_string(::getpid()) + "-" + std::to_string(counter++))).string();
    const std::string command = "MOTOR_ASSETS='" MOTOR_TEST_ASSETS_DIR "' timeout 120 '" + program +
                                "' " + arguments + " >'" + stem + ".out' 2>'" + stem + ".err' </dev/null";
    const int status = std::system(command.c_str());
    ProgramRun run;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = slurp(stem + ".out");
    run.err = slurp(stem + ".err");
    return run;
}

}  // namespace motor::test
