#include "motor/raster.hpp"

#include <cstdint>
#include <limits>

#include "motor/error.hpp"

namespace motor {

namespace {

// BEGIN SOLUTION chapter-04 helpers
/// Twice the signed area of a polygon (shoelace about its first corner), in the device's
/// y-down coordinates, in double: positive when it runs clockwise on the screen.
double polygon_double_area(std::span<const glm::vec2> polygon) {
    double sum = 0.0;
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
        sum += signed_double_area(polygon[0], polygon[i], polygon[i + 1]);
    return sum;
}
// END SOLUTION

/// The exact pixel bounds of one edge are found in integers: on the grid of 2^bits steps
/// per pixel, doubled so that pixel centres are integers too. Coordinates up to 2^29 such
/// units keep every product below 2^62; an edge reaching farther takes the float path.
constexpr std::int64_t fixed_limit = std::int64_t(1) << 29;

// BEGIN SOLUTION chapter-04 helpers
/// ⌈n / d⌉ for d > 0, |n| < 2^62, |n / d| < 2^31: a double estimate (off by at most one,
/// and only next to an integer), corrected in integers. Cheaper than a 64-bit division.
std::int64_t ceil_div(std::int64_t n, std::int64_t d) {
    std::int64_t q = static_cast<std::int64_t>(std::ceil(static_cast<double>(n) / static_cast<double>(d)));
    if (q * d < n) ++q;
    else if ((q - 1) * d >= n) --q;
    return q;
}

/// ⌊n / d⌋ for d > 0, with the same limits.
std::int64_t floor_div(std::int64_t n, std::int64_t d) { return -ceil_div(-n, d); }
// END SOLUTION

/// Walks one edge from its top vertex down, writing where it crosses each row's centre
/// (x) and the first pixel whose centre is at or right of that crossing (pixel).
/// Both triangles that share an edge walk it the same way (from the same vertex, with the
/// same arithmetic), so they find identical pixels on every row: no gaps, no double hits.
// [walk_edge]
void walk_edge(glm::vec2 a, glm::vec2 b, int y_begin, int height, EdgeStepping stepping,
               int subpixel_bits, std::vector<float>& xs, std::vector<int>& pixels) {
    // BEGIN SOLUTION chapter-04
    if (b.y < a.y) std::swap(a, b);  // a is the top vertex
    const int first = first_centre_at_or_after(a.y, 0, height);
    const int last = first_centre_at_or_after(b.y, 0, height);  // one past the last row
    if (first >= last) return;
    // The crossing on row y is x(y) = a.x + (y + ½ − a.y) · slope.
    const double slope = (double(b.x) - a.x) / (double(b.y) - a.y);
    const auto x_at = [&](int y) { return a.x + (y + 0.5 - a.y) * slope; };
    if (stepping == EdgeStepping::incremental) {
        // The report's stepping: one float addition a row. Error grows with the row count,
        // but both neighbours of the edge make the same error, so it stays watertight.
        const float step = static_cast<float>(slope);
        float x = static_cast<float>(x_at(first));
        for (int y = first; y < last; ++y, x += step) {
            xs[y - y_begin] = x;
            pixels[y - y_begin] = first_centre_at_or_after(x, -(1 << 30), 1 << 30);
        }
        return;
    }
    for (int y = first; y < last; ++y) xs[y - y_begin] = static_cast<float>(x_at(y));

    const int bits = std::min(subpixel_bits, max_subpixel_bits);
    const double unit = std::ldexp(1.0, bits + 1);  // grid steps per pixel, doubled
    const auto fits = [&](float v) { return std::fabs(v * unit) <= double(fixed_limit); };
    if (bits < 0 || !fits(a.x) || !fits(a.y) || !fits(b.x) || !fits(b.y)) {
        for (int y = first; y < last; ++y)
            pixels[y - y_begin] = first_centre_at_or_after(xs[y - y_begin], -(1 << 30), 1 << 30);
        return;
    }
    // Exact: in grid units (X = x·unit), row y's centre is Yc = (2y + 1)·S with S = unit/2,
    // the crossing is X(y) = Xa + (Yc − Ya)·dX/dY, and the first pixel i with centre
    // (2i + 1)·S ≥ X(y) is ⌈N/D⌉ with N = Xa·dY + (Yc − Ya)·dX − S·dY, D = unit·dY.
    // From one row to the next N grows by unit·dX, so i and the remainder r = i·D − N are
    // stepped with a carry (a Bresenham-style walk): one division per edge, none per row.
    const std::int64_t S = std::int64_t(1) << bits;
    const std::int64_t u = 2 * S;
    const std::int64_t xa = std::llround(a.x * unit), ya = std::llround(a.y * unit);
    const std::int64_t dx = std::llround(b.x * unit) - xa, dy = std::llround(b.y * unit) - ya;
    const std::int64_t yc = (2 * std::int64_t(first) + 1) * S;
    const std::int64_t d = u * dy;
    const std::int64_t n = xa * dy + (yc - ya) * dx - S * dy;
    std::int64_t i = ceil_div(n, d);
    std::int64_t r = i * d - n;  // 0 ≤ r < d
    const std::int64_t q_step = floor_div(dx, dy);       // = ⌊unit·dX / D⌋
    const std::int64_t r_step = u * (dx - q_step * dy);  // 0 ≤ r_step < d
    for (int y = first; y < last; ++y) {
        pixels[y - y_begin] = static_cast<int>(i);
        r -= r_step;
        const std::int64_t borrow = r >> 63;  // −1 when r went negative, else 0
        i += q_step - borrow;
        r += d & borrow;
    }
    // END SOLUTION
}
// [walk_edge]

}  // namespace

void build_edge_buffer(std::span<const glm::vec2> input, int height, EdgeStepping stepping,
                       int subpixel_bits, EdgeBuffer& out) {
    out.y_begin = out.y_end = 0;
    out.x_left.clear();
    out.x_right.clear();
    out.pixel_left.clear();
    out.pixel_right.clear();
    std::array<glm::vec2, 8> snapped;
    if (input.size() < 3 || input.size() > snapped.size()) return;
    for (std::size_t i = 0; i < input.size(); ++i) {
        if (!std::isfinite(input[i].x) || !std::isfinite(input[i].y)) return;
        snapped[i] = {snap(input[i].x, subpixel_bits), snap(input[i].y, subpixel_bits)};
    }
    const std::span<const glm::vec2> polygon(snapped.data(), input.size());

    // [edge_buffer]
    // BEGIN SOLUTION chapter-04
    float y_min = polygon[0].y, y_max = polygon[0].y;
    for (const glm::vec2& p : polygon) {
        y_min = std::min(y_min, p.y);
        y_max = std::max(y_max, p.y);
    }
    out.y_begin = first_centre_at_or_after(y_min, 0, height);
    out.y_end = std::max(out.y_begin, first_centre_at_or_after(y_max, 0, height));
    const std::size_t rows = static_cast<std::size_t>(out.y_end - out.y_begin);
    // Rows that no edge reaches (possible only for degenerate input) keep an empty span.
    out.x_left.assign(rows, std::numeric_limits<float>::infinity());
    out.x_right.assign(rows, -std::numeric_limits<float>::infinity());
    out.pixel_left.assign(rows, std::numeric_limits<int>::max());
    out.pixel_right.assign(rows, std::numeric_limits<int>::min());
    if (rows == 0) return;

    const bool clockwise_on_screen = polygon_double_area(polygon) > 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const glm::vec2& a = polygon[i];
        const glm::vec2& b = polygon[(i + 1) % polygon.size()];
        if (a.y == b.y) continue;  // a horizontal edge crosses no row centre line
        const bool goes_down = b.y > a.y;
        const bool right = goes_down == clockwise_on_screen;
        walk_edge(a, b, out.y_begin, height, stepping, subpixel_bits,
                  right ? out.x_right : out.x_left, right ? out.pixel_right : out.pixel_left);
    }
    // END SOLUTION
    // [edge_buffer]
}

namespace {

/// Both forms of clip_project_cull(): `projection`, when given, made `clip` and lends its
/// near and far planes to the clipper.
TriangleOutcome triangle_stage(const std::array<glm::vec4, 3>& clip, ProjectionKind kind,
                               const Projection* projection, const Viewport& viewport,
                               const RasterOptions& options, ScreenPolygon& out) {
    out.count = 0;
    // [triangle_stage]
    // chapter 03: the near and far planes
    const ClippedPolygon polygon = projection ? clip_triangle(clip, *projection) : clip_triangle(clip);
    if (polygon.count < 3) return {TriangleFate::clipped_away, false};
    const bool cut = was_cut(polygon, clip);
    for (int k = 0; k < polygon.count; ++k) {
        out.vertex[k] = to_screen(polygon.corners[k].clip, viewport, kind);
        out.bary[k] = polygon.corners[k].bary;
    }
    // The area the scan converter will see (after snapping): its sign is the facing.
    const double area = polygon_double_area(out.vertex, polygon.count, options.subpixel_bits);
    if (area == 0.0 || !std::isfinite(area)) return {TriangleFate::degenerate, cut};
    if (options.cull == CullMode::back && area > 0.0)  // clockwise on the screen: its back
        return {TriangleFate::culled, cut};
    out.count = polygon.count;
    return {TriangleFate::drawn, cut};
    // [triangle_stage]
}

}  // namespace

TriangleOutcome clip_project_cull(const std::array<glm::vec4, 3>& clip, ProjectionKind kind,
                                  const Viewport& viewport, const RasterOptions& options,
                                  ScreenPolygon& out) {
    return triangle_stage(clip, kind, nullptr, viewport, options, out);
}

TriangleOutcome clip_project_cull(const std::array<glm::vec4, 3>& clip, const Projection& projection,
                                  const Viewport& viewport, const RasterOptions& options,
                                  ScreenPolygon& out) {
    return triangle_stage(clip, projection.kind, &projection, viewport, options, out);
}

}  // namespace motor
