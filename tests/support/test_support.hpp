#pragma once
/// \file test_support.hpp
/// \brief What every graded suite shares: points, golden images, running a chapter program.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "test_print.hpp"  // the values the suites compare print as numbers and names
#include "test_message.hpp"  // the words of a failure: fixed(), first_difference(), needs()
#include "motor/image.hpp"
#include "motor/metrics.hpp"

namespace motor::test {

/// Records the points a test is worth (1–10; each chapter's suite totals 100), read by
/// `make grade` (tools/grade.py). With MOTOR_POINTS_ONLY=1 in the environment, grade.py's
/// first pass, it then stops the test at once, so the table of points is complete even for
/// a test that would crash or hang.
void points(int n);

/// The folder where a failing test of the running process leaves what a student should look
/// at: MOTOR_FAILURE_DIR/Suite.Test/ when that is set (tools/grade.py sets it to
/// build/grade/failures/chapter-NN, so that the images are written once, where the grade
/// names them), else build/grade/failures/Suite.Test/; created, emptied the first time it
/// is asked for.
std::filesystem::path failure_dir();

/// The committed assets folder.
std::filesystem::path asset(const std::string& relative);

/// A folder for this test's outputs under the build tree (created, emptied first).
std::filesystem::path output_dir();

/// A folder of `name` under the build tree that belongs to this process alone (created,
/// emptied first). CTest runs every test in a process of its own and several at once, so a
/// folder shared by a whole suite must not be shared between processes.
std::filesystem::path process_dir(const std::string& name);

/// The threshold a rendered image is held to against its golden image.
struct GoldenThreshold {
    double max_rmse = 1.0;      ///< RMSE in 8-bit units
    double max_pct_diff = 0.5;  ///< % of pixels differing by more than 1
};

/// Compares `image` with tests/golden/`name`.png under `threshold`. On failure says by how
/// much first, then writes the rendered, the expected and a difference image to
/// failure_dir() and names that folder once. With
/// MOTOR_UPDATE_GOLDEN=1 in the environment, writes the golden image instead (to be looked
/// at before it is committed).
void expect_matches_golden(const Image& image, const std::string& name,
                           GoldenThreshold threshold = {});

/// What a chapter program did when run.
struct ProgramRun {
    int exit_code = -1;  ///< the exit status (−1 when it did not exit normally)
    std::string out;     ///< standard output
    std::string err;     ///< standard error
};

/// Runs `program` with `arguments` (a shell word list), with the committed assets and a
/// 120 s time limit, capturing its output.
ProgramRun run_program(const std::string& program, const std::string& arguments);

#ifdef MOTOR_CHAPTER_PROGRAM
/// Runs this suite's chapter program with `arguments`.
inline ProgramRun run_chapter(const std::string& arguments) {
    return run_program(MOTOR_CHAPTER_PROGRAM, arguments);
}
#endif

}  // namespace motor::test
