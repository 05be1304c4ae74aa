// The programs' options (cli.hpp, on CLI11): --help answers, a mistyped option names the
// nearest one, and every bad word is one line and exit status 1, never ignored.

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "motor/cli.hpp"
#include "motor/error.hpp"
#include "error_of.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using hostile::error_of;

namespace {

/// The programs and their names, as they print them.
const std::vector<std::pair<std::string, std::string>> programs = {
    {"chapter-01", MOTOR_CHAPTER_01}, {"chapter-02", MOTOR_CHAPTER_02}, {"chapter-03", MOTOR_CHAPTER_03},
    {"chapter-04", MOTOR_CHAPTER_04}, {"chapter-05", MOTOR_CHAPTER_05}, {"chapter-06", MOTOR_CHAPTER_06},
    {"chapter-07", MOTOR_CHAPTER_07}, {"chapter-08", MOTOR_CHAPTER_08}, {"subdivide", MOTOR_SUBDIVIDE},
};

int count_lines(const std::string& text) { return static_cast<int>(std::count(text.begin(), text.end(), '\n')); }

/// A program's options of every kind, read from `words`; `read` sees them after parse().
struct Sample {
    motor::Options options;
    const std::string& out;
    const int& frames;
    const float& turn;
    const std::pair<int, int>& size;
    const bool& cull;
    const std::string& stepping;
    const bool& window;

    explicit Sample(std::vector<std::string> words)
        : options("sample", "A program of every kind of option.", std::move(words)),
          out(options.text("out", "DIR", "out/sample", "the folder")),
          frames(options.integer("frames", 15, 1, 1000, "frames timed")),
          turn(options.number("rotate-y", "DEG", 0.0f, "a turn")),
          size(options.size("size", {400, 400}, "the image")),
          cull(options.on_off("cull", true, "cull back faces")),
          stepping(options.choice("stepping", "direct", {"direct", "incremental"}, "edges")),
          window(options.flag("window", "open the window")) {}
};

/// The message of parse() on `words`.
std::string refusal(std::vector<std::string> words) {
    Sample sample(std::move(words));
    return error_of([&] { sample.options.parse(); });
}

}  // namespace

TEST(HostileCli, OptionsReadEveryKindAndKeepTheDefaults) {
    Sample given({"--out", "a b", "--frames=7", "--rotate-y", "-30.5", "--size", "64x32", "--cull", "off",
                  "--stepping", "incremental", "--window"});
    given.options.parse();
    EXPECT_EQ(given.out, "a b");
    EXPECT_EQ(given.frames, 7);
    EXPECT_EQ(given.turn, -30.5f);
    EXPECT_EQ(given.size, std::make_pair(64, 32));
    EXPECT_FALSE(given.cull);
    EXPECT_EQ(given.stepping, "incremental");
    EXPECT_TRUE(given.window);
    EXPECT_TRUE(given.options.given("frames"));

    Sample none({});
    none.options.parse();
    EXPECT_EQ(none.out, "out/sample");
    EXPECT_EQ(none.frames, 15);
    EXPECT_EQ(none.size, std::make_pair(400, 400));
    EXPECT_TRUE(none.cull);
    EXPECT_FALSE(none.window);
    EXPECT_FALSE(none.options.given("frames"));
}

TEST(HostileCli, HelpListsEveryOptionWithItsDefaultAndRange) {
    Sample sample({});
    const std::string help = sample.options.help();
    for (const char* line : {"--out DIR", "the folder (default: out/sample)", "--frames N",
                             "frames timed (1 to 1000; default: 15)", "--rotate-y DEG", "(default: 0)",
                             "--size WxH", "each side 1 to 16384, at most 8192x8192 pixels; default: 400x400",
                             "--cull on|off", "(default: on)", "--stepping direct|incremental", "(default: direct)",
                             "--window", "-h,--help", "A program of every kind of option."})
        EXPECT_NE(help.find(line), std::string::npos) << line << " not in:\n" << help;
    sample.options.describe_default("size", "the scene's");
    EXPECT_NE(sample.options.help().find("default: the scene's)"), std::string::npos);
}

TEST(HostileCli, EveryBadWordIsRefusedWithItsName) {
    const std::pair<std::vector<std::string>, std::string> cases[] = {
        {{"--frames", "1", "--frames", "2"}, "option --frames: given twice"},
        {{"--window", "--window"}, "option --window: given twice"},
        {{"--out"}, "option --out: needs a value"},
        {{"--out", "--frames", "3"}, "option --out: needs a value"},
        {{"--out="}, "option --out: needs a value"},
        {{"--window=yes"}, "option --window: takes no value, got 'yes'"},
        {{"--frames", "0"}, "option --frames: expected a whole number from 1 to 1000, got '0'"},
        {{"--frames", "7x"}, "option --frames: expected a whole number from 1 to 1000, got '7x'"},
        {{"--rotate-y", "inf"}, "option --rotate-y: expected a finite number, got 'inf'"},
        {{"--cull", "yes"}, "option --cull: expected on|off, got 'yes'"},
        {{"--stepping", "fast"}, "option --stepping: expected direct|incremental, got 'fast'"},
        {{"--size", "0x4"}, "option --size: expected WxH"},
        {{"out"}, "unexpected argument 'out'"},
        {{"--window", "yes"}, "unexpected argument 'yes'"},
        {{"---"}, "unexpected argument '---'"},
        {{"-x"}, "option -x: unknown option (--help lists them)"},
        {{"--frobnicate", "1"}, "option --frobnicate: unknown option (--help lists them)"},
        // A slip of the fingers names the option meant; a word far from all of them does not.
        {{"--frmaes", "3"}, "option --frmaes: unknown option (did you mean --frames? --help lists them)"},
        {{"--sise=8x8"}, "option --sise: unknown option (did you mean --size? --help lists them)"},
        {{"--rotate", "3"}, "option --rotate: unknown option (did you mean --rotate-y? --help lists them)"},
        {{"--hlep"}, "option --hlep: unknown option (did you mean --help? --help lists them)"},
    };
    for (const auto& [words, says] : cases) {
        const std::string message = refusal(words);
        EXPECT_EQ(message.rfind(says, 0), 0u) << words.front() << ": " << message;
    }
}

TEST(HostileCli, HelpPrintsAndEndsTheProgramWithStatusZero) {
    Sample sample({"--frames", "3", "--help"});
    EXPECT_THROW(sample.options.parse(), motor::Options::HelpShown);
    const fs::path dir = motor::test::output_dir() / "help";
    fs::remove_all(dir);
    for (const auto& [name, program] : programs)
        for (const char* flag : {"--help", "-h"}) {
            // With --out, to see that nothing runs after the help: no folder is made.
            const auto run = motor::test::run_program(program, std::string(flag) + " --out '" + (dir / name).string() + "'");
            EXPECT_EQ(run.exit_code, 0) << name << " " << flag << ": " << run.err;
            EXPECT_EQ(run.err, "") << name;
            EXPECT_NE(run.out.find("Usage: " + name + " [OPTIONS]"), std::string::npos) << name << ":\n" << run.out;
            EXPECT_NE(run.out.find("--out "), std::string::npos) << name << ":\n" << run.out;
            EXPECT_FALSE(fs::exists(dir / name)) << name << " " << flag;
        }
}

TEST(HostileCli, EveryProgramRefusesAMistypedOptionInOneLine) {
    for (const auto& [name, program] : programs) {
        const auto run = motor::test::run_program(program, "--ot /tmp/never");
        EXPECT_EQ(run.exit_code, 1) << name;
        EXPECT_EQ(count_lines(run.err), 1) << name << ": " << run.err;
        EXPECT_EQ(run.err, name + ": error: option --ot: unknown option (did you mean --out? --help lists them)\n");
        EXPECT_EQ(run.out, "") << name;
    }
}
