#pragma once
/// \file controls.hpp
/// \brief The keys of chapter 08's program, offline (`--keys`) and in its window
/// (`--window`): the report's 1, 2, 3, R and B (section 8: a View, press_keys), the
/// three Motor adds, M (material), S (shading) and T (texture interpolation), and the
/// mouse's orbit: a drag, spelt `(dx,dy)`, and the wheel's notches, `+` and `-`.
///
/// Both paths play the same keys through the same functions, so a window that has been
/// sent "2RBM", dragged 40 pixels right and zoomed in twice shows what
/// `--keys "2RBM(40,0)++"` writes to a PNG: that is what the window's test (tests/gui/)
/// compares, step by step.

#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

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

/// The mouse's change to the camera that looks (Motor's): the meshes turned about their
/// centre and the camera moved towards it or away. All zero is the camera as the scene
/// file has it; 1, 2 and 3 come back to that.
struct Orbit {
    /// Degrees the meshes turn about the vertical through their centre (z towards x: a drag
    /// to the right turns the side facing the camera to the right, the camera going left).
    float azimuth = 0.0f;
    /// Degrees they tilt about the camera's horizontal axis through the centre, within
    /// ±max_orbit_elevation (a drag down tilts their top towards the camera: it looks from higher).
    float elevation = 0.0f;
    /// Wheel notches towards the centre (negative: away), within ±max_zoom_notches.
    int zoom = 0;
    /// Equal in every field.
    bool operator==(const Orbit&) const = default;
};

/// A drag turns the orbit by this many degrees a pixel, both ways: 400 pixels = 200°.
inline constexpr float orbit_degrees_per_pixel = 0.5f;
/// The orbit's elevation stays within ± this: the camera at most straight above or below
/// the centre, never over the top (where the picture would turn upside down).
inline constexpr float max_orbit_elevation = 90.0f;
/// The distance to the centre halves every this many notches towards it (2^(-1/4) a notch).
inline constexpr int zoom_notches_per_halving = 4;
/// The zoom stays within ± this many notches: the camera from 1/8 to 8 times its own
/// distance to the centre, so it never reaches the centre nor runs off to infinity.
inline constexpr int max_zoom_notches = 12;

/// `start` dragged by (dx, dy) pixels (x right, y down): azimuth + dx·k and elevation
/// + dy·k degrees with k = orbit_degrees_per_pixel, the elevation clamped. A whole drag is
/// measured from where the button went down, so going back to there gives `start` again.
Orbit dragged(const Orbit& start, int dx, int dy);

/// The factor the distance from the camera to the centre is multiplied by after `notches`
/// towards it: 2^(-notches / zoom_notches_per_halving).
float zoom_factor(int notches);

/// The centre the orbit turns about: the middle of the box around every mesh's vertices
/// as the scene file places them (without the R key's turn); the origin when there are none.
glm::vec3 meshes_centre(const Scene& scene);

/// `world_to_camera` orbited about `centre` (world space): the world turned by the azimuth
/// about the vertical through the centre, tilted by the elevation about the camera's x axis
/// through it, and the centre brought to zoom_factor() times its distance from the eye,
/// seen in the same direction. The matrix itself when `orbit` is all zero, bit for bit.
glm::mat4 orbit_camera(const glm::mat4& world_to_camera, const glm::vec3& centre, const Orbit& orbit);

/// Everything the keys change. The report's part is a View; the orbit is the mouse's; the
/// rest are settings the scene file gives and that the keys M, S and T switch.
struct Controls {
    View view;                    ///< camera, turn, blue light (1, 2, 3, R, B)
    Orbit orbit;                  ///< drag and wheel (or + and -) on the camera that looks
    /// Every camera's matrix as loaded and the meshes' centre: what the orbit starts from,
    /// so that apply_controls() can be called again and again (initial_controls() sets them).
    std::vector<glm::mat4> loaded_cameras;
    glm::vec3 centre{0.0f};       ///< meshes_centre() of the scene as loaded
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

/// The controls a scene starts with: initial_view(), no orbit, the scene's cameras and the
/// meshes' centre, the scene's shading and interpolation, each object's own material.
Controls initial_controls(const Scene& scene);

/// One key press: '1', '2', '3', 'R', 'B' as press_keys(), where 1, 2 and 3 also reset the
/// orbit (to that camera as the file has it, even the one already looking); 'M' gives every
/// object the next material of the scene (after the first object's); 'S' the next shading
/// mode; 'T' the other interpolation; '+' and '-' one wheel notch towards the centre or away
/// (none at the clamp); 'Q' quits. Letters in either case. Any other character returns none.
/// Throws motor::Error (as press_keys) for a camera or a blue light the scene does not have.
KeyEffect press_control(Controls& controls, char key, const Scene& scene);

/// Plays `keys` in order, as `--keys` does: the report's keys, M, S, T, + and -, and drags
/// written `(dx,dy)` in whole pixels (`(40,-10)`: 40 right, 10 up; dragged()). Throws
/// motor::Error naming the key and its place in the sequence for any other character (Q
/// too: there is nothing to quit offline), a drag not written so, a missing camera or a
/// missing blue light.
void play_controls(Controls& controls, const std::string& keys, const Scene& scene);

/// How `--keys` spells a drag by (dx, dy) pixels: "(dx,dy)".
std::string drag_keys(int dx, int dy);

/// Puts the controls into the scene: apply_view(), every camera as loaded with the orbit on
/// the one that looks, then the material (when M was pressed), the shading and the
/// interpolation. The same scene may be given the controls again and again.
void apply_controls(Scene& scene, const Controls& controls);

/// The state as short lines for the window's overlay: camera and orbit, material, shading
/// and interpolation, lights, `frame_line` (the last frame's time) when not empty, and the
/// keys and the mouse's controls.
std::string describe_controls(const Scene& scene, const Controls& controls, const std::string& frame_line);

}  // namespace motor
