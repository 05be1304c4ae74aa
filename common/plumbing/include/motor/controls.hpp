#pragma once
/// \file controls.hpp
/// \brief The keys of chapter 08's program, offline (`--keys`) and in its window
/// (`--window`): the report's 1, 2, 3, R and B (section 8, scene.hpp's press_keys) and the
/// three Motor adds, M (material), S (shading) and T (texture interpolation).
///
/// Both paths play the same keys through the same functions, so a window that has been
/// sent "2RBM" shows what `--keys 2RBM` writes to a PNG: that is what the window's test
/// (tests/gui/) compares, key by key.

#include <optional>
#include <string>

#include "motor/raster.hpp"
#include "motor/scene.hpp"
#include "motor/shading.hpp"

namespace motor {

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

/// A shading mode's name as the options spell it: "flat", "gouraud", "phong".
std::string shading_mode_name(ShadingMode mode);

/// The state as short lines for the window's overlay: camera, material, shading and
/// interpolation, lights, `frame_line` (the last frame's time) when not empty, and the keys.
std::string describe_controls(const Scene& scene, const Controls& controls, const std::string& frame_line);

}  // namespace motor
