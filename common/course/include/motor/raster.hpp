#pragma once
/// \file raster.hpp
/// \brief Scan conversion (report section 4): the edge buffer, spans, and the per-pixel
/// interpolation of depth and barycentric weights; and the triangle stage that takes one
/// clip-space triangle through clipping, projection, culling and scan conversion, saying
/// what became of it.
///
/// Conventions, exact so that triangles sharing an edge never leave a gap or hit a pixel
/// twice: pixel (i, j) is sampled at its centre (i+½, j+½); a triangle covers rows
/// ceil(y_min − ½) … ceil(y_max − ½) − 1 and, in each row, pixels ceil(x_L − ½) …
/// ceil(x_R − ½) − 1. A centre exactly on a left or top edge is inside, one on a right or
/// bottom edge is outside: the top-left rule, in scanline form.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "motor/error.hpp"
#include "motor/projection.hpp"

namespace motor {

/// How attributes are interpolated across a triangle on the screen.
enum class Interpolation {
    perspective,  ///< correct in 3-D: weights divided by w, then renormalised
    affine,       ///< linear on the screen, as the report's texture mapping (Fig. 4)
};

/// How the x of an edge is found on each row.
enum class EdgeStepping {
    direct,       ///< exact: each row's first pixel from the snapped coordinates in integers
    incremental,  ///< the report's way: x += slope once per row in float, pixel = ceil(x − ½)
};

/// Which faces are dropped before scan conversion.
enum class CullMode {
    none,  ///< draw both sides
    back,  ///< drop triangles seen from behind (clockwise in the world as seen by the eye)
};

/// The finest sub-pixel grid: a float holds a 400-px coordinate to about 2^-15 px, so a
/// finer grid would change nothing; RasterOptions::subpixel_bits above this count as this.
inline constexpr int max_subpixel_bits = 16;

/// Settings of the scan converter.
struct RasterOptions {
    Interpolation interpolation = Interpolation::perspective;  ///< barycentric weights
    EdgeStepping stepping = EdgeStepping::direct;             ///< edge walking
    int subpixel_bits = 8;        ///< vertices snapped to 1/2^bits px; negative: not snapped
    CullMode cull = CullMode::none;  ///< face culling
};

/// Report section 4: for each row the polygon touches, the x where its left edges and its
/// right edges cross the row's centre line, and the pixels of the row that this covers.
struct EdgeBuffer {
    int y_begin = 0;             ///< first row
    int y_end = 0;               ///< one past the last row
    std::vector<float> x_left;   ///< per row from y_begin: x where the left edge crosses
    std::vector<float> x_right;  ///< per row from y_begin: x where the right edge crosses
    /// Per row: the first covered pixel, ceil(x_left − ½), found exactly (not from the
    /// rounded float x_left, which can sit on the wrong side of a pixel centre).
    std::vector<int> pixel_left;
    /// Per row: one past the last covered pixel, ceil(x_right − ½), found exactly.
    std::vector<int> pixel_right;
};

/// One row's run of covered pixels, [x_begin, x_end).
struct Span {
    int y = 0;        ///< row
    int x_begin = 0;  ///< first covered pixel
    int x_end = 0;    ///< one past the last covered pixel
};

/// Twice the signed area of a device-space triangle, computed with the device's y-down
/// coordinates. Negative when the triangle runs counter-clockwise as seen on the screen,
/// which is how a front face (counter-clockwise in the world, seen by the eye) appears.
/// Computed in double, so it is exact (and its sign right) for vertices on the sub-pixel
/// grid anywhere near the device.
inline double signed_double_area(const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
    const double abx = double(b.x) - a.x, aby = double(b.y) - a.y;
    const double acx = double(c.x) - a.x, acy = double(c.y) - a.y;
    return abx * acy - acx * aby;
}

/// ceil(v − ½) clamped to [lo, hi], computed in float so that huge or infinite v is safe:
/// the first pixel whose centre is at or beyond v.
inline int first_centre_at_or_after(float v, int lo, int hi) {
    const float c = std::ceil(v - 0.5f);
    if (!(c > static_cast<float>(lo))) return lo;  // also NaN
    if (c > static_cast<float>(hi)) return hi;
    return static_cast<int>(c);
}

/// Snaps a device coordinate to the sub-pixel grid of `bits` bits (no change when negative).
/// A float of magnitude 2^23 or more is already an integer and stays as it is.
inline float snap(float v, int bits) {
    if (bits < 0 || !(std::fabs(v) < 8388608.0f)) return v;
    const float scale = static_cast<float>(1 << std::min(bits, max_subpixel_bits));
    return std::round(v * scale) / scale;
}

/// snap() in integers, for a renderer that keeps vertices on the grid: the grid coordinate
/// std::round(scaled) of scaled = v·2^bits (|scaled| < 2^23), which snap() divides by 2^bits.
/// Written with a truncation, which a vector loop computes, and equal to std::round: below
/// 2^23 the truncated t and the fraction scaled − t are exact floats, so stepping one away
/// from zero where |fraction| ≥ ½ is std::round's half-away-from-zero rule.
inline std::int32_t grid_round(float scaled) {
    const auto t = static_cast<std::int32_t>(scaled);
    const float fraction = scaled - static_cast<float>(t);
    return t + (fraction >= 0.5f) - (fraction <= -0.5f);
}

/// ceil(g / 2^bits − ½) for a grid coordinate g, unclamped, in the integer type `Int`: the
/// first pixel whose centre (2i + 1)·2^bits on the doubled grid is at or beyond 2g. On the
/// doubled grid the centre test 2^(bits+1)·i ≥ 2g − 2^bits is a floor division by a power of
/// two, which the arithmetic shift is (rounding towards −∞, for negative g too). `Int` may
/// be 32 bits, as a vector loop wants, when |g| < 2^23 and bits ≤ 16 (2g + 2^bits < 2^25).
template <class Int>
constexpr Int grid_first_centre_unclamped(Int g, int bits) {
    return (2 * g + (Int(1) << bits) - 1) >> (bits + 1);
}

/// first_centre_at_or_after(g / 2^bits, lo, hi) in integers, for a grid coordinate g:
/// ceil(g / 2^bits − ½), clamped. Equal to the float version for |g| < 2^23, where
/// g / 2^bits − ½ is exact in float.
inline int grid_first_centre(std::int32_t g, int bits, int lo, int hi) {
    const std::int64_t c = grid_first_centre_unclamped<std::int64_t>(g, bits);
    return static_cast<int>(std::clamp<std::int64_t>(c, lo, hi));
}

/// The centre of pixel i (a column or a row) on the doubled grid of `bits` sub-pixel bits,
/// where centres and twice the snapped vertices are both integers: (2i + 1)·2^bits.
constexpr std::int64_t grid_centre(int i, int bits) {
    return (2 * std::int64_t(i) + 1) * (std::int64_t(1) << bits);
}

/// The edge function of a snapped edge walked downward, from a to a + (dx, dy) with dy > 0
/// (grid units), at the point (px, py) of the doubled grid, given relative to 2a:
/// f = px·dy − py·dx, positive right of the edge. `Int` is the caller's width: 64 bits hold
/// any edge on the fixed-point grid; 32 bits hold a small triangle (see the fast renderer).
template <class Int>
constexpr Int edge_function(Int px, Int py, Int dx, Int dy) {
    return px * dy - py * dx;
}

/// The top-left rule, stated on the edge function: a centre exactly on an edge (f = 0) is
/// inside a left edge and outside a right one. So a centre is inside a left edge when
/// f ≥ 0 and inside a right edge when f < 0, i.e. when −f − 1 ≥ 0 (integers): both sides
/// become one test, value ≥ 0.
///
/// Why this is walk_edge()'s rule (EdgeStepping::direct): there, in doubled grid units, the
/// first pixel of a row is the least i with (2i + 1)·S·dY ≥ X_a·dY + (Y_c − Y_a)·dX
/// (S = 2^bits, the row's centre Y_c, the edge from a downward by (dX, dY), dY > 0). Moved to
/// one side, that is edge_function(X_c − X_a, Y_c − Y_a, dX, dY) ≥ 0 at the centre X_c of
/// pixel i: twice grid_edge()'s f, whose edge is in grid units, so of the same sign. Since f
/// grows with i (by 2S·dy a column), the pixels at or right of the left edge's first pixel
/// are those with f ≥ 0 and the pixels left of the right edge's first pixel (its span's end)
/// those with f < 0. A horizontal edge crosses no centre line: the rows decide.
constexpr std::int64_t fill_rule_value(std::int64_t f, bool right_edge) {
    return right_edge ? -f - 1 : f;
}

/// One edge of a triangle on the grid as an edge function with the fill rule applied
/// (fill_rule_value()): `value` ≥ 0 exactly when the centre it is evaluated at is inside
/// this edge, stepped exactly by `step_x` per column and `step_y` per row. Zero everywhere
/// for a horizontal edge.
struct GridEdge {
    std::int64_t value = 0;   ///< at the centre it was set up for
    std::int64_t step_x = 0;  ///< change one column to the right
    std::int64_t step_y = 0;  ///< change one row down
};

/// The edge from grid corner a to grid corner b of a triangle that runs clockwise on the
/// screen (or not), at the centre of pixel (column, row). The edge is walked from its top
/// vertex, as walk_edge() walks it: going down, it bounds the right side of a clockwise
/// triangle and the left side of a counter-clockwise one. Exact in 64 bits for corners
/// within ±2^23 grid units and centres within the device (|value| < 2^51).
constexpr GridEdge grid_edge(std::int32_t ax, std::int32_t ay, std::int32_t bx, std::int32_t by,
                             bool clockwise, int bits, int column, int row) {
    if (ay == by) return {};
    const bool goes_down = by > ay;
    const bool right = goes_down == clockwise;
    std::int64_t tx = ax, ty = ay, dx = std::int64_t(bx) - ax, dy = std::int64_t(by) - ay;
    if (!goes_down) tx = bx, ty = by, dx = -dx, dy = -dy;
    const std::int64_t f = edge_function(grid_centre(column, bits) - 2 * tx, grid_centre(row, bits) - 2 * ty, dx, dy);
    const std::int64_t step = std::int64_t(2) << bits;  // one pixel on the doubled grid
    // −f − 1 steps as −f.
    const std::int64_t sign = right ? -1 : 1;
    return {fill_rule_value(f, right), sign * step * dy, -sign * step * dx};
}

/// Twice the signed area of a clipped polygon (a fan of `count` corners) on the device,
/// after the sub-pixel snapping the scan converter does: its sign says which way it faces,
/// so culling and scan conversion agree on every triangle.
inline double polygon_double_area(const std::array<ScreenVertex, 5>& v, int count, int bits) {
    double area = 0.0;
    const glm::vec2 p0{snap(v[0].x, bits), snap(v[0].y, bits)};
    for (int k = 1; k + 1 < count; ++k)
        area += signed_double_area(p0, {snap(v[k].x, bits), snap(v[k].y, bits)},
                                   {snap(v[k + 1].x, bits), snap(v[k + 1].y, bits)});
    return area;
}

/// True when clipping changed the triangle whose clip-space corners are `clip`: it is no
/// longer those three corners unchanged (cut by the near or far plane).
inline bool was_cut(const ClippedPolygon& polygon, const std::array<glm::vec4, 3>& clip) {
    if (polygon.count != 3) return true;
    for (int k = 0; k < 3; ++k)
        if (polygon.corners[k].clip != clip[k]) return true;
    return false;
}

/// Builds the edge buffer of a convex polygon of 3 to 8 corners given in order, either
/// winding, clipped to rows [0, height). Each edge is walked from its top vertex down, one row at a time; an
/// edge going down on the screen belongs to the right side of a polygon that runs
/// clockwise on the screen and to the left side of one that runs counter-clockwise.
/// The vertices are snapped to the grid of `subpixel_bits` first (as scan_triangle does);
/// a non-finite vertex gives an empty buffer. Reuses `out`'s memory.
void build_edge_buffer(std::span<const glm::vec2> polygon, int height, EdgeStepping stepping,
                       int subpixel_bits, EdgeBuffer& out);

/// The pixels of one row of an edge buffer, clipped to [0, width).
inline Span row_span(const EdgeBuffer& edges, int row, int width) {
    const int i = row - edges.y_begin;
    return {row, std::clamp(edges.pixel_left[i], 0, width),
            std::clamp(edges.pixel_right[i], 0, width)};
}

/// What the scan converter hands to the shading code for one covered pixel.
struct Fragment {
    int x = 0;        ///< column
    int y = 0;        ///< row
    float depth = 0;  ///< interpolated depth key (1/z for perspective), larger = nearer
    glm::vec3 bary;   ///< weights of the original triangle's corners at the pixel centre
};

/// An attribute that is affine on the screen: value = base + dx·(x − x₀) + dy·(y − y₀),
/// where (x₀, y₀) is the triangle's first vertex. Double, because it is set up once per
/// triangle and evaluated once per row; the pixels of a row then step in float.
struct ScreenPlane {
    double base = 0;  ///< value at the triangle's first vertex
    double dx = 0;    ///< change per pixel to the right
    double dy = 0;    ///< change per row downward

    /// The value at (rx, ry) from the first vertex, in double (as each row's start is found).
    double at(double rx, double ry) const { return base + dx * rx + dy * ry; }
};

/// The plane through values a0, a1, a2 at the corners of a triangle, given its edge
/// vectors e1 = v1 − v0, e2 = v2 − v0 and 1 / their cross product (Cramer's rule).
inline ScreenPlane screen_plane(double a0, double a1, double a2, glm::dvec2 e1, glm::dvec2 e2,
                                double inv_area) {
    // BEGIN SOLUTION chapter-04
    const double d1 = a1 - a0, d2 = a2 - a0;
    return {a0, (d1 * e2.y - d2 * e1.y) * inv_area, (d2 * e1.x - d1 * e2.x) * inv_area};
    // END SOLUTION
}

/// The plane of the depth key (1/z for a perspective view, larger = nearer) over a triangle
/// whose snapped corners are `p` and twice whose signed area there is `area`: the key is
/// affine on the screen, so three corner values fix it.
inline ScreenPlane depth_plane(const std::array<glm::vec2, 3>& p, const std::array<float, 3>& depth, double area) {
    const glm::dvec2 p0(p[0]);
    const glm::dvec2 e1 = glm::dvec2(p[1]) - p0, e2 = glm::dvec2(p[2]) - p0;
    return screen_plane(depth[0], depth[1], depth[2], e1, e2, 1.0 / area);
}

/// The planes of the three weight channels over the same triangle: corner k carries its
/// weights on the original triangle, `corner_bary[k]`, and for perspective-correct weights
/// these are pre-multiplied by its 1/w, `inv_w[k]`. The sum of the three interpolated
/// channels is then the interpolated 1/w, which fragment_weights() divides out.
inline std::array<ScreenPlane, 3> weight_planes(const std::array<glm::vec2, 3>& p,
                                                const std::array<float, 3>& inv_w,
                                                const std::array<glm::vec3, 3>& corner_bary, bool perspective,
                                                double area) {
    std::array<glm::dvec3, 3> weight;
    for (std::size_t k = 0; k < 3; ++k)
        weight[k] = glm::dvec3(corner_bary[k]) * (perspective ? double(inv_w[k]) : 1.0);
    const glm::dvec2 p0(p[0]);
    const glm::dvec2 e1 = glm::dvec2(p[1]) - p0, e2 = glm::dvec2(p[2]) - p0;
    const double inv_area = 1.0 / area;
    std::array<ScreenPlane, 3> w;
    for (int c = 0; c < 3; ++c)
        w[c] = screen_plane(weight[0][c], weight[1][c], weight[2][c], e1, e2, inv_area);
    return w;
}

/// A fragment's weights from the three interpolated channels: divided by their sum (the
/// interpolated 1/w) when perspective-correct, as they are otherwise.
inline glm::vec3 fragment_weights(glm::vec3 b, bool perspective) {
    return perspective ? b / (b.x + b.y + b.z) : b;
}

/// A triangle on the device made ready for its spans: its corners on the sub-pixel grid
/// and twice its signed area there (negative when counter-clockwise on the screen).
struct ScanSetup {
    std::array<glm::vec2, 3> p;  ///< the corners, snapped
    double area = 0;             ///< signed_double_area(p[0], p[1], p[2])
};

/// The first step of scan_triangle: snaps the corners, finds the area, and builds the edge
/// buffer into `edges`. False, with `edges` untouched, when the triangle produces nothing:
/// a coordinate that is not finite, zero area, or (when culling) a back face.
inline bool setup_scan(const std::array<ScreenVertex, 3>& v, int height, const RasterOptions& options,
                       EdgeBuffer& edges, ScanSetup& out) {
    // [scan_setup]
    std::array<glm::vec2, 3>& p = out.p;
    for (int k = 0; k < 3; ++k) {
        if (!std::isfinite(v[k].x) || !std::isfinite(v[k].y) || !std::isfinite(v[k].depth) ||
            !std::isfinite(v[k].inv_w))
            return false;
        p[k] = {snap(v[k].x, options.subpixel_bits), snap(v[k].y, options.subpixel_bits)};
    }
    out.area = signed_double_area(p[0], p[1], p[2]);
    if (out.area == 0.0 || !std::isfinite(out.area)) return false;
    if (options.cull == CullMode::back && out.area > 0.0) return false;  // clockwise on the screen

    build_edge_buffer(p, height, options.stepping, options.subpixel_bits, edges);
    return true;
    // [scan_setup]
}

/// Scan-converts one device-space triangle and calls `shade(const Fragment&)` for every
/// pixel centre it covers, in rows top to bottom and left to right.
/// `corner_bary[k]` are vertex k's weights on the original (unclipped) triangle, so the
/// fragments' weights always refer to the triangle the mesh stored.
/// Zero-area and (when culling) back-facing triangles produce nothing; so does a triangle
/// with a non-finite coordinate. `edges` is scratch memory, reused between calls.
template <class Shade>
void scan_triangle(const std::array<ScreenVertex, 3>& v, const std::array<glm::vec3, 3>& corner_bary,
                   const Viewport& viewport, const RasterOptions& options, EdgeBuffer& edges,
                   Shade&& shade) {
    ScanSetup setup;
    if (!setup_scan(v, viewport.height, options, edges, setup)) return;
    const std::array<glm::vec2, 3>& p = setup.p;
    const double area = setup.area;

    // Interpolated channels: the depth key, and the barycentric weights (perspective-
    // correct: pre-multiplied by each corner's 1/w, divided out per pixel).
    const bool perspective = options.interpolation == Interpolation::perspective;
    const glm::dvec2 p0(p[0]);
    const ScreenPlane depth = depth_plane(p, {v[0].depth, v[1].depth, v[2].depth}, area);
    const std::array<ScreenPlane, 3> w =
        weight_planes(p, {v[0].inv_w, v[1].inv_w, v[2].inv_w}, corner_bary, perspective, area);
    const float depth_dx = static_cast<float>(depth.dx);
    const glm::vec3 b_dx(w[0].dx, w[1].dx, w[2].dx);

    // [scan_spans]
    for (int y = edges.y_begin; y < edges.y_end; ++y) {
        const Span span = row_span(edges, y, viewport.width);
        if (span.x_begin >= span.x_end) continue;
        // Each row starts from the plane evaluated at its first pixel centre (in double),
        // and each pixel from the row start plus k steps: no error carries from pixel to
        // pixel or from row to row.
        const double rx = span.x_begin + 0.5 - p0.x, ry = y + 0.5 - p0.y;
        const float z0 = static_cast<float>(depth.at(rx, ry));
        const glm::vec3 b0(w[0].at(rx, ry), w[1].at(rx, ry), w[2].at(rx, ry));
        Fragment f;
        f.y = y;
        for (int x = span.x_begin; x < span.x_end; ++x) {
            const float k = static_cast<float>(x - span.x_begin);
            f.x = x;
            f.depth = z0 + depth_dx * k;
            const glm::vec3 b = b0 + b_dx * k;
            f.bary = fragment_weights(b, perspective);
            shade(static_cast<const Fragment&>(f));
        }
    }
    // [scan_spans]
}

/// What became of a triangle in the triangle stage: the stage that dropped it, or drawn.
enum class TriangleFate {
    clipped_away,  ///< entirely outside the near or far plane (chapter 03)
    degenerate,    ///< zero or non-finite area on the device, after sub-pixel snapping
    culled,        ///< a back face, dropped (CullMode::back)
    drawn,         ///< scan-converted
};

/// The triangle stage's answer for one triangle. Being cut is not a fate of its own: a
/// triangle cut by the near or far plane goes on, and may still be degenerate or culled.
struct TriangleOutcome {
    TriangleFate fate = TriangleFate::clipped_away;  ///< what became of it
    bool cut = false;  ///< clipping changed it (cut by the near or far plane), see was_cut()
};

/// A triangle clipped and projected: a convex polygon of 3 to 5 device vertices, drawn as
/// a fan of triangles about its first corner.
struct ScreenPolygon {
    std::array<ScreenVertex, 5> vertex;  ///< the first `count` are valid, in order
    std::array<glm::vec3, 5> bary;       ///< per vertex: its weights on the original triangle
    int count = 0;                       ///< 3 to 5 when drawn, else 0
};

/// The deciding half of the triangle stage: clips a clip-space triangle (chapter 03),
/// projects what is left to the device, and finds its area after snapping, which says
/// whether it is degenerate or, when culling, a back face. When the fate is drawn, `out`
/// holds the polygon for scan_polygon(); otherwise its count is 0.
TriangleOutcome clip_project_cull(const std::array<glm::vec4, 3>& clip, ProjectionKind kind,
                                  const Viewport& viewport, const RasterOptions& options,
                                  ScreenPolygon& out);

/// The same for clip coordinates made by `projection`, whose near and far planes then cut
/// far-off triangles exactly (clip_triangle(clip, projection)): what render() and the fast
/// renderer call.
TriangleOutcome clip_project_cull(const std::array<glm::vec4, 3>& clip, const Projection& projection,
                                  const Viewport& viewport, const RasterOptions& options,
                                  ScreenPolygon& out);

/// Calls `piece(vertices, bary)` for each triangle of the polygon's fan, with its three
/// device vertices and their weights on the original triangle.
template <class Piece>
void for_each_fan_triangle(const ScreenPolygon& polygon, Piece&& piece) {
    for (int k = 1; k + 1 < polygon.count; ++k)
        piece(std::array<ScreenVertex, 3>{polygon.vertex[0], polygon.vertex[k], polygon.vertex[k + 1]},
              std::array<glm::vec3, 3>{polygon.bary[0], polygon.bary[k], polygon.bary[k + 1]});
}

/// The drawing half of the triangle stage: scan-converts each triangle of the polygon's
/// fan, calling `shade(const Fragment&)` for every covered pixel centre.
template <class Shade>
void scan_polygon(const ScreenPolygon& polygon, const Viewport& viewport, const RasterOptions& options,
                  EdgeBuffer& edges, Shade&& shade) {
    for_each_fan_triangle(polygon, [&](const std::array<ScreenVertex, 3>& v,
                                       const std::array<glm::vec3, 3>& bary) {
        scan_triangle(v, bary, viewport, options, edges, shade);
    });
}

/// The triangle stage: clips a clip-space triangle, projects what is left to the device,
/// drops it when degenerate or (when culling) a back face, and otherwise scan-converts it
/// as a fan of triangles, calling `shade(const Fragment&)` for every covered pixel centre.
/// The fragments' weights refer to the triangle as given, wherever it was cut. Returns what
/// became of the triangle.
template <class Shade>
TriangleOutcome draw_triangle(const std::array<glm::vec4, 3>& clip, ProjectionKind kind,
                              const Viewport& viewport, const RasterOptions& options, EdgeBuffer& edges,
                              Shade&& shade) {
    // [draw_triangle]
    ScreenPolygon polygon;
    const TriangleOutcome outcome = clip_project_cull(clip, kind, viewport, options, polygon);
    if (outcome.fate == TriangleFate::drawn) scan_polygon(polygon, viewport, options, edges, shade);
    return outcome;
    // [draw_triangle]
}

/// How many triangles met each fate in the triangle stage (the names of RenderStats').
struct TriangleCounts {
    long long clipped_away = 0;  ///< entirely outside the near or far plane
    long long clipped_cut = 0;   ///< cut by the near or far plane (whatever their fate)
    long long degenerate = 0;    ///< zero area on the device
    long long culled = 0;        ///< back faces dropped
    long long drawn = 0;         ///< scan-converted

    /// Counts one triangle.
    void add(const TriangleOutcome& outcome) {
        clipped_cut += outcome.cut;
        switch (outcome.fate) {
            case TriangleFate::clipped_away: ++clipped_away; break;
            case TriangleFate::degenerate: ++degenerate; break;
            case TriangleFate::culled: ++culled; break;
            case TriangleFate::drawn: ++drawn; break;
        }
    }
};

}  // namespace motor
