#pragma once
/// \file error.hpp
/// \brief The one exception type Motor throws for bad input.

#include <stdexcept>
#include <string>

namespace motor {

/// Bad input: a missing file, a malformed line, a value out of range.
/// what() is one line, "file:line: message" (the line is left out when unknown),
/// so a chapter program can print it to stderr as it is and exit non-zero.
class Error : public std::runtime_error {
public:
    /// An error about a whole file (or about no file at all, when `file` is empty).
    Error(const std::string& file, const std::string& message);
    /// An error about one line of a file (1-based).
    Error(const std::string& file, int line, const std::string& message);

    /// The file the error is about, or empty.
    const std::string& file() const { return file_; }
    /// The 1-based line the error is about, or 0 when unknown.
    int line() const { return line_; }

private:
    std::string file_;
    int line_ = 0;
};

/// Thrown by a stub of a starter copy (make starter): the student has not written this part
/// of chapter `chapter` yet. Not a motor::Error on purpose: a stub must not pass a test that
/// expects bad input to be refused. what() is one line naming the chapter, the file, the line
/// and the function to write.
class NotImplemented : public std::logic_error {
public:
    /// `chapter` is the two-digit chapter number, e.g. "04"; the defaults name the stub's
    /// place. (Compiler built-ins rather than std::source_location, which the Clang 14 of
    /// the fuzzing build cannot compile against GCC 12's library.)
    explicit NotImplemented(const std::string& chapter, const char* function = __builtin_FUNCTION(),
                            const char* file = __builtin_FILE(), int line = __builtin_LINE());

    /// The chapter whose solution is missing, e.g. "04".
    const std::string& chapter() const { return chapter_; }

private:
    std::string chapter_;
};

}  // namespace motor
