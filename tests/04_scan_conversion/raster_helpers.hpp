#pragma once
// What the chapter 04 suites share: drawing device-space triangles into a count buffer, and
// an independent brute-force coverage oracle in exact integer arithmetic.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec2.hpp>

#include "motor/raster.hpp"
#include "test_message.hpp"

namespace ch04 {

using Pixel = std::pair<int, int>;  // (x, y)
using Tri = std::array<glm::vec2, 3>;

/// Uniform in [lo, hi) from the raw 32-bit output of mt19937, whose sequence the standard
/// fixes (the std distributions are not the same on every library).
inline double uniform(std::mt19937& rng, double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0);
}

/// The snapping of the scan converter, redone in double: nearest multiple of 2^-bits.
inline double snap_d(double v, int bits) {
    if (bits < 0) return v;
    const double s = std::ldexp(1.0, bits);
    return std::round(v * s) / s;
}

/// A device triangle as scan_triangle takes it (depth 1, 1/w 1).
inline std::array<motor::ScreenVertex, 3> screen(const Tri& t) {
    std::array<motor::ScreenVertex, 3> v;
    for (int k = 0; k < 3; ++k) v[k] = {t[k].x, t[k].y, 1.0f, 1.0f};
    return v;
}

inline const std::array<glm::vec3, 3> unit_bary{glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)};

/// Scan-converts `t` on a w × h device; adds 1 to `hits` for each fragment. Returns false if
/// a fragment fell outside the device (which must never happen).
inline bool add_hits(const Tri& t, int w, int h, std::vector<int>& hits, const motor::RasterOptions& options = {}) {
    motor::EdgeBuffer edges;
    bool inside = true;
    motor::scan_triangle(screen(t), unit_bary, motor::Viewport{w, h}, options, edges, [&](const motor::Fragment& f) {
        if (f.x < 0 || f.y < 0 || f.x >= w || f.y >= h) {
            inside = false;
            return;
        }
        ++hits[static_cast<std::size_t>(f.y) * w + f.x];
    });
    return inside;
}

/// The pixels scan_triangle covers for `t`, as a w × h mask.
inline std::vector<char> covered_mask(const Tri& t, int w, int h, const motor::RasterOptions& options = {}) {
    std::vector<char> m(static_cast<std::size_t>(w) * h, 0);
    motor::EdgeBuffer edges;
    motor::scan_triangle(screen(t), unit_bary, motor::Viewport{w, h}, options, edges,
                         [&](const motor::Fragment& f) { m[static_cast<std::size_t>(f.y) * w + f.x] = 1; });
    return m;
}

/// The pixels scan_triangle covers for `t`.
inline std::set<Pixel> covered(const Tri& t, int w, int h, const motor::RasterOptions& options = {}) {
    std::set<Pixel> s;
    motor::EdgeBuffer edges;
    motor::scan_triangle(screen(t), unit_bary, motor::Viewport{w, h}, options, edges,
                         [&](const motor::Fragment& f) { s.insert({f.x, f.y}); });
    return s;
}

/// The oracle: the top-left rule written as edge functions, brute force over every pixel,
/// in exact 64-bit integers on the snapped vertices. A centre p is covered when it is
/// strictly inside after an infinitesimal push p + (ε, ε²): each edge function E (positive
/// inside) must satisfy E > 0, or E = 0 and ∂E/∂x > 0, or E = ∂E/∂x = 0 and ∂E/∂y > 0.
/// (That is "on a left edge or a top edge counts, on a right or bottom edge does not".)
/// Works for any convex polygon; coordinates must be multiples of 2^-bits within ±2^20 px.
class Oracle {
public:
    Oracle(const std::vector<glm::dvec2>& polygon, int bits) : unit_(std::ldexp(1.0, bits + 1)) {
        for (const glm::dvec2& p : polygon)
            v_.push_back({std::llround(snap_d(p.x, bits) * unit_), std::llround(snap_d(p.y, bits) * unit_)});
        long long area = 0;
        for (std::size_t i = 0; i < v_.size(); ++i) {
            const auto& a = v_[i];
            const auto& b = v_[(i + 1) % v_.size()];
            area += a[0] * b[1] - b[0] * a[1];
        }
        sign_ = area > 0 ? 1 : (area < 0 ? -1 : 0);
    }

    /// Covers pixel (x, y)? `tie` is set when the centre lies exactly on an edge's line.
    bool covers(int x, int y, bool* tie = nullptr) const {
        if (sign_ == 0) return false;
        const long long px = std::llround((x + 0.5) * unit_), py = std::llround((y + 0.5) * unit_);
        for (std::size_t i = 0; i < v_.size(); ++i) {
            const auto& a = v_[i];
            const auto& b = v_[(i + 1) % v_.size()];
            const long long ex = b[0] - a[0], ey = b[1] - a[1];
            // E(p) = (b − a) × (p − a), made positive inside.
            const long long e = sign_ * (ex * (py - a[1]) - ey * (px - a[0]));
            const long long dedx = -sign_ * ey, dedy = sign_ * ex;
            if (e == 0 && tie) *tie = true;
            const bool in = e > 0 || (e == 0 && (dedx > 0 || (dedx == 0 && dedy > 0)));
            if (!in) return false;
        }
        return true;
    }

    /// Every covered pixel of a w × h device.
    std::set<Pixel> pixels(int w, int h, int* ties = nullptr) const {
        std::set<Pixel> s;
        const std::vector<char> m = mask(w, h, ties);
        for (std::size_t i = 0; i < m.size(); ++i)
            if (m[i]) s.insert({static_cast<int>(i % w), static_cast<int>(i / w)});
        return s;
    }

    /// The same as a w × h mask, testing every pixel of the polygon's bounding box (nothing
    /// outside it can be covered); `ties` counts centres exactly on an edge's line.
    std::vector<char> mask(int w, int h, int* ties = nullptr) const {
        std::vector<char> m(static_cast<std::size_t>(w) * h, 0);
        long long x0 = 1LL << 62, y0 = x0, x1 = -x0, y1 = -x0;
        for (const auto& p : v_) {
            x0 = std::min(x0, p[0]), x1 = std::max(x1, p[0]);
            y0 = std::min(y0, p[1]), y1 = std::max(y1, p[1]);
        }
        const auto pixel = [&](long long units, int hi) {
            return static_cast<int>(std::clamp(std::floor(static_cast<double>(units) / unit_), 0.0, double(hi)));
        };
        for (int y = pixel(y0, h); y < std::min(h, pixel(y1, h) + 1); ++y)
            for (int x = pixel(x0, w); x < std::min(w, pixel(x1, w) + 1); ++x) {
                bool tie = false;
                m[static_cast<std::size_t>(y) * w + x] = covers(x, y, &tie);
                if (tie && ties) ++*ties;
            }
        return m;
    }

private:
    double unit_;
    std::vector<std::array<long long, 2>> v_;
    long long sign_ = 0;
};

/// How `seen` differs from `expected`, in words: "covers 15 pixels, expected 15; (4, 4) extra,
/// (0, 0) missing" (the first few of each), for a message.
inline std::string pixels_difference(const std::set<Pixel>& seen, const std::set<Pixel>& expected) {
    std::string text = "covers " + std::to_string(seen.size()) + " pixels, expected " + std::to_string(expected.size());
    const auto list = [&](const std::set<Pixel>& a, const std::set<Pixel>& b, const char* what) {
        int shown = 0, more = 0;
        for (const Pixel& p : a)
            if (!b.count(p)) {
                if (shown++ < 4) text += "; (" + std::to_string(p.first) + ", " + std::to_string(p.second) + ") " + what;
                else ++more;
            }
        if (more) text += " and " + std::to_string(more) + " more " + what;
    };
    list(seen, expected, "extra");
    list(expected, seen, "missing");
    return text;
}

/// A triangle's corners for a message: "(0.00, 0.00), (5.00, 0.00), (5.00, 5.00)".
inline std::string corners_text(const Tri& t) {
    return motor::test::fixed(t[0]) + ", " + motor::test::fixed(t[1]) + ", " + motor::test::fixed(t[2]);
}

/// The words of a test whose subject needs working spans (a depth or culling test).
inline std::string spans_needed() {
    return motor::test::needs("spans from build_edge_buffer() and walk_edge()",
                              "EdgeBuffer.KnownTriangleMatchesHandComputedRows");
}

inline Oracle oracle(const Tri& t, int bits = 8) {
    return Oracle({glm::dvec2(t[0]), glm::dvec2(t[1]), glm::dvec2(t[2])}, bits);
}

}  // namespace ch04
