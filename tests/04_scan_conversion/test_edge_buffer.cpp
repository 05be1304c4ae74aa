// Chapter 04: the edge buffer itself (hand-computed rows, direct against incremental
// stepping) and the inputs that must produce nothing or must not break it.

#include <limits>
#include <tuple>

#include "test_support.hpp"

#include "raster_helpers.hpp"

using namespace motor;
using namespace ch04;

namespace {

EdgeBuffer buffer_of(const std::vector<glm::vec2>& polygon, int height, EdgeStepping stepping = EdgeStepping::direct,
                     int bits = 8) {
    EdgeBuffer b;
    build_edge_buffer(polygon, height, stepping, bits, b);
    return b;
}

}  // namespace

// T = (6.25, 1.5), L = (2.25, 9.5), R = (10.25, 5.5), counter-clockwise on the screen:
// T→L goes down, so it is the left side; L→R and R→T go up, the right side.
// Rows: ceil(1.5 − ½) = 1 … ceil(9.5 − ½) − 1 = 8. By hand, on row y (centre y + ½):
//   left  T→L, slope −4/8:  x = 6.25 − 0.5·(y + ½ − 1.5)         → 6.25 5.75 … 2.75
//   right R→T, slope  4/4:  x = 6.25 + (y + ½ − 1.5), rows 1..4  → 6.25 7.25 8.25 9.25
//   right L→R, slope −8/4:  x = 10.25 − 2·(y + ½ − 5.5), rows 5..8 → 10.25 8.25 6.25 4.25
// and the pixels ceil(x − ½) of each.
TEST(EdgeBuffer, KnownTriangleMatchesHandComputedRows) {
    test::points(5);
    const std::vector<glm::vec2> ccw{{6.25f, 1.5f}, {2.25f, 9.5f}, {10.25f, 5.5f}};
    const std::vector<float> left{6.25f, 5.75f, 5.25f, 4.75f, 4.25f, 3.75f, 3.25f, 2.75f};
    const std::vector<float> right{6.25f, 7.25f, 8.25f, 9.25f, 10.25f, 8.25f, 6.25f, 4.25f};
    const std::vector<int> pixel_left{6, 6, 5, 5, 4, 4, 3, 3};
    const std::vector<int> pixel_right{6, 7, 8, 9, 10, 8, 6, 4};
    for (EdgeStepping stepping : {EdgeStepping::direct, EdgeStepping::incremental}) {
        // The same buffer whichever corner comes first and whichever way round.
        for (const auto& polygon : {ccw, std::vector<glm::vec2>{ccw[1], ccw[2], ccw[0]},
                                    std::vector<glm::vec2>{ccw[0], ccw[2], ccw[1]}}) {
            const EdgeBuffer b = buffer_of(polygon, 20, stepping);
            const std::string which = std::string(stepping == EdgeStepping::direct ? "direct" : "incremental") +
                                      " stepping, corners (" + test::fixed(polygon[0]) + ", " +
                                      test::fixed(polygon[1]) + ", " + test::fixed(polygon[2]) + "): ";
            EXPECT_EQ(b.y_begin, 1) << which << "the first row is " << b.y_begin
                                    << ", expected 1 = ceil(1.5 - 1/2): the first row whose centre y + 1/2 is at "
                                       "or below the top corner";
            EXPECT_EQ(b.y_end, 9) << which << "the rows end before " << b.y_end
                                  << ", expected 9 = ceil(9.5 - 1/2): the last row is the last centre above the "
                                     "bottom corner";
            EXPECT_EQ(b.x_left, left) << which << "x_left " << test::first_difference(b.x_left, left, "row", 1)
                                      << ": x_left is where the left edge T->L crosses the row's centre line y + 1/2";
            EXPECT_EQ(b.x_right, right) << which << "x_right " << test::first_difference(b.x_right, right, "row", 1)
                                        << ": the right side is R->T on rows 1..4, then L->R";
            EXPECT_EQ(b.pixel_left, pixel_left)
                << which << "pixel_left " << test::first_difference(b.pixel_left, pixel_left, "row", 1)
                << ": the first pixel is ceil(x_left - 1/2), the first centre at or right of the edge";
            EXPECT_EQ(b.pixel_right, pixel_right)
                << which << "pixel_right " << test::first_difference(b.pixel_right, pixel_right, "row", 1)
                << ": the span ends before ceil(x_right - 1/2), the first centre at or right of the right edge";
        }
    }
    // Row 1 holds only the top corner: an empty span. Clipped to a width of 7, row 4 is 5..6.
    const EdgeBuffer b = buffer_of(ccw, 20);
    EXPECT_EQ(row_span(b, 1, 7).x_begin, row_span(b, 1, 7).x_end)
        << "row 1 holds only the top corner (6.25, 1.5): its span should be empty, row_span gives "
        << row_span(b, 1, 7).x_begin << ".." << row_span(b, 1, 7).x_end;
    EXPECT_EQ(row_span(b, 4, 7).x_begin, 5) << "row 4 (pixels 5..9) clipped to a width of 7 starts at "
                                            << row_span(b, 4, 7).x_begin << ", expected pixel 5";
    EXPECT_EQ(row_span(b, 4, 7).x_end, 7) << "row 4 (pixels 5..9) clipped to a width of 7 ends before "
                                          << row_span(b, 4, 7).x_end << ", expected 7 (the device's width)";
    // Clipped to 5 rows: rows 1..4 only, the same values.
    const EdgeBuffer top = buffer_of(ccw, 5);
    EXPECT_EQ(top.y_end, 5) << "on a device 5 rows high the rows end before " << top.y_end
                            << ", expected 5: y_end is clamped to the height";
    EXPECT_EQ(top.x_right, std::vector<float>(right.begin(), right.begin() + 4))
        << "clipped to 5 rows, x_right "
        << test::first_difference(top.x_right, std::vector<float>(right.begin(), right.begin() + 4), "row", 1)
        << ": clipping the rows must not change the values of the rows kept";
}

// Crossings exactly on pixel centres. T = (3.5, 0.5), L = (0.5, 6.5), R = (9.5, 6.5):
// left x = 3.5 − y/2 = 3.5, 3, 2.5, 2, 1.5, 1 and right x = 3.5 + y on rows 0..5. A centre on
// the left edge is in (x = 3.5 → pixel 3 starts the row), one on the right edge is out
// (x = 3.5 ends the row before pixel 3), the top corner on a centre covers nothing and the
// horizontal bottom edge at 6.5 ends the rows at 5.
TEST(EdgeBuffer, CentresOnEdgesFollowTheTopLeftRule) {
    test::points(4);
    const EdgeBuffer b = buffer_of({{3.5f, 0.5f}, {0.5f, 6.5f}, {9.5f, 6.5f}}, 20);
    const std::vector<float> left{3.5f, 3.0f, 2.5f, 2.0f, 1.5f, 1.0f}, right{3.5f, 4.5f, 5.5f, 6.5f, 7.5f, 8.5f};
    const std::vector<int> pixel_left{3, 3, 2, 2, 1, 1}, pixel_right{3, 4, 5, 6, 7, 8};
    EXPECT_EQ(b.y_begin, 0) << "the top corner (3.5, 0.5) is on row 0's centre line: the rows start at "
                            << b.y_begin << ", expected 0 = ceil(0.5 - 1/2)";
    EXPECT_EQ(b.y_end, 6) << "the bottom edge y = 6.5 is on row 6's centre line, which is out: the rows end before "
                          << b.y_end << ", expected 6 = ceil(6.5 - 1/2)";
    EXPECT_EQ(b.x_left, left) << "x_left " << test::first_difference(b.x_left, left, "row", b.y_begin)
                              << ": the left edge is x = 3.5 - y/2 at the centre y + 1/2";
    EXPECT_EQ(b.x_right, right) << "x_right " << test::first_difference(b.x_right, right, "row", b.y_begin)
                                << ": the right edge is x = 3.5 + y at the centre y + 1/2";
    EXPECT_EQ(b.pixel_left, pixel_left)
        << "pixel_left " << test::first_difference(b.pixel_left, pixel_left, "row", b.y_begin)
        << ": a centre exactly on a left edge is in, so x_left = 3.5 starts the row at pixel 3 = ceil(3.5 - 1/2)";
    EXPECT_EQ(b.pixel_right, pixel_right)
        << "pixel_right " << test::first_difference(b.pixel_right, pixel_right, "row", b.y_begin)
        << ": a centre exactly on a right edge is out, so x_right = 3.5 ends the row before pixel 3";
}

// Why the pixel bounds are integers and not ceil(float x − ½). The left edge from
// (300.5, 0.5) to (0.5 + 1/256, 300.5) crosses row 1's centre line at
// x = 300.5 − (300 − 1/256)/300 = 299.5 + 1/76800 ≈ 299.5 + 1.3e-5: just right of pixel
// 299's centre, so pixel 299 is outside and the row starts at pixel 300. The nearest float
// to that x is 299.5 itself (floats near 300 are 3.05e-5 apart), and ceil(299.5 − ½) = 299
// would take the pixel. The mirror case on a right edge, from (298.5, 0.5) to
// (598.5 + 1/256, 300.5): x = 299.5 + 1.3e-5 again, so pixel 299 is inside and the row
// ends after it (pixel_right = 300), where the float would end it before (299).
TEST(EdgeBuffer, CrossingsWithinFloatRoundingOfACentreAreExact) {
    test::points(3);
    const float tiny = 1.0f / 256.0f;
    const EdgeBuffer left = buffer_of({{300.5f, 0.5f}, {0.5f + tiny, 300.5f}, {399.5f, 300.5f}}, 400);
    ASSERT_EQ(left.y_begin, 0) << "the top corner (300.5, 0.5) is on row 0's centre line: the rows start at "
                               << left.y_begin << ", expected 0";
    EXPECT_EQ(left.x_left[1], 299.5f) << "row 1: x_left " << test::number_text(left.x_left[1])
                                      << ", expected 299.5 (the float nearest to 299.5 + 1/76800)";
    EXPECT_EQ(left.pixel_left[1], 300)
        << "row 1: the left edge crosses at 299.5 + 1.3e-5, just right of pixel 299's centre, so the row starts at "
           "pixel 300; it starts at "
        << left.pixel_left[1] << ": pixel_left must come from the exact grid values, not from ceil(float x - 1/2)";
    EXPECT_EQ(left.pixel_left[0], 300) << "row 0 holds the corner (300.5, 0.5) itself: pixel_left "
                                       << left.pixel_left[0] << ", expected 300";  // row 0
    const EdgeBuffer right = buffer_of({{298.5f, 0.5f}, {0.5f, 300.5f}, {598.5f + tiny, 300.5f}}, 400);
    EXPECT_EQ(right.x_right[1], 299.5f) << "row 1: x_right " << test::number_text(right.x_right[1])
                                        << ", expected 299.5 (the float nearest to 299.5 + 1/76800)";
    EXPECT_EQ(right.pixel_right[1], 300)
        << "row 1: the right edge crosses at 299.5 + 1.3e-5, just right of pixel 299's centre, so pixel 299 is in "
           "and the row ends before 300; it ends before "
        << right.pixel_right[1] << ": pixel_right must come from the exact grid values, not from the float x";
    // The pixels agree with the oracle of the same rule.
    const Tri t{glm::vec2(300.5f, 0.5f), glm::vec2(0.5f + tiny, 300.5f), glm::vec2(399.5f, 300.5f)};
    EXPECT_TRUE(covered_mask(t, 400, 400) == oracle(t).mask(400, 400))
        << "the pixels scan_triangle covers for (300.5, 0.5), (0.5 + 1/256, 300.5), (399.5, 300.5) differ from the "
           "top-left rule's, worked out exactly on the grid: a crossing within float rounding of a centre is decided "
           "wrongly somewhere";
}

// Direct against incremental stepping on 300 long random edges across a 400-row device.
// After n rows the incremental x carries n roundings of the addition (each ≤ ½ ulp of
// |x| ≤ X) and n times the rounding of the slope to float (≤ ½ ulp of |m|); the direct x
// is one rounding of the exact value. With u = 2⁻²⁴: |x_inc − x_dir| ≤ (n + 1)·u·X + n·u·|m|.
// Where the two give different pixels, the crossing must be within that bound of a centre.
TEST(EdgeBuffer, DirectAndIncrementalSteppingAgreeWithinBound) {
    test::points(3);
    std::mt19937 rng(4);
    const double u = std::ldexp(1.0, -24);
    double worst = 0;
    int checked_rows = 0;
    for (int i = 0; i < 300; ++i) {
        const std::vector<glm::vec2> t{
            {static_cast<float>(uniform(rng, -50, 450)), static_cast<float>(uniform(rng, -20, 30))},
            {static_cast<float>(uniform(rng, -50, 450)), static_cast<float>(uniform(rng, 380, 420))},
            {static_cast<float>(uniform(rng, -50, 450)), static_cast<float>(uniform(rng, -20, 420))}};
        const EdgeBuffer d = buffer_of(t, 400, EdgeStepping::direct);
        const EdgeBuffer n = buffer_of(t, 400, EdgeStepping::incremental);
        ASSERT_EQ(d.y_begin, n.y_begin) << "triangle " << i << ": the rows start at " << d.y_begin
                                        << " with direct stepping and at " << n.y_begin
                                        << " with incremental: the rows do not depend on the stepping";
        ASSERT_EQ(d.y_end, n.y_end) << "triangle " << i << ": the rows end before " << d.y_end
                                    << " with direct stepping and before " << n.y_end << " with incremental";
        double x_max = 0, slope_max = 0;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec2 a(t[k]), b(t[(k + 1) % 3]);
            x_max = std::max({x_max, std::abs(a.x), std::abs(b.x)});
            if (a.y != b.y) slope_max = std::max(slope_max, std::abs((b.x - a.x) / (b.y - a.y)));
        }
        for (int y = d.y_begin; y < d.y_end; ++y) {
            const int r = y - d.y_begin;
            const double rows = y + 1;  // rows stepped, at most, since an edge started
            const double bound = (rows + 1) * u * x_max + rows * u * slope_max;
            for (auto [xd, xn, pd, pn] : {std::tuple{d.x_left[r], n.x_left[r], d.pixel_left[r], n.pixel_left[r]},
                                          std::tuple{d.x_right[r], n.x_right[r], d.pixel_right[r], n.pixel_right[r]}}) {
                const double diff = std::abs(double(xd) - xn);
                worst = std::max(worst, diff);
                EXPECT_LE(diff, bound) << "triangle " << i << ", row " << y << ": incremental x "
                                       << test::number_text(xn) << " is " << diff << " px from the direct x "
                                       << test::number_text(xd) << ", more than float rounding allows after "
                                       << rows << " rows (" << bound
                                       << " px): does the step start at the edge's first row centre, with the "
                                          "slope dx/dy?";
                if (pd != pn) {
                    EXPECT_LE(std::abs(xd - 0.5 - std::round(xd - 0.5)), bound + u * x_max)
                        << "triangle " << i << ", row " << y << ": direct stepping gives pixel " << pd
                        << ", incremental " << pn << ", but the crossing x = " << test::number_text(xd)
                        << " is " << std::abs(xd - 0.5 - std::round(xd - 0.5))
                        << " px from a pixel centre, farther than rounding reaches (" << bound + u * x_max
                        << " px): the two steppings disagree by more than rounding";
                }
                ++checked_rows;
            }
        }
    }
    EXPECT_GT(checked_rows, 100000) << "only " << checked_rows
                                    << " row ends compared on 300 tall triangles, expected over 100000: do the "
                                       "buffers hold a row for each centre between the top and the bottom corner?";
    std::cout << "largest |x_incremental − x_direct| over 400 rows: " << worst << " px\n";
}

// Zero area (collinear corners, a repeated corner, a triangle that becomes collinear when
// snapped) and non-finite corners (NaN or ∞ in x, y, depth or 1/w) produce no fragment.
TEST(EdgeBuffer, DegenerateAndNonFiniteTrianglesProduceNothing) {
    test::points(4);
    const auto fragments = [](std::array<ScreenVertex, 3> v, RasterOptions options = {}) {
        EdgeBuffer edges;
        int n = 0;
        scan_triangle(v, unit_bary, Viewport{32, 32}, options, edges, [&](const Fragment&) { ++n; });
        return n;
    };
    const auto sv = [](float x, float y) { return ScreenVertex{x, y, 1.0f, 1.0f}; };
    const auto zero_area = [](const char* what, int n) {
        return std::string(what) + ": " + std::to_string(n) +
               " fragments, expected none: a triangle of zero area covers no pixel (its left and right sides "
               "coincide, every span is empty)";
    };
    const int diagonal = fragments({sv(1, 1), sv(10, 10), sv(20, 20)});
    EXPECT_EQ(diagonal, 0) << zero_area("corners (1, 1), (10, 10), (20, 20) on one diagonal", diagonal);
    const int vertical = fragments({sv(3.5f, 1), sv(3.5f, 9), sv(3.5f, 30)});
    EXPECT_EQ(vertical, 0) << zero_area("corners on the centre line x = 3.5", vertical);
    const int repeated = fragments({sv(3, 3), sv(3, 3), sv(25, 9)});
    EXPECT_EQ(repeated, 0) << zero_area("corner (3, 3) twice, then (25, 9)", repeated);
    const int point = fragments({sv(7, 7), sv(7, 7), sv(7, 7)});
    EXPECT_EQ(point, 0) << zero_area("all three corners at (7, 7)", point);
    const int snapped = fragments({sv(1, 1), sv(20, 20.0004f), sv(30, 30)});
    EXPECT_EQ(snapped, 0) << zero_area("(1, 1), (20, 20.0004), (30, 30), collinear once snapped to 1/256 px", snapped)
                          << "; the area is decided on the snapped corners";
    RasterOptions unsnapped;
    unsnapped.subpixel_bits = -1;
    EXPECT_GT(fragments({sv(1, 1), sv(20, 22.5f), sv(30, 30)}, unsnapped), 0)
        << "the control (1, 1), (20, 22.5), (30, 30) has area and covers no pixel: nothing at all is drawn?";

    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (float bad : {nan, inf, -inf}) {
        const std::string value = test::number_text(bad);
        const auto nonfinite = [&](const char* where, int n) {
            return "a corner with " + value + " in " + where + ": " + std::to_string(n) +
                   " fragments, expected none (a triangle with a corner that is not a number is dropped)";
        };
        const int in_x = fragments({sv(bad, 1), sv(30, 2), sv(5, 30)});
        EXPECT_EQ(in_x, 0) << nonfinite("x", in_x);
        const int in_y = fragments({sv(1, 1), sv(30, bad), sv(5, 30)});
        EXPECT_EQ(in_y, 0) << nonfinite("y", in_y);
        const int in_depth = fragments({sv(1, 1), sv(30, 2), ScreenVertex{5, 30, bad, 1}});
        EXPECT_EQ(in_depth, 0) << nonfinite("depth", in_depth);
        const int in_w = fragments({sv(1, 1), sv(30, 2), ScreenVertex{5, 30, 1, bad}});
        EXPECT_EQ(in_w, 0) << nonfinite("1/w", in_w);
        EdgeBuffer b;
        build_edge_buffer(std::vector<glm::vec2>{{1, 1}, {30, bad}, {5, 30}}, 32, EdgeStepping::direct, 8, b);
        EXPECT_EQ(b.y_begin, b.y_end) << "build_edge_buffer on (1, 1), (30, " << value << "), (5, 30) gives rows "
                                      << b.y_begin << ".." << b.y_end << ", expected none (y_begin = y_end)";
        // Through the whole path: a NaN clip-space corner is dropped before projection.
        int n = 0;
        draw_triangle({glm::vec4(0, 0, 0, 1), glm::vec4(bad, 0, 0, 1), glm::vec4(0, 1, 0, 1)},
                      ProjectionKind::perspective, Viewport{32, 32}, RasterOptions{}, b,
                      [&](const Fragment&) { ++n; });
        EXPECT_EQ(n, 0) << "draw_triangle with the clip-space corner (" << value << ", 0, 0, 1): " << n
                        << " fragments, expected none";
    }
    EXPECT_GT(fragments({sv(1, 1), sv(30, 2), sv(5, 30)}), 0)
        << "the control (1, 1), (30, 2), (5, 30) covers no pixel: nothing at all is drawn?";
}

// Corners at ±1e30 (and 1e6, and at float's limit) neither hang nor crash, and every
// fragment lies on the device, at most once per triangle. A triangle of corners ±1e6 around
// the device covers all of it; the one at ±1e30 is far past any fixed-point range and goes
// through float arithmetic.
TEST(EdgeBuffer, HugeCoordinatesStayOnTheDevice) {
    test::points(2);
    const int w = 48, h = 40;
    const auto run = [&](const Tri& t) {
        std::vector<int> hits(w * h, 0);
        EXPECT_TRUE(add_hits(t, w, h, hits)) << "a fragment outside the device";
        int most = 0, total = 0;
        for (int n : hits) most = std::max(most, n), total += n;
        EXPECT_LE(most, 1) << "a pixel is hit " << most << " times by one triangle of corners "
                           << test::fixed(t[0]) << ", " << test::fixed(t[1]) << ", " << test::fixed(t[2])
                           << ", expected at most once";
        return total;
    };
    const int around = run({glm::vec2(-1e6f, -1e6f), glm::vec2(1e6f, -1e6f), glm::vec2(20.0f, 1e6f)});
    EXPECT_EQ(around, w * h) << "a triangle of corners at +-1e6 around the 48 x 40 device covers " << around
                             << " of its " << w * h << " pixels, expected all: clamp the rows and spans to the device";
    for (float big : {1e30f, 3e38f}) {
        run({glm::vec2(-big, -big), glm::vec2(big, -big), glm::vec2(0.0f, big)});
        run({glm::vec2(-big, 10.0f), glm::vec2(big, 12.0f), glm::vec2(20.0f, 30.0f)});
        run({glm::vec2(5.0f, 5.0f), glm::vec2(big, 6.0f), glm::vec2(6.0f, big)});
        run({glm::vec2(5.0f, 5.0f), glm::vec2(30.0f, 6.0f), glm::vec2(-big, big)});
    }
    // And from clip space, where the divide makes such numbers.
    EdgeBuffer edges;
    int outside = 0;
    draw_triangle({glm::vec4(-1e30f, -1e30f, 0, 1), glm::vec4(1e30f, -1e30f, 0, 1), glm::vec4(0, 1e30f, 0, 1e-30f)},
                  ProjectionKind::perspective, Viewport{w, h}, RasterOptions{}, edges, [&](const Fragment& f) {
                      outside += f.x < 0 || f.y < 0 || f.x >= w || f.y >= h;
                  });
    EXPECT_EQ(outside, 0) << outside << " fragments off the 48 x 40 device from a clip-space triangle with corners "
                          << "at +-1e30: the rows and spans must be clamped to the device";
}

// The exact walk multiplies grid coordinates: beyond 2^29 doubled grid units (about a
// million pixels at 8 sub-pixel bits) its 64-bit products overflow, so such an edge must
// take the float path. This triangle's left edge is the line x = −4e6, far past that range:
// the exact walk's numerator, the edge's distance times its height, is about −1.3e19, which
// wraps around to a large positive number (its first pixel would be near x = 1.9e6). Its corners are on the 1/256 grid, so snapping moves nothing, and
// no pixel centre is near its right edges: drawn with 8 sub-pixel bits it must cover
// exactly what it covers on the float path alone (subpixel_bits = −1).
TEST(EdgeBuffer, EdgesBeyondTheFixedPointRangeTakeTheFloatPath) {
    test::points(1);
    const int w = 48, h = 40;
    const Tri t{glm::vec2(-4e6f, -6e6f), glm::vec2(20.25f, 17.75f), glm::vec2(-4e6f, 6e6f)};
    motor::RasterOptions float_path;
    float_path.subpixel_bits = -1;
    const std::vector<char> drawn = covered_mask(t, w, h), expected = covered_mask(t, w, h, float_path);
    int covered = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            covered += expected[i];
            ASSERT_EQ(drawn[i], expected[i])
                << "pixel (" << x << ", " << y << ") is " << (drawn[i] ? "covered" : "missed") << " with 8 sub-pixel bits and "
                << (expected[i] ? "covered" : "missed") << " on the float path. The left edge is the line x = -4e6: "
                << "an edge that long overflows the 64-bit exact walk, and must take the float path";
        }
    EXPECT_GT(covered, 300) << "on the float path alone the triangle covers " << covered
                            << " pixels of 48 x 40, expected over 300 (the device's left part up to its corner "
                               "(20.25, 17.75))"
                            << (covered == 0 ? ": nothing is drawn at all" : "");
}
