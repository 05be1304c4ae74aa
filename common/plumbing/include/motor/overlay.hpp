#pragma once
/// \file overlay.hpp
/// \brief Text drawn over a rendered image: the window's overlay (chapter 08, `--window`),
/// in stb_easy_font's bitmap font (libstb-dev), on a darkened box so it reads on any scene.

#include <string>

#include "motor/image.hpp"

namespace motor {

/// Where an overlay was drawn: the box it darkened, in pixels (x0, y0 inclusive; x1, y1
/// exclusive), clipped to the image. Every pixel outside it is left as it was.
struct OverlayBox {
    int x0 = 0;  ///< left column
    int y0 = 0;  ///< top row
    int x1 = 0;  ///< one past the right column
    int y1 = 0;  ///< one past the bottom row
};

/// Draws `text` (lines separated by '\n', ASCII) in white at the top-left corner of
/// `image`, each font pixel `scale` × `scale` image pixels (scale ≥ 1), over a box whose
/// pixels are darkened to a quarter. Returns the box.
OverlayBox draw_overlay(Image& image, const std::string& text, int scale = 1);

}  // namespace motor
