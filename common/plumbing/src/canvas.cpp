#include "motor/canvas.hpp"

#include <cmath>
#include <cstdlib>

namespace motor {

void draw_line(Image& image, glm::vec2 a, glm::vec2 b, Rgb8 color) {
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y))
        return;
    // Lines far outside the image would take long to walk: give up on them.
    const float limit = 1e5f;
    if (std::abs(a.x) > limit || std::abs(a.y) > limit || std::abs(b.x) > limit || std::abs(b.y) > limit)
        return;
    int x0 = static_cast<int>(std::floor(a.x)), y0 = static_cast<int>(std::floor(a.y));
    const int x1 = static_cast<int>(std::floor(b.x)), y1 = static_cast<int>(std::floor(b.y));
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int error = dx + dy;
    for (;;) {
        if (image.contains(x0, y0)) image.at(x0, y0) = color;
        if (x0 == x1 && y0 == y1) break;
        const int e2 = 2 * error;
        if (e2 >= dy) { error += dy; x0 += sx; }
        if (e2 <= dx) { error += dx; y0 += sy; }
    }
}

void draw_disc(Image& image, glm::vec2 centre, float radius, Rgb8 color) {
    if (!std::isfinite(centre.x) || !std::isfinite(centre.y) || !(radius > 0)) return;
    const int x_lo = static_cast<int>(std::floor(centre.x - radius)), x_hi = static_cast<int>(std::ceil(centre.x + radius));
    const int y_lo = static_cast<int>(std::floor(centre.y - radius)), y_hi = static_cast<int>(std::ceil(centre.y + radius));
    for (int y = std::max(y_lo, 0); y <= y_hi && y < image.height; ++y)
        for (int x = std::max(x_lo, 0); x <= x_hi && x < image.width; ++x) {
            const float ex = x + 0.5f - centre.x, ey = y + 0.5f - centre.y;
            if (ex * ex + ey * ey <= radius * radius) image.at(x, y) = color;
        }
}

}  // namespace motor
