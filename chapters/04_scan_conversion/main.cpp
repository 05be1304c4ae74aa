// Chapter 04 — Scan conversion. The bunny filled triangle by triangle through the edge
// buffer (report section 4) with the depth test on 1/z (report section 6.4), one colour per
// face so every triangle's pixels show; its depth image; the report's int() buffer against
// the top-left rule on a fan of triangles; and report Fig. 2 drawn from a real buffer.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "motor/assets.hpp"
#include "motor/camera.hpp"
#include "motor/canvas.hpp"
#include "motor/cli.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/mesh.hpp"
#include "motor/obj.hpp"
#include "motor/pipeline.hpp"
#include "motor/projection.hpp"
#include "motor/raster.hpp"
#include "motor/timing.hpp"
#include "motor/svg.hpp"

#include "report_buffer.hpp"

namespace fs = std::filesystem;
using namespace motor;

namespace {

void wrote(const fs::path& path) { std::printf("  wrote %s\n", path.string().c_str()); }

// [face_colour]
/// A colour of its own for each face, from a hash of its index: neighbours get unrelated
/// colours, so the image shows exactly which pixels each triangle won.
glm::vec3 index_colour(std::size_t triangle) {
    std::uint32_t h = static_cast<std::uint32_t>(triangle) * 2654435761u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    const auto channel = [&](int shift) { return 0.2f + 0.8f * static_cast<float>((h >> shift) & 255u) / 255.0f; };
    return {channel(0), channel(8), channel(16)};
}

// [face_colour]

/// The bunny's depth keys as grey: the nearest covered pixel white, the farthest dark grey,
/// linear in 1/z between them; black where nothing was drawn.
Image depth_image(const Framebuffer& fb) {
    float near = -INFINITY, far = INFINITY;
    for (float key : fb.depth)
        if (key != -INFINITY) near = std::max(near, key), far = std::min(far, key);
    Image image(fb.width, fb.height);
    for (int y = 0; y < fb.height; ++y)
        for (int x = 0; x < fb.width; ++x) {
            if (!fb.covered(x, y)) continue;
            const float t = near > far ? (fb.depth[fb.index(x, y)] - far) / (near - far) : 1.0f;
            const std::uint8_t g = to_8bit(0.2f + 0.8f * t);
            image.at(x, y) = {g, g, g};
        }
    return image;
}

/// The fan of the truncation demonstration: `count` triangles around `centre`, their outer
/// corners at irregular angles and radii (a fixed pattern, so the picture never changes).
std::vector<std::array<glm::vec2, 3>> demo_fan(glm::vec2 centre, int count) {
    std::vector<glm::vec2> rim;
    for (int k = 0; k < count; ++k) {
        const double wobble = std::sin(12.9898 * (k + 1)) * 43758.5453;
        const double f = wobble - std::floor(wobble);  // in [0, 1)
        const double angle = 2.0 * std::numbers::pi * (k + 0.35 * f) / count;
        const double radius = 11.0 + 7.0 * f;
        rim.push_back(centre + glm::vec2(radius * std::cos(angle), radius * std::sin(angle)));
    }
    std::vector<std::array<glm::vec2, 3>> fan;
    for (int k = 0; k < count; ++k) fan.push_back({centre, rim[k], rim[(k + 1) % count]});
    return fan;
}

/// True when the point is inside the polygon of the fan's outer corners (crossing count).
bool inside_fan(const std::vector<std::array<glm::vec2, 3>>& fan, double x, double y) {
    bool inside = false;
    for (const auto& t : fan) {
        const glm::dvec2 a(t[1]), b(t[2]);
        if ((a.y > y) != (b.y > y) && x < a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y)) inside = !inside;
    }
    return inside;
}

/// How many times each pixel was hit, zoomed `zoom` times: white nothing, black a gap (a
/// centre inside the fan that nobody covered), blue once, orange twice, red three times or
/// more; grid lines between pixels, the triangles' edges on top.
Image count_image(const std::vector<int>& hits, int w, int h, int zoom,
                  const std::vector<std::array<glm::vec2, 3>>& fan) {
    Image image(w * zoom, h * zoom, {255, 255, 255});
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int n = hits[static_cast<std::size_t>(y) * w + x];
            Rgb8 c{255, 255, 255};
            if (n == 0 && inside_fan(fan, x + 0.5, y + 0.5)) c = {0, 0, 0};
            if (n == 1) c = {150, 195, 245};
            if (n == 2) c = {255, 160, 40};
            if (n >= 3) c = {215, 25, 30};
            for (int j = 0; j < zoom; ++j)
                for (int i = 0; i < zoom; ++i)
                    image.at(x * zoom + i, y * zoom + j) = (i == 0 || j == 0) ? Rgb8{205, 205, 205} : c;
            draw_disc(image, {(x + 0.5f) * zoom, (y + 0.5f) * zoom}, 1.2f, {110, 110, 110});
        }
    for (const auto& t : fan)
        for (int e = 0; e < 3; ++e)
            draw_line(image, t[e] * static_cast<float>(zoom), t[(e + 1) % 3] * static_cast<float>(zoom), {20, 30, 90});
    return image;
}

/// What a count buffer says: pixels hit twice or more, and gaps.
struct CountSummary {
    int multiple = 0;  ///< pixels hit more than once
    int gaps = 0;      ///< centres inside the fan that no triangle covered
    int outside = 0;   ///< pixels covered whose centres are outside the fan
};

CountSummary summarize_counts(const std::vector<int>& hits, int w, int h,
                              const std::vector<std::array<glm::vec2, 3>>& fan) {
    CountSummary s;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int n = hits[static_cast<std::size_t>(y) * w + x];
            const bool in = inside_fan(fan, x + 0.5, y + 0.5);
            s.multiple += n > 1;
            s.gaps += in && n == 0;
            s.outside += !in && n > 0;
        }
    return s;
}

std::string format(const char* pattern, double a, double b = 0, double c = 0, double d = 0) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, pattern, a, b, c, d);
    return buffer;
}

// [fig2]
/// Report Fig. 2 from a real buffer: the pixel grid, the triangle P1 P2 P3 (counter-
/// clockwise on the screen) with its edges a1 a2 a3 and their sides, each row's centre line
/// with the crossings x_left (blue) and x_right (red), and the pixels the spans fill.
Svg edge_buffer_figure(const std::array<glm::vec2, 3>& p, int w, int h) {
    EdgeBuffer buffer;
    build_edge_buffer(p, h, EdgeStepping::direct, 8, buffer);
    const double s = 44, ox = 40, oy = 40;  // drawing units per pixel, origin
    const auto X = [&](double x) { return ox + s * x; };
    const auto Y = [&](double y) { return oy + s * y; };
    Svg svg(ox + s * w + 330, oy + s * h + 70);
    for (int y = buffer.y_begin; y < buffer.y_end; ++y) {
        const Span span = row_span(buffer, y, w);
        for (int x = span.x_begin; x < span.x_end; ++x) svg.rect(X(x), Y(y), s, s, "#cfe3fa");
    }
    for (int x = 0; x <= w; ++x) svg.line(X(x), Y(0), X(x), Y(h), "#bbb");
    for (int y = 0; y <= h; ++y) svg.line(X(0), Y(y), X(w), Y(y), "#bbb");
    for (int y = 0; y < h; ++y) {
        svg.text(X(0) - 8, Y(y + 0.5) + 4, std::to_string(y), 11, "end", "#666");
        for (int x = 0; x < w; ++x) svg.circle(X(x + 0.5), Y(y + 0.5), 1.8, "#999");
    }
    for (int x = 0; x < w; ++x) svg.text(X(x + 0.5), Y(0) - 8, std::to_string(x), 11, "middle", "#666");
    svg.text(X(w) + 6, Y(0) + 4, "x", 13).text(X(0) - 4, Y(h) + 18, "y", 13, "end");

    const bool clockwise = signed_double_area(p[0], p[1], p[2]) > 0.0;
    for (int e = 0; e < 3; ++e) {
        const glm::vec2 a = p[e], b = p[(e + 1) % 3];
        const bool right = (b.y > a.y) == clockwise;
        const std::string colour = right ? "#c0392b" : "#1f5fa8";
        svg.arrow(X(a.x), Y(a.y), X(b.x), Y(b.y), colour, 2);
        const glm::vec2 mid = (a + b) * 0.5f;
        const double nx = (b.y - a.y), ny = -(b.x - a.x), nl = std::hypot(nx, ny);
        const double side = clockwise ? 1.0 : -1.0;  // towards the outside
        svg.text(X(mid.x) + side * 30 * nx / nl, Y(mid.y) + side * 30 * ny / nl + 4,
                 format(right ? "a%.0f right" : "a%.0f left", e + 1), 14, "middle", colour);
        svg.text(X(a.x) + (e == 1 ? -10 : 10), Y(a.y) + (e == 0 ? -6 : 16), format("P%.0f", e + 1), 14,
                 e == 1 ? "end" : "start");
    }
    const double tx = X(w) + 45;
    const std::array<double, 4> column{tx, tx + 50, tx + 125, tx + 200};
    const std::array<const char*, 4> heading{"row", "x_left", "x_right", "pixels"};
    for (int c = 0; c < 4; ++c) svg.text(column[c] + (c == 0 ? 20 : 0), Y(0) + 4, heading[c], 13, c == 0 ? "end" : "start");
    for (int y = buffer.y_begin; y < buffer.y_end; ++y) {
        const int i = y - buffer.y_begin;
        const double xl = buffer.x_left[i], xr = buffer.x_right[i];
        svg.line(X(0), Y(y + 0.5), X(w), Y(y + 0.5), "#888", 1, "stroke-dasharray=\"4 3\"");
        svg.circle(X(xl), Y(y + 0.5), 4.5, "#1f5fa8").circle(X(xr), Y(y + 0.5), 4.5, "#c0392b");
        const Span span = row_span(buffer, y, w);
        const std::string pixels = span.x_begin < span.x_end
                                       ? std::to_string(span.x_begin) + "…" + std::to_string(span.x_end - 1)
                                       : "none";
        svg.text(column[0] + 20, Y(y + 0.5) + 4, std::to_string(y), 13, "end");
        svg.text(column[1], Y(y + 0.5) + 4, format("%.4f", xl), 13, "start", "#1f5fa8");
        svg.text(column[2], Y(y + 0.5) + 4, format("%.4f", xr), 13, "start", "#c0392b");
        svg.text(column[3], Y(y + 0.5) + 4, pixels, 13);
    }
    svg.text(tx, Y(buffer.y_end + 0.5) + 4, "fill: ceil(x_left − ½) … ceil(x_right − ½) − 1", 12, "start", "#444");
    svg.text(X(0), Y(h) + 48,
             "Edge buffer of P1 P2 P3 (counter-clockwise on the screen): a1, a2 go down → left side; "
             "a3 goes up → right side.", 13);
    return svg;
}
// [fig2]

}  // namespace

int main(int argc, char** argv) {
    return run_program("chapter-04", "Chapter 04: scan conversion through the edge buffer, the depth test, Fig. 2.",
                       argc, argv, [](Options& cli) {
        const std::string& assets = cli.assets();
        const std::string& out_name = cli.text("out", "DIR", "out/chapter-04", "the folder the pictures go to");
        const std::string& mesh_name = cli.text("mesh", "FILE", "meshes/bunny.obj", "the OBJ to fill");
        const auto& [width, height] = cli.size("size", {400, 400}, "the device");
        const int& frames = cli.integer("frames", 15, 1, 1000, "frames the scan conversion is timed over; the median is printed");
        const bool& cull = cli.on_off("cull", true, "cull back faces");
        const std::string& stepping = cli.choice("stepping", "direct", {"direct", "incremental"},
                                                 "edges evaluated at each row, or stepped");
        const int& subpixel = cli.integer("subpixel", 8, -1, max_subpixel_bits,
                                          "bits of sub-pixel snapping; -1 turns snapping off");
        cli.parse();
        const fs::path out = out_name;
        RasterOptions options;
        options.cull = cull ? CullMode::back : CullMode::none;
        options.stepping = stepping == "direct" ? EdgeStepping::direct : EdgeStepping::incremental;
        options.subpixel_bits = subpixel;
        std::printf("chapter-04: scan conversion of %s at %dx%d, camera 1\n", mesh_name.c_str(), width, height);

        Stopwatch clock;
        Mesh mesh = load_obj(find_asset(mesh_name, assets));
        normalize_to_unit_radius(mesh, 1.0f);
        report_stage("load + normalise", clock.ms(),
                     std::to_string(mesh.positions.size()) + " positions, " +
                         std::to_string(mesh.triangles.size()) + " triangles");

        std::vector<glm::vec3> colour(mesh.triangles.size());
        for (std::size_t t = 0; t < colour.size(); ++t)
            colour[t] = index_colour(t);

        // [transform]
        const float aspect = static_cast<float>(width) / static_cast<float>(height);
        const glm::mat4 world_to_clip =
            projection_matrix(perspective_fov(60.0f, aspect, 0.1f, 100.0f)) * report_camera(1);
        std::vector<double> transform_ms;
        std::vector<glm::vec4> clip;
        for (int f = 0; f < frames; ++f) {
            clock.restart();
            clip = transform_positions(mesh, world_to_clip);
            transform_ms.push_back(clock.ms());
        }
        // [transform]
        report_stage("transform", summarize(transform_ms).median_ms,
                     std::to_string(clip.size()) + " positions to clip space (median of " +
                         std::to_string(frames) + ")");

        // [scan_bunny]
        const Viewport viewport{width, height};
        Framebuffer fb(width, height);
        std::vector<double> scan_ms;
        long long fragments = 0;
        for (int f = 0; f < frames; ++f) {
            fb.clear();
            fragments = 0;
            clock.restart();
            draw_mesh(mesh, clip, ProjectionKind::perspective, viewport, options,
                      [&](int t, const Fragment& fragment) {
                          ++fragments;
                          if (fb.depth_test(fragment.x, fragment.y, fragment.depth))
                              fb.color[fb.index(fragment.x, fragment.y)] = colour[t];
                      });
            scan_ms.push_back(clock.ms());
        }
        // [scan_bunny]
        long long covered = 0;
        for (float key : fb.depth) covered += key != -INFINITY;
        const Timing scan = summarize(scan_ms);
        report_stage("scan conversion", scan.median_ms,
                     format("median of %.0f frames (min %.3f, max %.3f ms); ", frames, scan.min_ms, scan.max_ms) +
                         std::to_string(fragments) + " fragments, " + std::to_string(covered) + " pixels covered");

        // The report's buffer against the top-left rule, on one fan of triangles.
        clock.restart();
        const int demo = 48, zoom = 11;
        const auto fan = demo_fan({24.5f, 23.5f}, 18);
        std::vector<int> report_hits(demo * demo, 0), rule_hits(demo * demo, 0);
        EdgeBuffer edges;
        for (const auto& t : fan) {
            chapter04::report_fill(t, demo, demo, [&](int x, int y) { ++report_hits[y * demo + x]; });
            std::array<ScreenVertex, 3> v;
            for (int k = 0; k < 3; ++k) v[k] = {t[k].x, t[k].y, 1.0f, 1.0f};
            scan_triangle(v, {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)}, {demo, demo},
                          RasterOptions{}, edges, [&](const Fragment& f) { ++rule_hits[f.y * demo + f.x]; });
        }
        const CountSummary by_report = summarize_counts(report_hits, demo, demo, fan);
        const CountSummary by_rule = summarize_counts(rule_hits, demo, demo, fan);
        report_stage("truncation demo", clock.ms(),
                     format("report int(): %.0f pixels hit twice or more, %.0f gaps, %.0f outside; ",
                            by_report.multiple, by_report.gaps, by_report.outside) +
                         format("top-left rule: %.0f, %.0f, %.0f", by_rule.multiple, by_rule.gaps, by_rule.outside));

        clock.restart();
        write_png(fb.to_image(), out / "bunny_flat.png");
        wrote(out / "bunny_flat.png");
        write_png(depth_image(fb), out / "bunny_depth.png");
        wrote(out / "bunny_depth.png");
        write_png(count_image(report_hits, demo, demo, zoom, fan), out / "report_truncation_gaps.png");
        wrote(out / "report_truncation_gaps.png");
        write_png(count_image(rule_hits, demo, demo, zoom, fan), out / "top_left_rule.png");
        wrote(out / "top_left_rule.png");
        edge_buffer_figure({glm::vec2(4.625f, 0.75f), glm::vec2(1.25f, 6.25f), glm::vec2(9.375f, 8.5f)}, 11, 10)
            .save(out / "fig2_edge_buffer.svg");
        wrote(out / "fig2_edge_buffer.svg");
        report_stage("write", clock.ms(), "4 PNG, 1 SVG");
    });
}
