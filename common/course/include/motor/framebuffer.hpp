#pragma once
/// \file framebuffer.hpp
/// \brief Colour and 1/z depth per pixel, and its conversion to an 8-bit image.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <glm/vec3.hpp>

#include "motor/error.hpp"
#include "motor/image.hpp"

namespace motor {

/// The render target: linear RGB colour in [0, 1] and a depth key per pixel.
/// Depth keys grow towards the eye (1/z), so a fragment is kept when its key is greater.
struct Framebuffer {
    int width = 0;                  ///< pixels per row
    int height = 0;                 ///< rows
    std::vector<glm::vec3> color;   ///< row-major, top row first
    std::vector<float> depth;       ///< depth key per pixel; −∞ where nothing was drawn

    Framebuffer() = default;
    /// A width × height target cleared to black and to "nothing drawn".
    /// Throws motor::Error unless both sizes are in 1 … 16384.
    Framebuffer(int width, int height);

    /// Clears colour to `background` and depth to "nothing drawn".
    void clear(const glm::vec3& background = glm::vec3(0.0f));

    /// The index of pixel (x, y) in `color` and `depth`.
    std::size_t index(int x, int y) const {
        return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
    }

    /// The depth test of report section 6.4: true, and the key stored, when `key` is nearer
    /// than what pixel (x, y) holds.
    bool depth_test(int x, int y, float key) {
        // BEGIN SOLUTION chapter-04
        float& stored = depth[index(x, y)];
        if (!(key > stored)) return false;  // a tie keeps what was drawn first
        stored = key;
        return true;
        // END SOLUTION
    }

    /// True when something was drawn at (x, y).
    bool covered(int x, int y) const {
        return depth[index(x, y)] != -std::numeric_limits<float>::infinity();
    }

    /// The 8-bit image: each channel clamped to [0, 1] and rounded to nearest (NaN → 0).
    Image to_image() const;
};

/// Converts one linear channel value to 8 bits: clamp to [0, 1], round to nearest, NaN → 0.
/// Inline, so that the fast renderer's write-out loop calls it on every pixel of its tiles.
inline std::uint8_t to_8bit(float value) {
    if (!(value > 0.0f)) return 0;  // also catches NaN
    if (value >= 1.0f) return 255;
    return static_cast<std::uint8_t>(value * 255.0f + 0.5f);
}

}  // namespace motor
