#pragma once
/// \file canvas.hpp
/// \brief Points and lines on an Image, for the figures (wireframes, vertex plots).

#include <glm/vec2.hpp>

#include "motor/image.hpp"

namespace motor {

/// Draws a line from a to b (device pixels) one pixel wide, with Bresenham's algorithm;
/// the parts outside the image are skipped, non-finite end points draw nothing.
void draw_line(Image& image, glm::vec2 a, glm::vec2 b, Rgb8 color);

/// Fills the pixels whose centres lie within `radius` of `centre`.
void draw_disc(Image& image, glm::vec2 centre, float radius, Rgb8 color);

}  // namespace motor
