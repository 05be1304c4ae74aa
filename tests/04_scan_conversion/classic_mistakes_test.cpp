// Chapter 04's classic mistakes, one named test each. Each test holds the scan converter
// or the depth buffer to an independent answer (hand-computed pixels, a ray cast in double)
// and feeds the mistaken version into the same check, which must refuse it.

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include <glm/geometric.hpp>

#include "motor/framebuffer.hpp"
#include "motor/projection.hpp"
#include "motor/raster.hpp"
#include "raster_helpers.hpp"
#include "test_support.hpp"

namespace {

using ch04::Tri;

/// The check for a closed surface: every pixel of a w × h square is hit exactly once.
::testing::AssertionResult each_pixel_once(const std::vector<int>& hits, int w, int h) {
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int n = hits[static_cast<std::size_t>(y) * w + x];
            if (n != 1)
                return ::testing::AssertionFailure()
                       << "pixel (" << x << ", " << y << ") with centre (" << x + 0.5 << ", " << y + 0.5 << ") is hit "
                       << n << " times (" << (n == 0 ? "a gap" : "a double hit") << " on the shared diagonal)";
        }
    return ::testing::AssertionSuccess();
}

/// A mistaken fill: a centre is covered when it is inside or on every edge (inclusive) or
/// strictly inside every edge (exclusive); no top-left rule.
void naive_fill(const Tri& t, int w, int h, bool inclusive, std::vector<int>& hits) {
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            double e[3];
            for (int k = 0; k < 3; ++k) {
                const glm::dvec2 a(t[k]), b(t[(k + 1) % 3]);
                e[k] = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
            }
            const bool in_pos = inclusive ? (e[0] >= 0 && e[1] >= 0 && e[2] >= 0) : (e[0] > 0 && e[1] > 0 && e[2] > 0);
            const bool in_neg = inclusive ? (e[0] <= 0 && e[1] <= 0 && e[2] <= 0) : (e[0] < 0 && e[1] < 0 && e[2] < 0);
            if (in_pos || in_neg) ++hits[static_cast<std::size_t>(y) * w + x];
        }
}

}  // namespace

// Two triangles sharing the diagonal of an 8 × 8 square: the centres (i+½, i+½) lie exactly
// on the shared edge. The top-left rule gives each to one triangle; including both span
// ends double-hits them, excluding both leaves a crack.
TEST(ClassicMistakes, FillRuleGapsOrDoubleHitsOnSharedEdges) {
    motor::test::points(5);
    const int n = 8;
    const Tri lower{glm::vec2(0, 0), glm::vec2(8, 8), glm::vec2(0, 8)};
    const Tri upper{glm::vec2(0, 0), glm::vec2(8, 0), glm::vec2(8, 8)};
    std::vector<int> hits(n * n, 0);
    ASSERT_TRUE(ch04::add_hits(lower, n, n, hits));
    ASSERT_TRUE(ch04::add_hits(upper, n, n, hits));
    EXPECT_TRUE(each_pixel_once(hits, n, n));
    for (const bool inclusive : {true, false}) {
        std::vector<int> naive(n * n, 0);
        naive_fill(lower, n, n, inclusive, naive);
        naive_fill(upper, n, n, inclusive, naive);
        EXPECT_FALSE(each_pixel_once(naive, n, n)) << (inclusive ? "inclusive" : "exclusive") << " fill not caught";
    }
}

// "Nothing drawn" must be the farthest key of all, −∞ (larger = nearer): then any surface,
// however far, wins against the background. Cleared to 0, an orthographic key (−1 at the
// far plane) never wins; cleared to +∞ (the "less" convention's far), nothing ever draws.
TEST(ClassicMistakes, DepthBufferClearedToTheWrongValue) {
    motor::test::points(4);
    const auto accepts_any_surface = [](motor::Framebuffer& fb) -> ::testing::AssertionResult {
        for (const float key : {-1.0f, 0.0f, 0.01f, 10.0f})
            for (int y = 0; y < fb.height; ++y)
                for (int x = 0; x < fb.width; ++x) {
                    motor::Framebuffer copy = fb;
                    if (copy.covered(x, y))
                        return ::testing::AssertionFailure() << "pixel (" << x << ", " << y << ") counts as drawn after clear";
                    if (!copy.depth_test(x, y, key))
                        return ::testing::AssertionFailure() << "pixel (" << x << ", " << y << ") refuses depth key "
                                                             << key << " after clear (it holds " << fb.depth[fb.index(x, y)] << ")";
                }
        return ::testing::AssertionSuccess();
    };
    motor::Framebuffer fb(3, 2);
    std::fill(fb.depth.begin(), fb.depth.end(), 0.5f);  // something drawn before
    fb.clear();
    EXPECT_TRUE(accepts_any_surface(fb));
    for (const float wrong : {0.0f, std::numeric_limits<float>::infinity(), 1.0f}) {
        motor::Framebuffer mistaken(3, 2);
        std::fill(mistaken.depth.begin(), mistaken.depth.end(), wrong);
        EXPECT_FALSE(accepts_any_surface(mistaken)) << "cleared to " << wrong;
    }
}

// Larger key = nearer. Two squares over the same pixels, keys 0.5 (near) and 0.25 (far),
// drawn in both orders: the near one must win both times. The comparison the wrong way
// round keeps the far one whenever it comes second... or first.
TEST(ClassicMistakes, DepthComparedTheWrongWay) {
    motor::test::points(4);
    using DepthTest = std::function<bool(motor::Framebuffer&, int, int, float)>;
    const auto draw_both = [](bool near_first, const DepthTest& test) {
        motor::Framebuffer fb(4, 4);
        const auto square = [&](float key, glm::vec3 colour) {
            for (const Tri& t : {Tri{glm::vec2(0, 0), glm::vec2(4, 4), glm::vec2(0, 4)},
                                 Tri{glm::vec2(0, 0), glm::vec2(4, 0), glm::vec2(4, 4)}}) {
                std::array<motor::ScreenVertex, 3> v = ch04::screen(t);
                for (auto& c : v) c.depth = key;
                motor::EdgeBuffer edges;
                motor::scan_triangle(v, ch04::unit_bary, motor::Viewport{4, 4}, {}, edges, [&](const motor::Fragment& f) {
                    if (test(fb, f.x, f.y, f.depth)) fb.color[fb.index(f.x, f.y)] = colour;
                });
            }
        };
        if (near_first) {
            square(0.5f, {1, 0, 0});
            square(0.25f, {0, 0, 1});
        } else {
            square(0.25f, {0, 0, 1});
            square(0.5f, {1, 0, 0});
        }
        return fb;
    };
    const auto near_wins = [&](const DepthTest& test) -> ::testing::AssertionResult {
        for (const bool near_first : {true, false}) {
            const motor::Framebuffer fb = draw_both(near_first, test);
            for (std::size_t i = 0; i < fb.color.size(); ++i)
                if (fb.color[i] != glm::vec3(1, 0, 0))
                    return ::testing::AssertionFailure() << "pixel " << i << " shows the far square (key 0.25) "
                                                         << (near_first ? "drawn after" : "drawn before") << " the near one (0.5)";
        }
        return ::testing::AssertionSuccess();
    };
    EXPECT_TRUE(near_wins([](motor::Framebuffer& fb, int x, int y, float k) { return fb.depth_test(x, y, k); }));
    EXPECT_FALSE(near_wins([](motor::Framebuffer& fb, int x, int y, float k) {
        float& stored = fb.depth[fb.index(x, y)];
        if (stored == -std::numeric_limits<float>::infinity() || k < stored) {  // "less": the wrong way here
            stored = k;
            return true;
        }
        return false;
    }));
}

// The depth key 1/z is affine on the screen; z is not. A steep triangle seen in
// perspective: at every covered pixel centre the key must equal 1/−z of the surface point
// that the pixel's ray hits (a ray cast in double). Interpolating z linearly on the screen
// and then inverting it misses by several percent in the middle.
TEST(ClassicMistakes, OneOverZInterpolatedWrongly) {
    motor::test::points(4);
    const int size = 64;
    const motor::Viewport vp{size, size};
    const motor::Projection projection = motor::perspective_fov(60.0f, 1.0f, 0.1f, 100.0f);
    const glm::mat4 m = motor::projection_matrix(projection);
    const std::array<glm::vec3, 3> c{glm::vec3(-1, -1, -1.5f), glm::vec3(1, -1, -6), glm::vec3(0, 1, -3)};
    std::array<glm::vec4, 3> clip;
    for (int k = 0; k < 3; ++k) clip[k] = m * glm::vec4(c[k], 1.0f);

    // The ray cast: the pixel centre's ray d = (x_ndc/f, y_ndc/f, −1) meets the plane.
    const glm::dvec3 a(c[0]), n = glm::cross(glm::dvec3(c[1]) - a, glm::dvec3(c[2]) - a);
    const auto true_key = [&](int x, int y) {
        const double xn = (x + 0.5) / size * 2.0 - 1.0, yn = 1.0 - (y + 0.5) / size * 2.0;
        const glm::dvec3 d(xn / projection.focal, yn / projection.focal, -1.0);
        const double t = glm::dot(n, a) / glm::dot(n, d);  // the point is t·d, its −z is t
        return 1.0 / t;
    };
    using Keys = std::map<std::pair<int, int>, double>;
    const auto matches_ray_cast = [&](const Keys& keys) -> ::testing::AssertionResult {
        if (keys.size() < 200) return ::testing::AssertionFailure() << "only " << keys.size() << " pixels covered";
        for (const auto& [pixel, key] : keys) {
            const double want = true_key(pixel.first, pixel.second);
            if (std::abs(key - want) > 2e-5 * want)
                return ::testing::AssertionFailure() << "pixel (" << pixel.first << ", " << pixel.second << "): key "
                                                     << key << ", the ray cast says 1/z = " << want;
        }
        return ::testing::AssertionSuccess();
    };

    motor::RasterOptions exact;
    exact.subpixel_bits = -1;  // no snapping: the ray cast sees the same triangle
    Keys drawn, affine_z;
    motor::EdgeBuffer edges;
    std::array<motor::ScreenVertex, 3> s;
    for (int k = 0; k < 3; ++k) s[k] = motor::to_screen(clip[k], vp, motor::ProjectionKind::perspective);
    exact.interpolation = motor::Interpolation::affine;  // screen-space weights for the mistake
    motor::draw_triangle(clip, motor::ProjectionKind::perspective, vp, exact, edges, [&](const motor::Fragment& f) {
        drawn[{f.x, f.y}] = f.depth;
        // The mistake: z = −w interpolated with the screen's weights, then inverted.
        const double z = f.bary.x / s[0].inv_w + f.bary.y / s[1].inv_w + f.bary.z / s[2].inv_w;
        affine_z[{f.x, f.y}] = 1.0 / z;
    });
    EXPECT_TRUE(matches_ray_cast(drawn));
    EXPECT_FALSE(matches_ray_cast(affine_z));
}
