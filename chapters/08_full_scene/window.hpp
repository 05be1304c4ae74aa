#pragma once
/// \file window.hpp
/// \brief Chapter 08's interactive window (`--window`, `make view`): the report's program
/// of section 8 and Fig. 7, on SDL2. Built only when CMake finds SDL2; otherwise
/// run_window() says so.

#include <string>

#include "motor/controls.hpp"
#include "motor/scene.hpp"

namespace chapter08 {

/// What the window is asked for on the command line.
struct WindowOptions {
    bool overlay = true;  ///< draw the state and the last frame's time over the image (`--overlay on|off`)
    /// Where P writes its screenshots (`--out`: a folder, or beside a `.png` named there).
    std::string screenshots = "out/chapter-08";
};

/// True when the program was built with SDL2, so that run_window() can open a window.
bool window_available();

/// Opens a window of the scene's size on `scene` (prepared, with `controls` applied) and
/// runs until Q, Esc or the window is closed. Renders with render_fast() at the window's
/// size in pixels, only when a key, the mouse or a resize changed something (a key that
/// changes nothing, such as the camera already looking, draws nothing); B re-shades the
/// last frame (reshade()) without rasterising. A drag with the left button orbits, the
/// wheel zooms (controls.hpp: Orbit), P writes the frame shown to a numbered PNG in
/// `options.screenshots`. Prints one line for each frame it shows and for each screenshot.
/// Throws motor::Error when there is no display, or "--window: built without SDL2" (see
/// window_available()).
void run_window(motor::Scene& scene, motor::Controls controls, const WindowOptions& options);

}  // namespace chapter08
