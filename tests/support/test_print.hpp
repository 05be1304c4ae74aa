#pragma once
/// \file test_print.hpp
/// \brief The values the suites compare, printed as a student reads them: GLM vectors and
/// matrices as numbers (`vec3(0.25, NaN, 1)`, not "12-byte object <00-00 C0-FF ...>"),
/// colours as their channels, the course's enums by name.
///
/// GoogleTest prints a value through a PrintTo() or an `operator<<` it finds by
/// argument-dependent lookup, and falls back to the raw bytes; so the GLM ones live in
/// namespace glm (an `operator<<`, so that a test can stream a vector into its message too)
/// and the course's in namespace motor (PrintTo: GoogleTest's alone). test_support.hpp
/// includes this header, so every graded suite has them. A float prints with the fewest
/// digits that read back as the same float, so that two values an EXPECT_EQ calls unequal
/// never print alike.

#include <cmath>
#include <cstdlib>
#include <cxxabi.h>
#include <limits>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>

#include <glm/glm.hpp>

#include "motor/enum_names.hpp"
#include "motor/image.hpp"

namespace motor::test {

/// The shortest decimal text of `value` that reads back as `value` ("NaN", "inf", "-inf"
/// for the values that are not numbers); integers as integers, bools as true/false.
template <typename T>
std::string number_text(T value) {
    if constexpr (std::is_same_v<T, bool>) {
        return value ? "true" : "false";
    } else if constexpr (std::is_integral_v<T>) {
        return std::to_string(+value);  // + so that an 8-bit component prints as a number
    } else {
        if (std::isnan(value)) return "NaN";
        if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
        std::string text;
        for (int digits = 6; digits <= std::numeric_limits<T>::max_digits10; ++digits) {
            std::ostringstream out;
            out.precision(digits);
            out << value;
            text = out.str();
            std::istringstream back(text);
            long double read = 0;
            back >> read;
            if (static_cast<T>(read) == value) break;
        }
        return text;
    }
}

/// GLM's prefix of a vector or matrix of `T`: "" for float, "d" double, "i" int, "u"
/// unsigned, "b" bool; other component types name themselves by size, e.g. "u8".
template <typename T>
std::string glm_prefix() {
    if constexpr (std::is_same_v<T, float>) return "";
    else if constexpr (std::is_same_v<T, double>) return "d";
    else if constexpr (std::is_same_v<T, bool>) return "b";
    else if constexpr (std::is_same_v<T, int>) return "i";
    else if constexpr (std::is_same_v<T, unsigned>) return "u";
    // Appended, not a chain of operator+ (on which GCC 12 warns falsely, -Wrestrict).
    std::string prefix = std::is_integral_v<T> ? (std::is_signed_v<T> ? "i" : "u") : "f";
    return prefix.append(std::to_string(8 * sizeof(T)));
}

/// "(x, y, z)": the components of `v`, without the type's name.
template <glm::length_t L, typename T, glm::qualifier Q>
std::string components_text(const glm::vec<L, T, Q>& v) {
    std::string text = "(";
    for (glm::length_t i = 0; i < L; ++i) text += (i ? ", " : "") + number_text(v[i]);
    return text + ")";
}

/// The C++ name of type T ("motor::TriangleFate").
template <typename T>
std::string type_name() {
    int status = 0;
    const std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(typeid(T).name(), nullptr, nullptr, &status),
                                                    std::free);
    return status == 0 && name ? name.get() : typeid(T).name();
}

}  // namespace motor::test

namespace motor {

/// A colour as its three channels: `Rgb8(255, 0, 7)`.
inline void PrintTo(const Rgb8& c, std::ostream* out) {
    *out << "Rgb8(" << int(c.r) << ", " << int(c.g) << ", " << int(c.b) << ")";
}

/// An enumerator of the course by the name scene files and options give it (enum_names.hpp),
/// else by its type and number: `gouraud`, `motor::TriangleFate 3`.
template <typename E>
    requires std::is_enum_v<E>
void PrintTo(const E& value, std::ostream* out) {
    if constexpr (requires { EnumNames<E>::table; }) {
        *out << enum_name(value);
    } else {
        *out << test::type_name<E>() << " " << static_cast<long long>(value);
    }
}

}  // namespace motor

namespace glm {

/// A vector as its type and numbers: `vec3(0.25, NaN, 1)`, `ivec2(3, -1)`, `dvec4(...)`.
template <length_t L, typename T, qualifier Q>
std::ostream& operator<<(std::ostream& out, const vec<L, T, Q>& v) {
    return out << motor::test::glm_prefix<T>() << "vec" << L << motor::test::components_text(v);
}

/// A matrix as its type and its columns (GLM is column-major, m[column][row]):
/// `mat3(columns (1, 0, 0), (0, 1, 0), (0, 0, 1))`.
template <length_t C, length_t R, typename T, qualifier Q>
std::ostream& operator<<(std::ostream& out, const mat<C, R, T, Q>& m) {
    out << motor::test::glm_prefix<T>() << "mat" << C;
    if (C != R) out << "x" << R;
    out << "(columns ";
    for (length_t c = 0; c < C; ++c) out << (c ? ", " : "") << motor::test::components_text(m[c]);
    return out << ")";
}

}  // namespace glm
