// Chapter 04: the fill rule. Exact pixel sets for hand-made cases, watertight fans and
// sliding edges, the report's truncating buffer as the classic mistake, and a brute-force
// oracle of the top-left rule on random triangles.

#include <algorithm>
#include <numbers>

#include "test_support.hpp"

#include "../../chapters/04_scan_conversion/report_buffer.hpp"
#include "raster_helpers.hpp"

using namespace motor;
using namespace ch04;

namespace {

std::set<Pixel> rect_pixels(int x0, int y0, int x1, int y1) {  // [x0, x1) × [y0, y1)
    std::set<Pixel> s;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) s.insert({x, y});
    return s;
}

std::set<Pixel> set_union(const std::set<Pixel>& a, const std::set<Pixel>& b) {
    std::set<Pixel> u = a;
    u.insert(b.begin(), b.end());
    return u;
}

/// Pixels hit more than once, and the set of pixels hit at all, for a list of triangles.
struct Counts {
    std::vector<int> hits;
    bool inside = true;
    int max_hits() const { return hits.empty() ? 0 : *std::max_element(hits.begin(), hits.end()); }
};

Counts count(const std::vector<Tri>& tris, int w, int h, const RasterOptions& options = {}) {
    Counts c{std::vector<int>(static_cast<std::size_t>(w) * h, 0)};
    for (const Tri& t : tris) c.inside = add_hits(t, w, h, c.hits, options) && c.inside;
    return c;
}

std::set<Pixel> hit_set(const Counts& c, int w) {
    std::set<Pixel> s;
    for (std::size_t i = 0; i < c.hits.size(); ++i)
        if (c.hits[i] > 0) s.insert({static_cast<int>(i % w), static_cast<int>(i / w)});
    return s;
}

}  // namespace

// The square (0,0)–(5,5) as two triangles: pixel centres (i+½, j+½) inside are exactly
// the 25 pixels (0..4)². The 5 centres (i+½, i+½) lie on the diagonal (0,0)–(5,5). For the
// upper-right triangle (0,0),(5,0),(5,5) the diagonal is its LEFT edge (the triangle lies to
// its right), so it takes them: 10 + 5 = 15 pixels {x ≥ y}; the lower-left one, whose RIGHT
// edge it is, gets the 10 pixels {x < y}. Over the other diagonal (5,0)–(0,5), the centres
// with x + y = 4 are on the right edge of the upper-left triangle and the left edge of the
// lower-right one, which gets them.
TEST(FillRule, SquareSplitOnEitherDiagonal) {
    test::points(4);
    const Tri upper_right{glm::vec2(0, 0), glm::vec2(5, 0), glm::vec2(5, 5)};
    const Tri lower_left{glm::vec2(0, 0), glm::vec2(5, 5), glm::vec2(0, 5)};
    std::set<Pixel> x_ge_y, x_lt_y, sum_le_3, sum_ge_4;
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 5; ++x) {
            (x >= y ? x_ge_y : x_lt_y).insert({x, y});
            (x + y <= 3 ? sum_le_3 : sum_ge_4).insert({x, y});
        }
    ASSERT_EQ(x_ge_y.size(), 15u) << "the test's set {x >= y} has " << x_ge_y.size() << " pixels, expected 15";
    ASSERT_EQ(sum_ge_4.size(), 15u) << "the test's set {x + y >= 4} has " << sum_ge_4.size() << " pixels, expected 15";
    EXPECT_EQ(covered(upper_right, 16, 16), x_ge_y)
        << "upper-right triangle (0, 0), (5, 0), (5, 5) " << pixels_difference(covered(upper_right, 16, 16), x_ge_y)
        << ": the diagonal is its left edge, so it takes the 5 centres on it, {x >= y}";
    EXPECT_EQ(covered(lower_left, 16, 16), x_lt_y)
        << "lower-left triangle (0, 0), (5, 5), (0, 5) " << pixels_difference(covered(lower_left, 16, 16), x_lt_y)
        << ": the diagonal is its right edge, so it leaves the centres on it, {x < y}";

    const Tri upper_left{glm::vec2(0, 0), glm::vec2(5, 0), glm::vec2(0, 5)};
    const Tri lower_right{glm::vec2(5, 0), glm::vec2(5, 5), glm::vec2(0, 5)};
    EXPECT_EQ(covered(upper_left, 16, 16), sum_le_3)
        << "upper-left triangle (0, 0), (5, 0), (0, 5) " << pixels_difference(covered(upper_left, 16, 16), sum_le_3)
        << ": the diagonal x + y = 5 is its right edge, so the centres on it (x + y = 4) are out";
    EXPECT_EQ(covered(lower_right, 16, 16), sum_ge_4)
        << "lower-right triangle (5, 0), (5, 5), (0, 5) " << pixels_difference(covered(lower_right, 16, 16), sum_ge_4)
        << ": the diagonal x + y = 5 is its left edge, so the centres on it (x + y = 4) are in";

    // Either winding gives the same pixels; the whole square is (0..4)², each pixel once.
    EXPECT_EQ(covered({upper_right[0], upper_right[2], upper_right[1]}, 16, 16), x_ge_y)
        << "the upper-right triangle wound the other way, (0, 0), (5, 5), (5, 0), "
        << pixels_difference(covered({upper_right[0], upper_right[2], upper_right[1]}, 16, 16), x_ge_y)
        << ": left and right are decided by where the triangle lies, not by the winding";
    const Counts c = count({upper_right, lower_left}, 16, 16);
    EXPECT_EQ(c.max_hits(), 1) << "a pixel of the square is hit " << c.max_hits()
                               << " times by its two halves, expected once: a centre on the shared diagonal goes to "
                                  "one triangle only";
    EXPECT_EQ(hit_set(c, 16), rect_pixels(0, 0, 5, 5))
        << "the two halves together " << pixels_difference(hit_set(c, 16), rect_pixels(0, 0, 5, 5))
        << ": the square (0, 0)-(5, 5) holds the centres of pixels 0..4 each way";
}

namespace {

/// A fan of `n` triangles around `centre`, its rim corners on the 1/256 grid at radius
/// about `radius` (slightly irregular), plus the rim polygon in double.
struct Fan {
    std::vector<Tri> tris;
    std::vector<glm::dvec2> rim;
};

Fan make_fan(glm::dvec2 centre, int n, double radius, std::uint32_t seed) {
    std::mt19937 rng(seed);
    Fan fan;
    for (int k = 0; k < n; ++k) {
        const double angle = 2.0 * std::numbers::pi * (k + uniform(rng, -0.3, 0.3)) / n;
        const double r = radius + uniform(rng, -0.4, 0.4);
        fan.rim.push_back({snap_d(centre.x + r * std::cos(angle), 8), snap_d(centre.y + r * std::sin(angle), 8)});
    }
    const glm::vec2 c(centre);
    for (int k = 0; k < n; ++k)
        fan.tris.push_back({c, glm::vec2(fan.rim[k]), glm::vec2(fan.rim[(k + 1) % n])});
    return fan;
}

/// Point in polygon by crossing count, in double: a centre is inside when a ray from it to
/// +x crosses the polygon's boundary an odd number of times. Done a row at a time (the
/// crossings of each row's centre line, sorted), which is the same test, only faster.
std::vector<char> inside_mask(const std::vector<glm::dvec2>& poly, int w, int h) {
    std::vector<char> mask(static_cast<std::size_t>(w) * h, 0);
    std::vector<double> xs;
    for (int y = 0; y < h; ++y) {
        const double yc = y + 0.5;
        xs.clear();
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const glm::dvec2 a = poly[i], b = poly[(i + 1) % poly.size()];
            if ((a.y > yc) != (b.y > yc)) xs.push_back(a.x + (yc - a.y) * (b.x - a.x) / (b.y - a.y));
        }
        std::sort(xs.begin(), xs.end());
        for (int x = 0; x < w; ++x) {
            const auto beyond = xs.end() - std::upper_bound(xs.begin(), xs.end(), x + 0.5);  // crossings with x + ½ < x_c
            mask[static_cast<std::size_t>(y) * w + x] = beyond % 2 == 1;
        }
    }
    return mask;
}

/// Distance from p to the polygon's boundary.
double distance_to_rim(const std::vector<glm::dvec2>& poly, glm::dvec2 p) {
    double best = 1e300;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const glm::dvec2 a = poly[i], ab = poly[(i + 1) % poly.size()] - a;
        const double t = std::clamp(((p.x - a.x) * ab.x + (p.y - a.y) * ab.y) / (ab.x * ab.x + ab.y * ab.y), 0.0, 1.0);
        best = std::min(best, std::hypot(p.x - a.x - t * ab.x, p.y - a.y - t * ab.y));
    }
    return best;
}

/// Smallest distance from a pixel centre to the rim (centres near the rim's ring only).
double rim_clearance(const std::vector<glm::dvec2>& poly, glm::dvec2 centre, double radius, int w, int h) {
    double best = 1e300;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            if (std::abs(std::hypot(p.x - centre.x, p.y - centre.y) - radius) < 2.0)
                best = std::min(best, distance_to_rim(poly, p));
        }
    return best;
}

void expect_fan_watertight(glm::dvec2 centre, std::uint32_t seed) {
    const int w = 400, h = 400;
    const Fan fan = make_fan(centre, 1000, 150.0, seed);
    // The rim must not pass through a centre, so that "inside the polygon" is unambiguous.
    ASSERT_GT(rim_clearance(fan.rim, centre, 150.0, w, h), 1e-7)
        << "the test's fan rim passes within 1e-7 px of a pixel centre (seed " << seed << ")";
    const Counts c = count(fan.tris, w, h);
    ASSERT_TRUE(c.inside) << "a fan triangle around (" << centre.x << ", " << centre.y
                          << ") put a fragment outside the 400 x 400 device";
    EXPECT_EQ(c.max_hits(), 1) << "the pixels of the 1000-triangle fan around (" << centre.x << ", " << centre.y
                               << ") are hit at most " << c.max_hits() << " times, expected exactly once inside "
                               << (c.max_hits() == 0 ? "(0: nothing is drawn at all)" : "(a double hit on a spoke)");
    const std::vector<char> inside = inside_mask(fan.rim, w, h);
    long long expected = 0, wrong = 0;
    for (std::size_t i = 0; i < inside.size(); ++i) {
        expected += inside[i];
        wrong += (c.hits[i] > 0) != (inside[i] != 0);
    }
    EXPECT_GT(expected, 60000) << "the test's fan polygon holds only " << expected << " centres, expected over 60000";
    EXPECT_EQ(wrong, 0) << wrong << " pixels where coverage differs from the centres inside the fan's polygon "
                        << "(of " << expected << " inside): a gap or an extra pixel along the spokes or the rim";
    // The fan's centre pixel is covered exactly once although 1000 triangles meet there.
    const int at_centre =
        c.hits[static_cast<std::size_t>(std::floor(centre.y)) * w + static_cast<int>(std::floor(centre.x))];
    EXPECT_EQ(at_centre, 1) << "the pixel at the fan's centre (" << centre.x << ", " << centre.y << ") is hit "
                            << at_centre << " times, expected once although 1000 triangles meet there";
}

}  // namespace

// 1000 triangles meeting at a pixel centre: every spoke passes through that centre, and
// the rule must hand it, and every other pixel inside, to exactly one triangle.
TEST(FillRule, FanAroundPixelCentreHitsEachPixelOnce) {
    test::points(3);
    expect_fan_watertight({200.5, 200.5}, 11);
}

// The same around a pixel corner, where four pixels touch the shared vertex.
TEST(FillRule, FanAroundPixelCornerHitsEachPixelOnce) {
    test::points(4);
    expect_fan_watertight({200.0, 200.0}, 12);
}

// The report's incremental stepping (x += slope in float) is not exact, but the two
// triangles of an edge make the same error, so the fan stays watertight: no pixel twice,
// and the covered set is the polygon's except, at most, for centres within 0.01 px of the
// rim, where the float crossing may land on the other side.
TEST(FillRule, IncrementalSteppingIsStillWatertight) {
    test::points(3);
    const int w = 400, h = 400;
    const Fan fan = make_fan({200.5, 200.5}, 1000, 150.0, 13);
    RasterOptions incremental;
    incremental.stepping = EdgeStepping::incremental;
    const Counts c = count(fan.tris, w, h, incremental);
    EXPECT_EQ(c.max_hits(), 1) << "with incremental stepping the fan's pixels are hit at most " << c.max_hits()
                               << " times, expected exactly once inside "
                               << (c.max_hits() == 0 ? "(0: nothing is drawn at all)"
                                                     : "(a double hit: the two triangles of a shared edge step it alike)");
    const std::vector<char> inside = inside_mask(fan.rim, w, h);
    int mismatches = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = static_cast<std::size_t>(y) * w + x;
            if ((c.hits[i] > 0) != (inside[i] != 0) &&
                distance_to_rim(fan.rim, {x + 0.5, y + 0.5}) > 0.01)
                ++mismatches;
        }
    EXPECT_EQ(mismatches, 0) << mismatches << " pixels farther than 0.01 px from the rim are covered differently from "
                             << "the fan's polygon with incremental stepping: does x start at the first row's centre?";
}

// A pair of triangles sharing an edge, moved in 1/256-px steps over two pixels, and then
// the shared corner slid sideways so that the shared edge sweeps across pixel centres: at
// every step no pixel is hit twice and the pair covers exactly what the quad as a whole
// covers under the rule (so nothing falls between them).
TEST(FillRule, SharedEdgeSlidInSubpixelStepsNeverGapsOrDoubles) {
    test::points(4);
    const int w = 20, h = 20;
    const glm::vec2 a(2.1f, 1.3f), b(15.7f, 2.9f), c(13.2f, 16.6f), d(1.4f, 13.8f);
    int double_hits = 0, mismatches = 0;
    for (int k = 0; k <= 512; ++k) {
        const float s = static_cast<float>(k) / 256.0f;
        // (1) both triangles translated by (s, s/2)
        const glm::vec2 o(s, s * 0.5f);
        const Counts moved = count({{a + o, b + o, c + o}, {a + o, c + o, d + o}}, w, h);
        const Oracle quad({glm::dvec2(a + o), glm::dvec2(b + o), glm::dvec2(c + o), glm::dvec2(d + o)}, 8);
        double_hits += moved.max_hits() > 1;
        mismatches += hit_set(moved, w) != quad.pixels(w, h);
        // (2) the shared corner c slid left by s: the shared edge a–c turns across centres
        const glm::vec2 cs = c - glm::vec2(s, 0.0f);
        const Counts slid = count({{a, b, cs}, {a, cs, d}}, w, h);
        const Oracle quad2({glm::dvec2(a), glm::dvec2(b), glm::dvec2(cs), glm::dvec2(d)}, 8);
        double_hits += slid.max_hits() > 1;
        mismatches += hit_set(slid, w) != quad2.pixels(w, h);
    }
    EXPECT_EQ(double_hits, 0) << double_hits << " of 1026 steps with a pixel hit by both triangles";
    EXPECT_EQ(mismatches, 0) << mismatches << " of 1026 steps where the pair did not cover exactly the quad";
}

// The classic mistake, the report's own buffer: int(x), rows int(y1+1)…int(y2), spans
// filled from the smaller x to the larger, both ends included. On the square of the first
// test, worked out by hand from those rules: the upper-right triangle fills rows 1..5 from
// x = y to 5, the lower-left one rows 1..5 from 0 to y. So the diagonal pixels (y, y),
// y = 1..5, are hit twice, row 0 is lost and row 5 and column 5 are gained: 30 pixels
// instead of 25, a one-pixel shift down and right.
TEST(FillRule, ReportTruncatingBufferDoubleHitsTheSharedEdge) {
    test::points(3);
    const Tri upper_right{glm::vec2(0, 0), glm::vec2(5, 0), glm::vec2(5, 5)};
    const Tri lower_left{glm::vec2(0, 0), glm::vec2(5, 5), glm::vec2(0, 5)};
    std::vector<int> hits(16 * 16, 0);
    for (const Tri& t : {upper_right, lower_left})
        chapter04::report_fill(t, 16, 16, [&](int x, int y) { ++hits[y * 16 + x]; });
    std::set<Pixel> once, twice;
    for (int i = 0; i < 256; ++i) {
        if (hits[i] == 1) once.insert({i % 16, i / 16});
        if (hits[i] == 2) twice.insert({i % 16, i / 16});
        EXPECT_LE(hits[i], 2) << "the report's buffer hits pixel (" << i % 16 << ", " << i / 16 << ") " << hits[i]
                              << " times, expected at most 2";
    }
    std::set<Pixel> diagonal;
    for (int y = 1; y <= 5; ++y) diagonal.insert({y, y});
    EXPECT_EQ(twice, diagonal) << "the report's truncating buffer: the pixels hit twice " << pixels_difference(twice, diagonal)
                               << ": by hand, (y, y) for y = 1..5";
    EXPECT_EQ(set_union(once, twice), rect_pixels(0, 1, 6, 6))
        << "the report's truncating buffer " << pixels_difference(set_union(once, twice), rect_pixels(0, 1, 6, 6))
        << ": by hand, rows 1..5 and columns 0..5 (a one-pixel shift down and right)";

    // And on a fan: every shared spoke is hit twice, where the rule hits nothing twice.
    const Fan fan = make_fan({32.5, 32.5}, 24, 20.0, 14);
    std::vector<int> fan_hits(64 * 64, 0);
    for (const Tri& t : fan.tris) chapter04::report_fill(t, 64, 64, [&](int x, int y) { ++fan_hits[y * 64 + x]; });
    const auto doubled = std::count_if(fan_hits.begin(), fan_hits.end(), [](int n) { return n > 1; });
    EXPECT_GT(doubled, 24) << "the report's buffer hits " << doubled << " pixels of a 24-triangle fan twice, "
                           << "expected over 24 (each shared spoke)";
    EXPECT_EQ(count(fan.tris, 64, 64).max_hits(), 1)
        << "the course's scan converter hits the pixels of the 24-triangle fan at most "
        << count(fan.tris, 64, 64).max_hits() << " times, expected exactly once inside: the top-left rule hits nothing "
        << "twice" << (count(fan.tris, 64, 64).max_hits() == 0 ? " (0: nothing is drawn at all)" : "");
}

// The oracle: 1600 random triangles (fixed seed), each compared pixel for pixel with the
// brute-force edge-function form of the rule in exact integers on the snapped vertices.
// About a third have corners on the half-pixel grid, so centres land exactly on edges and
// corners; a third are slivers; 100 are large, on a 400×400 device.
TEST(FillRule, RandomTrianglesMatchExactOracle) {
    test::points(4);
    std::mt19937 rng(2022);
    int ties = 0, compared = 0, differing = 0, empty = 0;
    for (int i = 0; i < 1600; ++i) {
        Tri t;
        const int kind = i % 16 == 3 ? 3 : i % 3;
        const int w = kind == 3 ? 400 : 64, h = w;
        const glm::dvec2 base(uniform(rng, -10, 74), uniform(rng, -10, 74));
        for (int k = 0; k < 3; ++k) {
            glm::dvec2 p;
            if (kind == 0) p = {uniform(rng, -16, 80), uniform(rng, -16, 80)};
            if (kind == 1) p = {std::round(2 * uniform(rng, -8, 72)) / 2, std::round(2 * uniform(rng, -8, 72)) / 2};
            if (kind == 2) p = base + glm::dvec2(uniform(rng, -30, 30), uniform(rng, -30, 30));
            if (kind == 3) p = {uniform(rng, -100, 500), uniform(rng, -100, 500)};
            t[k] = glm::vec2(p);
        }
        if (kind == 2) {  // a sliver: the third corner within 0.1 px of the line of the other two
            const glm::dvec2 p0(t[0]), d = glm::dvec2(t[1]) - p0;
            const double u = uniform(rng, -0.2, 1.2), off = uniform(rng, -0.1, 0.1) / std::max(1e-9, std::hypot(d.x, d.y));
            t[2] = glm::vec2(p0 + u * d + off * glm::dvec2(-d.y, d.x));
        }
        const int bits = i % 10 == 9 ? 0 : (i % 10 == 7 ? 3 : 8);  // also coarse grids
        RasterOptions options;
        options.subpixel_bits = bits;
        const std::vector<char> expected = oracle(t, bits).mask(w, h, &ties);
        const std::vector<char> got = covered_mask(t, w, h, options);
        ++compared;
        empty += std::count(expected.begin(), expected.end(), 1) == 0;
        if (got != expected) {
            ++differing;
            std::set<Pixel> got_set, expected_set;
            for (std::size_t p = 0; p < got.size(); ++p) {
                if (got[p]) got_set.insert({static_cast<int>(p % w), static_cast<int>(p / w)});
                if (expected[p]) expected_set.insert({static_cast<int>(p % w), static_cast<int>(p / w)});
            }
            ADD_FAILURE() << "triangle " << i << " (" << test::number_text(t[0].x) << ", " << test::number_text(t[0].y)
                          << ") (" << test::number_text(t[1].x) << ", " << test::number_text(t[1].y) << ") ("
                          << test::number_text(t[2].x) << ", " << test::number_text(t[2].y) << ") at " << bits
                          << " sub-pixel bits " << pixels_difference(got_set, expected_set)
                          << " (the top-left rule worked out exactly on the snapped corners)";
            if (differing > 5) break;
        }
    }
    EXPECT_EQ(differing, 0) << differing << " random triangles covered differently from the oracle (listed above)";
    EXPECT_EQ(compared, 1600) << "the comparison stopped after " << compared << " of 1600 triangles (the first 6 "
                              << "that differ are listed above)";
    EXPECT_GT(ties, 200) << "only " << ties << " centres exactly on edges: the random set should put many there";
    EXPECT_LT(empty, 800) << empty << " of 1600 random triangles cover no pixel by the oracle, expected under 800";
    std::cout << ties << " centres exactly on an edge's line\n";
}
