#pragma once
// What the fast renderer's tests share: drawing a scene both ways and comparing frames bit
// for bit.

#include <bit>
#include <cstdint>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "motor/fast_render.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "test_support.hpp"

namespace motor::test {

/// render() of `scene` from `camera` into a fresh width × height target.
inline Framebuffer plain_frame(const Scene& scene, int camera, const RenderOptions& options, int width,
                               int height) {
    Framebuffer target(width, height);
    render(scene, camera, options, target);
    return target;
}

/// render_fast() of the same.
inline Framebuffer fast_frame(const FastScene& scene, int camera, const RenderOptions& options, int width,
                              int height, const FastOptions& fast = {}, FastFrame* frame = nullptr,
                              RenderStats* stats = nullptr) {
    Framebuffer target(width, height);
    const RenderStats s = render_fast(scene, camera, options, target, fast, frame);
    if (stats) *stats = s;
    return target;
}

/// Options that keep the frame's visibility buffer (for reshade(), object_at(), triangle_at()).
inline FastOptions keeping(FastOptions fast = {}) {
    fast.keep_visibility = true;
    return fast;
}

/// render_fast() into an 8-bit image.
inline Image fast_image(const FastScene& scene, int camera, const RenderOptions& options, int width, int height,
                        const FastOptions& fast = {}, FastFrame* frame = nullptr) {
    Image target(width, height);
    render_fast(scene, camera, options, target, fast, frame);
    return target;
}

/// Equal pixel for pixel, with the first difference.
inline ::testing::AssertionResult same_pixels(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height)
        return ::testing::AssertionFailure() << "sizes differ: " << a.width << "x" << a.height << " and "
                                             << b.width << "x" << b.height;
    long long differ = 0;
    std::string first;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        if (a.pixels[i] == b.pixels[i]) continue;
        if (differ++ == 0) {
            std::ostringstream out;
            out << " (first at x " << i % static_cast<std::size_t>(a.width) << ", y "
                << i / static_cast<std::size_t>(a.width) << ": " << int(a.pixels[i].r) << " " << int(a.pixels[i].g)
                << " " << int(a.pixels[i].b) << " vs " << int(b.pixels[i].r) << " " << int(b.pixels[i].g) << " "
                << int(b.pixels[i].b) << ")";
            first = out.str();
        }
    }
    if (differ == 0) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << differ << " pixels differ" << first;
}

/// Equal bit for bit: every colour channel and every depth key, compared as the bits of the
/// floats (so +0 and −0, or two NaNs of different payloads, would count as different).
inline ::testing::AssertionResult same_bits(const Framebuffer& a, const Framebuffer& b) {
    if (a.width != b.width || a.height != b.height)
        return ::testing::AssertionFailure() << "sizes differ: " << a.width << "x" << a.height << " and "
                                             << b.width << "x" << b.height;
    long long colour = 0, depth = 0;
    std::string first;
    for (std::size_t i = 0; i < a.color.size(); ++i) {
        bool differs = false;
        for (int c = 0; c < 3; ++c)
            differs = differs || std::bit_cast<std::uint32_t>(a.color[i][c]) != std::bit_cast<std::uint32_t>(b.color[i][c]);
        colour += differs;
        const bool depth_differs = std::bit_cast<std::uint32_t>(a.depth[i]) != std::bit_cast<std::uint32_t>(b.depth[i]);
        depth += depth_differs;
        if ((differs || depth_differs) && first.empty()) {
            std::ostringstream out;
            out << " (first at x " << i % static_cast<std::size_t>(a.width) << ", y "
                << i / static_cast<std::size_t>(a.width) << ": colour " << a.color[i].x << " " << a.color[i].y << " "
                << a.color[i].z << " vs " << b.color[i].x << " " << b.color[i].y << " " << b.color[i].z
                << ", depth " << a.depth[i] << " vs " << b.depth[i] << ")";
            first = out.str();
        }
    }
    if (colour == 0 && depth == 0) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << colour << " colours and " << depth << " depths differ" << first;
}

/// Pixels with something drawn.
inline long long covered_pixels(const Framebuffer& f) {
    long long n = 0;
    for (const float d : f.depth) n += d != -std::numeric_limits<float>::infinity();
    return n;
}

}  // namespace motor::test
