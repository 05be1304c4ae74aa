#pragma once
/// \file cli.hpp
/// \brief Command-line options for the chapter programs, and the error boundary of main().

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace motor {

/// The options of a chapter program: `--name value` pairs and bare `--flag`s.
/// Every option a program reads is declared by reading it; finish() then refuses the rest,
/// so a mistyped option is an error, not silently ignored.
class Args {
public:
    /// Splits `argv` into options; throws motor::Error for a word that is not an option or
    /// an option given twice.
    Args(int argc, char** argv);

    /// The value of `--name`, or `fallback` when absent.
    std::string text(const std::string& name, const std::string& fallback);
    /// The value of `--name` as an integer in [lo, hi]; throws motor::Error otherwise.
    int integer(const std::string& name, int fallback, int lo, int hi);
    /// The value of `--name` as a finite number; throws motor::Error otherwise.
    float number(const std::string& name, float fallback);
    /// `--name WxH` as two integers in [1, 16384], at most max_render_pixels in all.
    std::pair<int, int> size(const std::string& name, std::pair<int, int> fallback);
    /// `--name on|off`.
    bool on_off(const std::string& name, bool fallback);
    /// One of `choices` for `--name`, or `fallback`.
    std::string choice(const std::string& name, const std::string& fallback,
                       const std::vector<std::string>& choices);
    /// True when the bare flag `--name` was given.
    bool flag(const std::string& name);
    /// True when `--name` was given at all.
    bool has(const std::string& name) const;

    /// Throws motor::Error naming the first option nobody read.
    void finish() const;

private:
    std::map<std::string, std::string> values_;
    std::map<std::string, bool> read_;
};

/// `message` made fit for one line of a terminal: control bytes (a newline, a tab, an
/// escape) and bytes that are not UTF-8 become `\xNN`; valid UTF-8 is kept.
std::string one_line(const std::string& message);

/// Runs a chapter program's body and is main()'s error boundary: a motor::Error (bad
/// input) or any other exception is printed as one line `program: error: ...` on stderr
/// and gives exit status 1; success gives 0.
int run_program(const char* program, int argc, char** argv,
                const std::function<void(Args&)>& body);

}  // namespace motor
