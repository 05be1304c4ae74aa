// The fast math of fast_math.hpp against double precision: the error bounds its header
// states, no NaN or infinity for any finite input, and the zero cases of the exact path; and
// whole frames of the fast renderer with FastOptions::math, within those bounds of the exact
// frame.

#include <bit>
#include <cmath>
#include <cstring>
#include <cstdint>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "motor/fast_math.hpp"
#include "motor/fast_render.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "motor/shading.hpp"
#include "test_support.hpp"

namespace {

using motor::approx_exp2;
using motor::approx_inverse_sqrt;
using motor::approx_log2;
using motor::approx_pow;

/// Every float in [lo, hi) visited with a stride of `step` units in the last place.
template <class F>
void for_floats(float lo, float hi, std::uint32_t step, F&& f) {
    for (std::uint32_t bits = std::bit_cast<std::uint32_t>(lo); bits < std::bit_cast<std::uint32_t>(hi); bits += step)
        f(std::bit_cast<float>(bits));
}

TEST(FastMath, InverseSqrtWithinItsStatedErrorOverEveryNormalFloat) {
    double worst = 0;
    for_floats(std::numeric_limits<float>::min(), std::numeric_limits<float>::max(), 997, [&](float x) {
        const double exact = 1.0 / std::sqrt(static_cast<double>(x));
        worst = std::max(worst, std::fabs(approx_inverse_sqrt(x) / exact - 1.0));
    });
    EXPECT_LT(worst, 1.8e-3);
    EXPECT_GT(worst, 1.0e-3);  // it is an approximation: one Newton step leaves ~1.75e-3
}

TEST(FastMath, Log2AndExp2WithinTheirPolynomialsError) {
    double worst_log = 0, worst_exp = 0;
    for_floats(1e-30f, 1.0f, 4099, [&](float x) {
        worst_log = std::max(worst_log, std::fabs(approx_log2(x) - std::log2(static_cast<double>(x))));
    });
    for (double step = -125.9; step <= 0.0; step += 0.0137) {
        const float y = static_cast<float>(step);  // the exact value is of the float the function gets
        const double exact = std::exp2(static_cast<double>(y));
        worst_exp = std::max(worst_exp, std::fabs(approx_exp2(y) / exact - 1.0));
    }
    EXPECT_LT(worst_log, 1.2e-4);
    EXPECT_LT(worst_exp, 4.0e-6);
}

// The fast renderer's highlight test (fast_render.cpp, highlight_may_matter()) skips a
// specular term only where approx_log2(cos) raised by 2^-11 is still below the bound it needs;
// that is safe only if approx_log2 is never more than that below log2. Its error depends on
// the mantissa alone (the exponent is taken exactly), so every mantissa of one octave is
// checked, and every subnormal, whose exponent field is 0.
TEST(FastMath, Log2NeverFallsBelowLog2ByMoreThanItsBoundOnAnyMantissa) {
    double worst_below = 0;
    std::uint32_t worst_bits = 0;
    for (std::uint32_t mantissa = 0; mantissa < (1u << 23); ++mantissa) {
        for (const std::uint32_t exponent : {0u, 127u}) {  // the subnormals, then [1, 2)
            const std::uint32_t bits = (exponent << 23) | mantissa;
            if (bits == 0) continue;
            const float x = std::bit_cast<float>(bits);
            const double below = std::log2(static_cast<double>(x)) - approx_log2(x);
            if (below > worst_below) worst_below = below, worst_bits = bits;
        }
    }
    EXPECT_LT(worst_below, 1.2e-4) << "approx_log2 falls " << worst_below << " below log2 at the float with bits 0x"
                                   << std::hex << worst_bits << "; the fast renderer's highlight test allows 2^-11";
}

TEST(FastMath, PowErrorOfTheHighlightStaysNearOneLevelForBothMaterials) {
    // The highlight is ks·x^ρ with ks ≤ 0.78: its error in levels of 255.
    for (const float shininess : {32.0f, 89.6f}) {
        double worst = 0;
        for (double x = 1e-4; x <= 1.0; x += 1e-5) {
            const double exact = std::pow(x, static_cast<double>(shininess));
            worst = std::max(worst, std::fabs(approx_pow(static_cast<float>(x), shininess) - exact));
        }
        EXPECT_LT(0.78 * worst * 255.0, 1.5) << "shininess " << shininess;
    }
}

TEST(FastMath, EdgesGiveZeroOrOneNeverNaN) {
    EXPECT_EQ(approx_exp2(-126.5f), 0.0f);  // below the normal floats
    EXPECT_EQ(approx_exp2(-1e30f), 0.0f);
    EXPECT_EQ(approx_exp2(std::numeric_limits<float>::quiet_NaN()), 0.0f);
    EXPECT_NEAR(approx_pow(1.0f, 89.6f), 1.0f, 1e-5f);
    EXPECT_NEAR(approx_pow(1.001f, 89.6f), 1.0f, 1e-5f);  // a cosine rounded past 1: clamped
    EXPECT_EQ(approx_pow(1e-30f, 89.6f), 0.0f);
    EXPECT_EQ(motor::FastMath::normalize(glm::vec3(0.0f)), glm::vec3(0.0f));
    EXPECT_EQ(motor::FastMath::normalize(glm::vec3(std::numeric_limits<float>::infinity(), 0, 0)), glm::vec3(0.0f));
}

TEST(FastMath, FastShadingStaysFiniteAndCloseOnRandomPoints) {
    std::mt19937 rng(7);
    const auto uniform = [&](float lo, float hi) { return lo + (hi - lo) * static_cast<float>(rng()) / 4294967296.0f; };
    const motor::Material m = motor::report_material(2);
    const std::vector<motor::LightInCamera> lights = {{{2, 2, 2}, {1, 1, 1}}, {{-2, 0, 1}, {0, 0, 1}}};
    double worst_pow = 0, worst_all = 0;
    for (int i = 0; i < 20000; ++i) {
        const glm::vec3 p(uniform(-1, 1), uniform(-1, 1), uniform(-4, -2));
        const glm::vec3 n = motor::safe_normalize(glm::vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)));
        const auto shade = [&]<class Math>(Math) {
            return motor::illumination<Math>(m, glm::vec3(1), p, n, glm::vec3(1), lights, motor::SpecularModel::phong);
        };
        const glm::vec3 exact = shade(motor::StandardMath{});
        const glm::vec3 fast_pow = shade(motor::FastPowMath{}), fast = shade(motor::FastMath{});
        for (int c = 0; c < 3; ++c) {
            ASSERT_TRUE(std::isfinite(fast[c]) && std::isfinite(fast_pow[c]));
            worst_pow = std::max(worst_pow, static_cast<double>(std::fabs(fast_pow[c] - exact[c])));
            worst_all = std::max(worst_all, static_cast<double>(std::fabs(fast[c] - exact[c])));
        }
    }
    EXPECT_LT(worst_pow * 255.0, 1.5);
    // The normalisations' error, raised to the power 89.6, is what costs whole levels.
    EXPECT_GT(worst_all, worst_pow);
    EXPECT_LT(worst_all * 255.0, 128.0);
}

/// The largest difference of two frames' colour channels, in levels of 255; and whether
/// their depths agree bit for bit (fast math changes the colours only).
struct FrameDifference {
    double levels = 0;
    bool same_depth = true;
};

FrameDifference frame_difference(const motor::Framebuffer& a, const motor::Framebuffer& b) {
    FrameDifference d;
    for (std::size_t i = 0; i < a.color.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
            EXPECT_TRUE(std::isfinite(a.color[i][c]));
            d.levels = std::max(d.levels, static_cast<double>(std::fabs(a.color[i][c] - b.color[i][c])) * 255.0);
        }
        d.same_depth = d.same_depth && std::bit_cast<std::uint32_t>(a.depth[i]) == std::bit_cast<std::uint32_t>(b.depth[i]);
    }
    return d;
}

TEST(FastMath, FastRendererFramesStayWithinTheModelsBounds) {
    // The benchmark scene (material 2, the white and the blue light) in Phong shading: the
    // fast renderer with each MathMode against its exact frame, held to the bounds the
    // random points above hold illumination<FastPowMath>() and illumination<FastMath>() to.
    // Clamping to [0, 1] only shrinks a difference.
    const motor::Scene scene = motor::load_scene(motor::test::asset("scenes/bench.json"));
    const motor::FastScene prepared = motor::prepare_fast(scene);
    const motor::RenderOptions options = motor::render_options(scene);
    const auto frame = [&](motor::MathMode math, bool specialise) {
        motor::Framebuffer target(200, 200);
        motor::FastOptions fast;
        fast.math = math;
        fast.specialise = specialise;
        motor::render_fast(prepared, 0, options, target, fast);
        return target;
    };
    const motor::Framebuffer exact = frame(motor::MathMode::exact, true);
    const FrameDifference pow_only = frame_difference(frame(motor::MathMode::fast_pow, true), exact);
    const FrameDifference all = frame_difference(frame(motor::MathMode::fast, true), exact);
    EXPECT_TRUE(pow_only.same_depth);
    EXPECT_TRUE(all.same_depth);
    EXPECT_GT(pow_only.levels, 0.0);  // the approximation is used at all
    EXPECT_LT(pow_only.levels, 1.5);
    EXPECT_GT(all.levels, pow_only.levels);
    EXPECT_LT(all.levels, 128.0);
    // The vector loop with approx_pow() leaves no highlight out, so it is the per-pixel
    // illumination<FastPowMath>() bit for bit.
    const motor::Framebuffer vector = frame(motor::MathMode::fast_pow, true);
    const motor::Framebuffer per_pixel = frame(motor::MathMode::fast_pow, false);
    EXPECT_EQ(0, std::memcmp(vector.color.data(), per_pixel.color.data(), vector.color.size() * sizeof(glm::vec3)));
}

TEST(FastMath, FlatAndGouraudLightWithTheFastMathToo) {
    const motor::Scene scene = motor::load_scene(motor::test::asset("scenes/bench.json"));
    const motor::FastScene prepared = motor::prepare_fast(scene);
    for (const motor::ShadingMode mode : {motor::ShadingMode::flat, motor::ShadingMode::gouraud}) {
        motor::RenderOptions options = motor::render_options(scene);
        options.shading = mode;
        motor::Framebuffer exact(160, 160), fast_pow(160, 160);
        motor::render_fast(prepared, 0, options, exact);
        motor::FastOptions fast;
        fast.math = motor::MathMode::fast_pow;
        motor::render_fast(prepared, 0, options, fast_pow, fast);
        const FrameDifference d = frame_difference(fast_pow, exact);
        EXPECT_GT(d.levels, 0.0) << "mode " << static_cast<int>(mode);
        EXPECT_LT(d.levels, 1.5) << "mode " << static_cast<int>(mode);
    }
}

}  // namespace
