#pragma once
/// \file window.hpp
/// \brief Chapter 08's interactive window (`--window`, `make view`): the report's program
/// of section 8 and Fig. 7, on SDL2. Built only when CMake finds SDL2; otherwise
/// run_window() says so.

#include "motor/controls.hpp"
#include "motor/scene.hpp"

namespace chapter08 {

/// What the window is asked for on the command line.
struct WindowOptions {
    bool overlay = true;  ///< draw the state and the last frame's time over the image (`--overlay on|off`)
};

/// True when the program was built with SDL2, so that run_window() can open a window.
bool window_available();

/// Opens a window of the scene's size on `scene` (prepared, with `controls` applied) and
/// runs until Q, Esc or the window is closed. Renders with render_fast() at the window's
/// size in pixels, only when a key or a resize changed something (a key that changes
/// nothing, such as the camera already looking, draws nothing); B re-shades the last
/// frame (reshade()) without rasterising. Prints one line for each frame it shows.
/// Throws motor::Error when there is no display, or "--window: built without SDL2" (see
/// window_available()).
void run_window(motor::Scene& scene, motor::Controls controls, const WindowOptions& options);

}  // namespace chapter08
