#pragma once
/// \file cli.hpp
/// \brief Command-line options of the programs (on CLI11: `--help`, "did you mean"), and the
/// error boundary of main().
///
/// A program declares each option (its name, default, range and a line of help) into the
/// Options that run_program() hands it, then calls parse(); each declaration returns a
/// reference to where parse() puts the value (the default until then):
///
///     int main(int argc, char** argv) {
///         return motor::run_program("chapter-04", "Chapter 04: scan conversion.", argc, argv,
///                                   [](motor::Options& cli) {
///             const std::string& assets = cli.assets();
///             const std::string& out = cli.text("out", "DIR", "out/chapter-04", "the pictures' folder");
///             const int& frames = cli.integer("frames", 15, 1, 1000, "frames timed");
///             const auto& [width, height] = cli.size("size", {400, 400}, "the device");
///             cli.parse();  // with --help: prints the list, and the program ends with status 0
///             ...           // the values are read from here on
///         });
///     }
///
/// `--help` (or `-h`) lists every option with its value's name, help, range or choices and
/// default. A word that is not a declared option, an option given twice, a missing value, a
/// value out of range: each is a motor::Error, which run_program() prints as one line
/// `program: error: option --name: ...` with exit status 1; an unknown option names the
/// nearest declared one when it is close ("did you mean --frames?"). Values are
/// `--name value` or `--name=value`; a value may not begin with `--` (`--out --size 8x8` is a
/// missing value). CLI11 splits the words and prints the help; the checks and their messages
/// are Motor's, in cli.cpp.

#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace CLI {
class App;
}  // namespace CLI

namespace motor {

/// A program's options: declared (name, default, range, help), then parsed from its words.
class Options {
public:
    /// The options of `program` (its name in messages and in `--help`), described by
    /// `about` (the first line of `--help`), to be read from `words` (argv without argv[0]).
    Options(std::string program, std::string about, std::vector<std::string> words);
    ~Options();
    Options(const Options&) = delete;             ///< the values are referred to in place
    Options& operator=(const Options&) = delete;  ///< the values are referred to in place

    /// `--name VALUE_NAME` (e.g. `--out DIR`): any text but an empty one.
    const std::string& text(const std::string& name, const std::string& value_name,
                            const std::string& fallback, const std::string& help);
    /// `--name N`: a whole number in [lo, hi].
    const int& integer(const std::string& name, int fallback, int lo, int hi, const std::string& help);
    /// `--name VALUE_NAME` (e.g. `--rotate-y DEG`): a finite number.
    const float& number(const std::string& name, const std::string& value_name, float fallback,
                        const std::string& help);
    /// `--name WxH`: two whole numbers in [1, 16384], at most max_render_pixels in all.
    const std::pair<int, int>& size(const std::string& name, std::pair<int, int> fallback,
                                    const std::string& help);
    /// `--name on|off`.
    const bool& on_off(const std::string& name, bool fallback, const std::string& help);
    /// `--name a|b|c`: one of `choices`.
    const std::string& choice(const std::string& name, const std::string& fallback,
                              const std::vector<std::string>& choices, const std::string& help);
    /// The bare flag `--name`: true when given.
    const bool& flag(const std::string& name, const std::string& help);
    /// `--assets DIR`, which every program has: the folder of meshes/, textures/ and scenes/
    /// (asset_root()'s override; empty when not given).
    const std::string& assets();
    /// `--help` states the default of the declared option `name` as `words` rather than its
    /// fallback: for a default that is not a value of the option ("the scene's").
    void describe_default(const std::string& name, const std::string& words);

    /// Reads the words into the declared options; throws motor::Error on a bad word. With
    /// `--help` or `-h` among them, prints help() to stdout and throws HelpShown instead.
    void parse();
    /// True when `--name` was among the words (after parse()).
    bool given(const std::string& name) const;
    /// The text `--help` prints: the about line, the usage, every option with its value's
    /// name, help, range or choices and default.
    std::string help() const;

    /// What parse() throws after printing the help: run_program() ends with status 0.
    struct HelpShown {};

private:
    struct Declared;
    using Value = std::variant<std::string, int, float, std::pair<int, int>, bool>;
    Declared& declare(const std::string& name, const std::string& value_name, std::string help);
    template <class T>
    const T& store(Declared& declared, T fallback, std::function<T(const std::string&)> read);

    std::string program_;
    std::vector<std::string> words_;
    std::unique_ptr<CLI::App> app_;
    std::deque<Declared> declared_;  // a deque: parse() writes through references handed out
    std::deque<Value> values_;
};

/// `message` made fit for one line of a terminal: control bytes (a newline, a tab, an
/// escape) and bytes that are not UTF-8 become `\xNN`; valid UTF-8 is kept.
std::string one_line(const std::string& message);

/// Runs a program's body with its Options and is main()'s error boundary: a motor::Error
/// (bad input, a bad option) or any other exception is printed as one line
/// `program: error: ...` on stderr and gives exit status 1; success, and `--help`, give 0.
int run_program(const char* program, const char* about, int argc, char** argv,
                const std::function<void(Options&)>& body);

}  // namespace motor
