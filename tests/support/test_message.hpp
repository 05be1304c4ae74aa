#pragma once
/// \file test_message.hpp
/// \brief The words of a failure: numbers at a fixed precision, the first row where two lists
/// differ, and "this test needs X, which is broken: see test Y".
///
/// Every graded assertion streams a message in the course's words (tools/check_messages.py
/// checks it; docs/grading.md, "Writing a graded test"): what was expected, what was seen, in the
/// chapter's units, and where it helps the likely mistake. These helpers build the parts that
/// recur; the sentence around them is the test's own:
///
///     EXPECT_EQ(b.x_left, left) << "x_left " << test::first_difference(b.x_left, left, "row", b.y_begin)
///                               << ": is the row's centre y + ½?";
///     ASSERT_TRUE(spans_ok) << test::needs("the spans of build_edge_buffer()",
///                                          "EdgeBuffer.KnownTriangleMatchesHandComputedRows");
///
/// Check a stage a test depends on first, with needs(), so that a broken earlier stage is
/// named instead of the test's own subject. test_support.hpp includes this header.

#include <cstddef>
#include <iomanip>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "test_print.hpp"

namespace motor::test {

/// `value` with `digits` decimals: fixed(6.5) is "6.50". For the numbers a student checks by
/// hand; test_print.hpp's number_text() is the one for "are these two floats the same".
inline std::string fixed(double value, int digits = 2) {
    std::ostringstream out;
    out << std::fixed << std::setprecision(digits) << value;
    return out.str();
}

/// A vector's components with `digits` decimals: "(0.25, 1.00, -3.50)".
template <glm::length_t L, typename T, glm::qualifier Q>
std::string fixed(const glm::vec<L, T, Q>& v, int digits = 2) {
    std::string text = "(";
    for (glm::length_t i = 0; i < L; ++i) text += (i ? ", " : "") + fixed(static_cast<double>(v[i]), digits);
    return text + ")";
}

/// One element as a message shows it: a number through number_text(), anything else through
/// GoogleTest's printer (test_print.hpp's vectors, colours, enums).
template <typename T>
std::string element_text(const T& value) {
    if constexpr (std::is_arithmetic_v<T>) return number_text(value);
    else return ::testing::PrintToString(value);
}

/// Where `seen` first differs from `expected`, in words: "row 3: 6.5, expected 6.25 (5 of 8
/// rows differ)", each index named `unit` and counted from `first` (e.g. the buffer's y_begin,
/// so that the row is the device row); or "8 rows, expected 6" when the lengths differ; ""
/// when they are equal.
template <typename T>
std::string first_difference(const std::vector<T>& seen, const std::vector<T>& expected,
                             const std::string& unit = "element", long long first = 0) {
    if (seen.size() != expected.size()) {
        std::string text = std::to_string(seen.size()) + " " + unit + "s, expected " + std::to_string(expected.size());
        if (seen.empty()) text += " (none at all)";
        return text;
    }
    std::size_t differ = 0, at = seen.size();
    for (std::size_t i = 0; i < seen.size(); ++i)
        if (!(seen[i] == expected[i])) {
            if (differ++ == 0) at = i;
        }
    if (differ == 0) return "";
    return unit + " " + std::to_string(first + static_cast<long long>(at)) + ": " + element_text(seen[at]) +
           ", expected " + element_text(expected[at]) + " (" + std::to_string(differ) + " of " +
           std::to_string(seen.size()) + " " + unit + "s differ)";
}

/// The message of a check that a test's own subject depends on: "this test needs <what>,
/// which is broken: see test <test> (fix that first; this test's subject was not checked)".
inline std::string needs(const std::string& what, const std::string& test) {
    return "this test needs " + what + ", which is broken: see test " + test +
           " (fix that first; this test's own subject was not checked)";
}

}  // namespace motor::test
