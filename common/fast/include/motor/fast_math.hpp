#pragma once
/// \file fast_math.hpp
/// \brief Cheaper square roots and powers for the illumination model, and what they cost in
/// accuracy: the "fast math" variant that `make bench` measures against the exact one.
///
/// Per pixel, Phong shading normalises three or four vectors (the normal, o, l, and Blinn's h)
/// and raises a cosine to the shininess ρ. The exact path calls std::sqrt and std::pow. The
/// fast path here replaces
///   - 1/√x by the classic bit-level first guess (the float's exponent halved through its bit
///     pattern) and one Newton step: relative error below 1.8·10⁻³;
///   - x^ρ by 2^(ρ·log₂x) with degree-4 polynomials for log₂ on the mantissa and 2^f on the
///     fraction (Chebyshev-node fits made for Motor: max error 1.2·10⁻⁴ in log₂ and 3.5·10⁻⁶
///     relative in 2^f). The error of x^ρ grows with ρ: for material 2's ρ = 89.6 it is up to
///     ρ·ln2·1.2·10⁻⁴ ≈ 0.7 % of the highlight, about one level of 255 at its peak.
/// Both stay finite for every finite input and give 0 where the exact versions give 0 or
/// underflow; the bench reports the error they cause against the reference renderer.
/// The lesson of its two rows: the power forgives its approximation, the normalisations do
/// not. An error ε in the cosine becomes ρ·ε relative error in the highlight (×90 for
/// material 2), so 1/√x's 1.8·10⁻³ on the normal, l and o shows as whole levels at the
/// highlights, while approx_pow() on its own stays near one level.

#include <bit>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "motor/shading.hpp"

namespace motor {

/// How the illumination model takes square roots and powers: the `Math` of
/// illumination() (shading.hpp), chosen at run time.
enum class MathMode {
    exact,     ///< std::sqrt and std::pow (StandardMath)
    fast_pow,  ///< approx_pow() for the highlight, exact normalisation
    fast,      ///< approx_pow() and approx_inverse_sqrt() for every normalisation
};

/// 1/√x for a normal float x > 0: a first guess from the bit pattern, then one
/// Newton step y ← y·(1.5 − ½·x·y²). Relative error below 1.8·10⁻³.
inline float approx_inverse_sqrt(float x) {
    // Halving the exponent through the integer view of the bits is a piecewise-linear log₂;
    // the constant centres the guess's error over each octave.
    const float guess = std::bit_cast<float>(std::uint32_t{0x5f375a86} - (std::bit_cast<std::uint32_t>(x) >> 1));
    return guess * (1.5f - 0.5f * x * guess * guess);
}

/// log₂x for finite x > 0: the exponent from the bits, a polynomial on the mantissa m ∈ [1, 2).
inline float approx_log2(float x) {
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
    const float exponent = static_cast<float>(static_cast<int>(bits >> 23) - 127);
    const float t = std::bit_cast<float>((bits & 0x007fffffu) | 0x3f800000u) - 1.0f;  // m − 1 ∈ [0, 1)
    const float log2_m = 0.00011458f + t * (1.4368749f + t * (-0.67088268f + t * (0.31226948f + t * -0.07844068f)));
    return exponent + log2_m;
}

/// 2^y for y ≤ 0 (0 below 2⁻¹²⁶, where a normal float ends): the integer part into the
/// exponent bits, a polynomial for the fraction f ∈ [0, 1).
inline float approx_exp2(float y) {
    if (!(y > -126.0f)) return 0.0f;  // also catches NaN
    const float whole = std::floor(y);
    const float f = y - whole;
    const float two_f = 1.0000035f + f * (0.69297292f + f * (0.24160436f + f * (0.05174500f + f * 0.01367031f)));
    const float two_whole = std::bit_cast<float>(static_cast<std::uint32_t>(static_cast<int>(whole) + 127) << 23);
    return two_whole * two_f;
}

/// x^p for 0 < x ≤ 1 and p ≥ 0, the range the highlight uses: 2^(p·log₂x).
inline float approx_pow(float x, float p) {
    return approx_exp2(std::fmin(p * approx_log2(x), 0.0f));
}

/// The exact normalisation with approx_pow().
struct FastPowMath {
    /// safe_normalize(), as StandardMath.
    static glm::vec3 normalize(const glm::vec3& v) { return safe_normalize(v); }
    /// x^p for 0 < x ≤ 1, p ≥ 0.
    static float pow(float x, float p) { return approx_pow(x, p); }
};

/// The fast path's: approx_inverse_sqrt() and approx_pow(), with the same zero cases.
struct FastMath {
    /// `v` scaled to (nearly) unit length, (0,0,0) when its length is zero or not finite.
    static glm::vec3 normalize(const glm::vec3& v) {
        const float length_squared = glm::dot(v, v);
        if (!(length_squared > 0.0f) || !std::isfinite(length_squared)) return glm::vec3(0.0f);
        return v * approx_inverse_sqrt(length_squared);
    }
    /// x^p for 0 < x ≤ 1, p ≥ 0.
    static float pow(float x, float p) { return approx_pow(x, p); }
};

}  // namespace motor
