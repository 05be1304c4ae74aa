#pragma once
/// \file controls.hpp
/// \brief The keys of chapter 08's program, offline (`--keys`) and in its window
/// (`--window`): the report's 1, 2, 3, R and B (section 8: a View, press_keys) and the
/// three Motor adds, M (material), S (shading) and T (texture interpolation).
///
/// Both paths play the same keys through the same functions, so a window that has been
/// sent "2RBM" shows what `--keys 2RBM` writes to a PNG: that is what the window's test
/// (tests/gui/) compares, key by key.

#include <optional>
#include <string>

#include "motor/raster.hpp"
#include "motor/report.hpp"
#include "motor/scene.hpp"
#include "motor/shading.hpp"

namespace motor {

/// What the report's keys change (report section 8): which camera looks, how far the
/// objects have turned about the vertical axis, whether the blue light is on.
struct View {
    int camera = 0;       ///< index into Scene::cameras
    float turn_y = 0.0f;  ///< degrees, added to every object's turn
    bool blue_on = true;  ///< the light named "blue"
};

/// The degrees one press of R turns the objects: the report's step (report.hpp).
inline constexpr float key_turn_degrees = ReportScene{}.rotation_step_degrees;

/// The view a scene starts in: camera 1, no turn, the blue light as the file says.
View initial_view(const Scene& scene);

/// Plays key presses in order: '1', '2', '3' choose a camera, 'R' (or 'r') turns the
/// objects 30° about y, 'B' (or 'b') toggles the blue light. Throws motor::Error naming any
/// other character, a camera the scene does not have, or B in a scene with no blue light.
void press_keys(View& view, const std::string& keys, const Scene& scene);

/// Sets every object's turn to `view.turn_y` and the light named "blue" on or off (a
/// scene without one is left as it is).
void apply_view(Scene& scene, const View& view);

/// Everything the keys change. The report's part is a View; the rest are settings the
/// scene file gives and that the keys M, S and T switch.
struct Controls {
    View view;                    ///< camera, turn, blue light (1, 2, 3, R, B)
    std::optional<int> material;  ///< index into Scene::materials for every object once M was pressed
    ShadingMode shading = ShadingMode::phong;                  ///< S: flat → Gouraud → Phong → flat
    Interpolation interpolation = Interpolation::perspective;  ///< T: perspective ↔ affine
};

/// What a key press asks of the renderer.
enum class KeyEffect {
    none,     ///< nothing changed (a key that is not a control)
    redraw,   ///< the geometry or the shading changed: rasterise again
    relight,  ///< only a light changed: shading again from the last frame's visibility is enough
    quit,     ///< Q or Esc (only in the window; `--keys` refuses them)
};

/// The controls a scene starts with: initial_view(), the scene's shading and interpolation,
/// each object's own material.
Controls initial_controls(const Scene& scene);

/// One key press: '1', '2', '3', 'R', 'B' as press_keys(); 'M' gives every object the next
/// material of the scene (after the first object's); 'S' the next shading mode; 'T' the other
/// interpolation; 'Q' quits. Letters in either case. Any other character returns none.
/// Throws motor::Error (as press_keys) for a camera or a blue light the scene does not have.
KeyEffect press_control(Controls& controls, char key, const Scene& scene);

/// Plays `keys` in order, as `--keys` does: the report's keys and M, S, T. Throws
/// motor::Error naming the key and its place in the sequence for any other character
/// (Q too: there is nothing to quit offline), a missing camera or a missing blue light.
void play_controls(Controls& controls, const std::string& keys, const Scene& scene);

/// Puts the controls into the scene: apply_view(), then the material (when M was pressed),
/// the shading and the interpolation.
void apply_controls(Scene& scene, const Controls& controls);

/// The state as short lines for the window's overlay: camera, material, shading and
/// interpolation, lights, `frame_line` (the last frame's time) when not empty, and the keys.
std::string describe_controls(const Scene& scene, const Controls& controls, const std::string& frame_line);

}  // namespace motor
