// Chapter 04's classic mistakes, one named test each. Each test holds the student's scan
// converter or depth buffer to an independent answer (hand-computed pixels, a ray cast in
// double). The mistakes themselves are tests/mutants/chapter-04.toml: `make mutants` makes
// each in the solution and checks that these tests fail.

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
    ASSERT_TRUE(ch04::add_hits(lower, n, n, hits))
        << "the lower triangle (0, 0), (8, 8), (0, 8) put a fragment outside the 8 x 8 device: spans must stay "
           "within 0..width - 1 and rows within 0..height - 1";
    ASSERT_TRUE(ch04::add_hits(upper, n, n, hits))
        << "the upper triangle (0, 0), (8, 0), (8, 8) put a fragment outside the 8 x 8 device: spans must stay "
           "within 0..width - 1 and rows within 0..height - 1";
    EXPECT_TRUE(each_pixel_once(hits, n, n))
        << "with the top-left rule, a centre on the shared diagonal belongs to exactly one of the two triangles";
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
    EXPECT_TRUE(accepts_any_surface(fb)) << "clear() must set every depth to -infinity, the farthest key of all";
    fb.color.assign(fb.color.size(), glm::vec3(0.3f));
    fb.clear(glm::vec3(0.25f, 0.5f, 1.0f));
    for (std::size_t i = 0; i < fb.color.size(); ++i)
        ASSERT_EQ(fb.color[i], glm::vec3(0.25f, 0.5f, 1.0f))
            << "pixel " << i << " keeps the last frame's colour after clear(background)";
}

// Larger key = nearer (the key is 1/z). Two fragments on one pixel, keys 0.5 (near) and
// 0.25 (far), offered in both orders straight to depth_test(), so no fill rule is involved:
// the near one must be accepted and stored both times, and the far one refused after it.
TEST(ClassicMistakes, DepthComparedTheWrongWay) {
    motor::test::points(4);
    for (const bool near_first : {true, false}) {
        motor::Framebuffer fb(1, 1);
        const float first = near_first ? 0.5f : 0.25f, second = near_first ? 0.25f : 0.5f;
        SCOPED_TRACE(near_first ? "near fragment (key 0.5) first, then the far one (0.25)"
                                : "far fragment (key 0.25) first, then the near one (0.5)");
        ASSERT_TRUE(fb.depth_test(0, 0, first)) << "a cleared pixel must accept any key";
        ASSERT_EQ(fb.depth[0], first) << "an accepted key must be stored";
        EXPECT_EQ(fb.depth_test(0, 0, second), !near_first)
            << "key " << second << " against a stored " << first << ": the larger key is the nearer surface";
        EXPECT_EQ(fb.depth[0], 0.5f) << "the pixel must end up holding the near key, 0.5";
    }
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
        if (keys.size() < 200)
            return ::testing::AssertionFailure()
                   << motor::test::needs("spans from build_edge_buffer() and walk_edge()",
                                         "EdgeBuffer.KnownTriangleMatchesHandComputedRows")
                   << ": the steep triangle covers only " << keys.size() << " pixels of 64 x 64, expected 200 or more";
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
    Keys drawn;
    motor::EdgeBuffer edges;
    motor::draw_triangle(clip, motor::ProjectionKind::perspective, vp, exact, edges,
                         [&](const motor::Fragment& f) { drawn[{f.x, f.y}] = f.depth; });
    EXPECT_TRUE(matches_ray_cast(drawn)) << "the key 1/z is affine on the screen: its plane through the three "
                                            "corners' keys, evaluated at the pixel centre, is exact";
}
