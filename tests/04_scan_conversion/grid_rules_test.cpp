// Chapter 04: the scan conversion's rules in integer grid units (raster.hpp's grid_edge(),
// fill_rule_value(), grid_first_centre_unclamped()), which a renderer that keeps its
// vertices on the grid calls instead of the edge buffer. Each is compared with the edge
// buffer scan_triangle() uses, pixel for pixel: random triangles, corners on pixel centres
// (so that centres lie exactly on edges and corners), tiny and huge triangles.

#include <cstdint>
#include <random>
#include <vector>

#include "test_support.hpp"

#include "raster_helpers.hpp"

using namespace motor;

namespace {

/// A triangle with its corners on the grid of `bits` bits (grid units).
struct GridTri {
    std::int32_t x[3], y[3];
};

/// The centres grid_edge() covers on a w × h device: rows and columns from
/// grid_first_centre() of the box, all three edges' values ≥ 0.
std::vector<char> grid_mask(const GridTri& t, int bits, int w, int h) {
    std::vector<char> m(static_cast<std::size_t>(w) * h, 0);
    const std::int64_t area =
        std::int64_t(t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - std::int64_t(t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
    if (area == 0) return m;
    const bool clockwise = area > 0;
    const std::int32_t y_min = std::min({t.y[0], t.y[1], t.y[2]}), y_max = std::max({t.y[0], t.y[1], t.y[2]});
    const int r0 = grid_first_centre(y_min, bits, 0, h), r1 = grid_first_centre(y_max, bits, 0, h);
    for (int row = r0; row < r1; ++row) {
        GridEdge e[3];
        for (int k = 0; k < 3; ++k)
            e[k] = grid_edge(t.x[k], t.y[k], t.x[(k + 1) % 3], t.y[(k + 1) % 3], clockwise, bits, 0, row);
        for (int column = 0; column < w; ++column) {
            bool inside = true;
            for (const GridEdge& edge : e) inside = inside && edge.value + column * edge.step_x >= 0;
            m[static_cast<std::size_t>(row) * w + column] = inside;
        }
    }
    return m;
}

/// grid_edge() set up at (column, row) is the one set up at (0, 0) stepped there.
bool steps_agree(const GridTri& t, int bits, int column, int row) {
    for (const bool clockwise : {false, true})
        for (int k = 0; k < 3; ++k) {
            const GridEdge origin = grid_edge(t.x[k], t.y[k], t.x[(k + 1) % 3], t.y[(k + 1) % 3], clockwise, bits, 0, 0);
            const GridEdge there =
                grid_edge(t.x[k], t.y[k], t.x[(k + 1) % 3], t.y[(k + 1) % 3], clockwise, bits, column, row);
            if (there.value != origin.value + column * origin.step_x + row * origin.step_y) return false;
        }
    return true;
}

/// The same triangle as the floats scan_triangle() takes (exact: g / 2^bits).
ch04::Tri as_floats(const GridTri& t, int bits) {
    const float inv = 1.0f / static_cast<float>(1 << bits);
    ch04::Tri f;
    for (int k = 0; k < 3; ++k) f[k] = {static_cast<float>(t.x[k]) * inv, static_cast<float>(t.y[k]) * inv};
    return f;
}

/// Random triangles of the given kind: 0 anywhere near the device, 1 corners on pixel
/// centres (every edge through centres), 2 tiny (a few grid units), 3 huge (corners up to
/// 2^22 grid units away, far off the device).
GridTri random_triangle(std::mt19937& rng, int kind, int bits, int size) {
    const std::int32_t S = 1 << bits;
    const auto in = [&](std::int64_t lo, std::int64_t hi) {
        return static_cast<std::int32_t>(lo + static_cast<std::int64_t>(rng() % static_cast<std::uint32_t>(hi - lo)));
    };
    GridTri t{};
    const std::int32_t ax = in(-S, (size + 1) * S), ay = in(-S, (size + 1) * S);
    for (int k = 0; k < 3; ++k) {
        switch (kind) {
            case 0: t.x[k] = in(-2 * S, (size + 2) * S), t.y[k] = in(-2 * S, (size + 2) * S); break;
            case 1:  // (i + ½)·S: a pixel centre
                t.x[k] = in(-2, size + 2) * S + S / 2, t.y[k] = in(-2, size + 2) * S + S / 2;
                break;
            case 2: t.x[k] = ax + in(-3, 4), t.y[k] = ay + in(-3, 4); break;
            default: t.x[k] = in(-(1 << 22), 1 << 22), t.y[k] = in(-(1 << 22), 1 << 22); break;
        }
    }
    return t;
}

}  // namespace

// The edge functions with the fill rule cover exactly the edge buffer's spans.
TEST(GridRules, EdgeFunctionsCoverTheEdgeBuffersPixels) {
    test::points(2);
    std::mt19937 rng(1304);
    const int size = 24;
    int compared = 0, covering = 0, differing = 0, ties = 0;
    for (const int bits : {1, 4, 8}) {
        RasterOptions options;
        options.subpixel_bits = bits;
        options.stepping = EdgeStepping::direct;
        for (int i = 0; i < 2400; ++i) {
            const int kind = i % 4;
            const GridTri t = random_triangle(rng, kind, bits, size);
            const std::vector<char> expected = ch04::covered_mask(as_floats(t, bits), size, size, options);
            const std::vector<char> got = grid_mask(t, bits, size, size);
            ++compared;
            covering += std::count(expected.begin(), expected.end(), 1) > 0;
            if (got != expected) {
                ++differing;
                int differ = 0;
                for (std::size_t p = 0; p < got.size(); ++p) differ += got[p] != expected[p];
                ADD_FAILURE() << "the edge functions with the fill rule cover " << differ
                              << " pixels differently from the edge buffer's spans, on the triangle with grid corners ("
                              << t.x[0] << ", " << t.y[0] << ") (" << t.x[1] << ", " << t.y[1] << ") (" << t.x[2]
                              << ", " << t.y[2] << ") at " << bits << " sub-pixel bits (1/" << (1 << bits)
                              << " px; kind " << kind << ": 0 anywhere, 1 corners on centres, 2 tiny, 3 huge)";
                if (differing > 5) return;
            }
            // Centres exactly on an edge (f = 0), where only the tie rule decides.
            if (kind == 1) {
                const std::vector<glm::dvec2> corners{{t.x[0], t.y[0]}, {t.x[1], t.y[1]}, {t.x[2], t.y[2]}};
                const double inv = 1.0 / (1 << bits);
                std::vector<glm::dvec2> px;
                for (const glm::dvec2& c : corners) px.push_back(c * inv);
                int on_edges = 0;
                ch04::Oracle(px, bits).mask(size, size, &on_edges);
                ties += on_edges;
            }
            ASSERT_TRUE(steps_agree(t, bits, i % size, (i / 7) % size))
                << "grid_edge() set up at pixel (" << i % size << ", " << (i / 7) % size
                << ") is not the one set up at (0, 0) stepped there by step_x and step_y, on grid corners (" << t.x[0]
                << ", " << t.y[0] << ") (" << t.x[1] << ", " << t.y[1] << ") (" << t.x[2] << ", " << t.y[2] << ")";
        }
    }
    EXPECT_EQ(differing, 0) << differing << " of " << compared << " triangles covered differently (listed above)";
    EXPECT_GT(covering, compared / 4)  // not vacuous: many triangles cover pixels
        << "only " << covering << " of " << compared << " random triangles cover any pixel through scan_triangle(), "
        << "expected over a quarter: " << test::needs("spans from build_edge_buffer() and walk_edge()",
                                                      "EdgeBuffer.KnownTriangleMatchesHandComputedRows");
    EXPECT_GT(ties, 1000)  // and many centres lie exactly on an edge
        << "only " << ties << " pixel centres lie exactly on an edge in the triangles with corners on centres, "
        << "expected over 1000";
}

// A triangle on the grid and its mirror images: centres on horizontal, vertical and
// diagonal edges, shared by two triangles, each hit exactly once.
TEST(GridRules, SharedEdgesThroughCentresHitOnce) {
    test::points(1);
    // fill_rule_value() itself: on the edge (f = 0) a left edge holds the centre and a right
    // one does not; off it, the side alone decides.
    EXPECT_GE(fill_rule_value(0, false), 0) << "fill_rule_value(0, left edge) = " << fill_rule_value(0, false)
                                            << ", expected >= 0: a centre exactly on a left edge is in";
    EXPECT_LT(fill_rule_value(0, true), 0) << "fill_rule_value(0, right edge) = " << fill_rule_value(0, true)
                                           << ", expected < 0: a centre exactly on a right edge is out";
    for (const std::int64_t f : {std::int64_t(1), std::int64_t(7), std::int64_t(1) << 50}) {
        EXPECT_GE(fill_rule_value(f, false), 0) << "fill_rule_value(" << f << ", left edge) = "
                                                << fill_rule_value(f, false) << ", expected >= 0 (off the edge, the side alone decides)";
        EXPECT_LT(fill_rule_value(f, true), 0) << "fill_rule_value(" << f << ", right edge) = "
                                               << fill_rule_value(f, true) << ", expected < 0 (off the edge, the side alone decides)";
        EXPECT_LT(fill_rule_value(-f, false), 0) << "fill_rule_value(" << -f << ", left edge) = "
                                                 << fill_rule_value(-f, false) << ", expected < 0 (off the edge, the side alone decides)";
        EXPECT_GE(fill_rule_value(-f, true), 0) << "fill_rule_value(" << -f << ", right edge) = "
                                                << fill_rule_value(-f, true) << ", expected >= 0 (off the edge, the side alone decides)";
    }
    const int bits = 4, S = 1 << bits, size = 8;
    // A square of pixel centres, cut along its diagonal both ways, both windings.
    const std::int32_t lo = 1 * S + S / 2, hi = 6 * S + S / 2;
    const GridTri halves[] = {{{lo, hi, hi}, {lo, lo, hi}}, {{lo, hi, lo}, {lo, hi, hi}},
                              {{lo, lo, hi}, {lo, hi, hi}}, {{lo, hi, hi}, {lo, hi, lo}}};
    for (int pair = 0; pair < 2; ++pair) {
        std::vector<int> hits(size * size, 0);
        for (const GridTri& t : {halves[2 * pair], halves[2 * pair + 1]}) {
            const std::vector<char> m = grid_mask(t, bits, size, size);
            for (std::size_t i = 0; i < m.size(); ++i) hits[i] += m[i];
            RasterOptions options;
            options.subpixel_bits = bits;
            EXPECT_EQ(m, ch04::covered_mask(as_floats(t, bits), size, size, options))
                << "pair " << pair << ": the edge functions cover other pixels than scan_triangle()'s spans for the "
                << "half square with grid corners (" << t.x[0] << ", " << t.y[0] << ") (" << t.x[1] << ", " << t.y[1]
                << ") (" << t.x[2] << ", " << t.y[2] << ") at 4 bits";
        }
        // Centres 1 … 5 each way: [lo, hi) on each axis, the top-left rule's square.
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                EXPECT_EQ(hits[static_cast<std::size_t>(y * size + x)], (x >= 1 && x < 6 && y >= 1 && y < 6) ? 1 : 0)
                    << "pair " << pair << ", pixel (" << x << ", " << y << ") is hit "
                    << hits[static_cast<std::size_t>(y * size + x)] << " times by the two halves of the square of "
                    << "centres 1.5..6.5, expected " << ((x >= 1 && x < 6 && y >= 1 && y < 6) ? 1 : 0)
                    << ": pixels 1..5 each way, each once (the top-left rule)";
    }
}

// The 32-bit first centre (a vector loop's) is the 64-bit one wherever it is allowed:
// |g| < 2^23, bits ≤ 16; and both are first_centre_at_or_after() of the float g / 2^bits.
TEST(GridRules, FirstCentreIn32BitsIsTheCourses) {
    test::points(1);
    std::mt19937 rng(5);
    for (const int bits : {0, 1, 8, 10, 16})
        for (int i = 0; i < 40000; ++i) {
            std::int32_t g = static_cast<std::int32_t>(rng() % (1u << 24)) - (1 << 23) + 1;
            if (i < 64) g = (i % 2 ? 1 : -1) * ((1 << 23) - 1 - i / 2);  // the ends of the range
            if (i % 3 == 0) g = (g >> bits << bits) + (1 << bits) / 2;  // exactly on a centre
            const std::int64_t wide = grid_first_centre_unclamped<std::int64_t>(g, bits);
            ASSERT_EQ(grid_first_centre_unclamped<std::int32_t>(g, bits), wide)
                << "grid value g = " << g << " at " << bits << " bits: the first centre at or after it is "
                << grid_first_centre_unclamped<std::int32_t>(g, bits) << " in 32 bits and " << wide << " in 64";
            const float v = static_cast<float>(g) / static_cast<float>(1 << bits);
            ASSERT_EQ(wide, first_centre_at_or_after(v, -(1 << 30), 1 << 30))
                << "grid value g = " << g << " at " << bits << " bits (x = " << test::number_text(v)
                << " px): the grid's first centre is " << wide << ", first_centre_at_or_after(x) says "
                << first_centre_at_or_after(v, -(1 << 30), 1 << 30) << ": both are ceil(x - 1/2)";
        }
}
