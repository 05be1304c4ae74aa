#include "motor/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

// stb_easy_font is C written for brevity; its warnings are not Motor's to fix.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace motor {

namespace {

/// One vertex of stb_easy_font's output: x, y, z and an RGBA colour.
struct FontVertex {
    float x, y, z;
    unsigned char rgba[4];
};
static_assert(sizeof(FontVertex) == 16, "stb_easy_font writes 16-byte vertices");

/// Fills the image pixels of an axis-aligned rectangle given in font pixels.
void fill(Image& image, float x0, float y0, float x1, float y1, int scale, Rgb8 color) {
    const int c0 = std::max(0, static_cast<int>(std::lround(x0 * scale)));
    const int r0 = std::max(0, static_cast<int>(std::lround(y0 * scale)));
    const int c1 = std::min(image.width, static_cast<int>(std::lround(x1 * scale)));
    const int r1 = std::min(image.height, static_cast<int>(std::lround(y1 * scale)));
    for (int y = r0; y < r1; ++y)
        for (int x = c0; x < c1; ++x) image.at(x, y) = color;
}

}  // namespace

OverlayBox draw_overlay(Image& image, const std::string& text, int scale) {
    scale = std::max(scale, 1);
    // stb_easy_font takes a mutable char* and ends at '\0'.
    std::vector<char> chars(text.begin(), text.end());
    chars.push_back('\0');
    const int margin = 4;  // font pixels around the text
    const int width = stb_easy_font_width(chars.data());
    const int height = stb_easy_font_height(chars.data());
    OverlayBox box{0, 0, std::min(image.width, (width + 2 * margin) * scale),
                   std::min(image.height, (height + 2 * margin) * scale)};
    for (int y = box.y0; y < box.y1; ++y)
        for (int x = box.x0; x < box.x1; ++x) {
            Rgb8& p = image.at(x, y);
            p = {static_cast<std::uint8_t>(p.r / 4), static_cast<std::uint8_t>(p.g / 4),
                 static_cast<std::uint8_t>(p.b / 4)};
        }
    // About 270 bytes a character on average, says stb_easy_font; room for 16 quads (64 bytes each).
    std::vector<FontVertex> quads(4 * 16 * (chars.size() + 1));
    const int count = stb_easy_font_print(static_cast<float>(margin), static_cast<float>(margin), chars.data(),
                                          nullptr, quads.data(),
                                          static_cast<int>(quads.size() * sizeof(FontVertex)));
    for (int q = 0; q < count; ++q) {
        const FontVertex* v = &quads[4 * static_cast<std::size_t>(q)];
        const float x0 = std::min({v[0].x, v[1].x, v[2].x, v[3].x}), x1 = std::max({v[0].x, v[1].x, v[2].x, v[3].x});
        const float y0 = std::min({v[0].y, v[1].y, v[2].y, v[3].y}), y1 = std::max({v[0].y, v[1].y, v[2].y, v[3].y});
        fill(image, x0, y0, x1, y1, scale, {255, 255, 255});
    }
    return box;
}

}  // namespace motor
