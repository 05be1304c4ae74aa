#include "motor/framebuffer.hpp"

#include <algorithm>
#include <string>

#include "motor/error.hpp"

namespace motor {

namespace {
/// The pixel count of a width × height target; refuses sizes that are not a picture.
std::size_t checked_pixels(int width, int height) {
    if (width < 1 || height < 1 || width > 16384 || height > 16384)
        throw Error("", "framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                            " is not in 1x1 ... 16384x16384");
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
}
}  // namespace

Framebuffer::Framebuffer(int width_, int height_)
    : width(width_), height(height_), color(checked_pixels(width_, height_)), depth(color.size()) {
    clear();
}

void Framebuffer::clear(const glm::vec3& background) {
    // BEGIN SOLUTION chapter-04
    std::fill(color.begin(), color.end(), background);
    std::fill(depth.begin(), depth.end(), -std::numeric_limits<float>::infinity());
    // END SOLUTION
}

Image Framebuffer::to_image() const {
    Image image(width, height);
    for (std::size_t i = 0; i < color.size(); ++i)
        image.pixels[i] = {to_8bit(color[i].r), to_8bit(color[i].g), to_8bit(color[i].b)};
    return image;
}

}  // namespace motor
