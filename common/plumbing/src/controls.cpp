#include "motor/controls.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/vec2.hpp>

#include "motor/enum_names.hpp"
#include "motor/error.hpp"
#include "motor/transform.hpp"

namespace motor {

namespace {

char upper(char key) { return key >= 'a' && key <= 'z' ? static_cast<char>(key - 'a' + 'A') : key; }

bool is_report_key(char key) {
    const char k = upper(key);
    return (k >= '1' && k <= '3') || k == 'R' || k == 'B';
}

/// The longest drag `--keys` takes, in pixels either way: far beyond any screen, and small
/// enough that dx·k stays an exact float.
constexpr int max_drag_pixels = 1'000'000;

/// Reads the drag `(dx,dy)` that starts at keys[at]; returns (dx, dy) and the place just
/// after it, or throws naming the key's place `where`.
std::pair<glm::ivec2, std::size_t> read_drag(const std::string& keys, std::size_t at,
                                             const std::string& where) {
    const std::size_t close = keys.find(')', at);
    const auto bad = [&] {
        const std::string shown =
            keys.substr(at, close == std::string::npos ? std::string::npos : close - at + 1);
        return Error("", where + ": a drag is (dx,dy) in whole pixels within ±" +
                             std::to_string(max_drag_pixels) + ", as (40,-10); got \"" + shown +
                             "\"");
    };
    if (close == std::string::npos) throw bad();
    const char* p = keys.data() + at + 1;
    const char* end = keys.data() + close;
    glm::ivec2 d{0, 0};
    for (int axis = 0; axis < 2; ++axis) {
        if (p < end && *p == '+') throw bad();  // from_chars takes no '+'; say so plainly
        const auto [next, ec] = std::from_chars(p, end, d[axis]);
        if (ec != std::errc() || std::abs(static_cast<long long>(d[axis])) > max_drag_pixels)
            throw bad();
        p = next;
        if (axis == 0) {
            if (p == end || *p != ',') throw bad();
            ++p;
        }
    }
    if (p != end) throw bad();
    return {d, close + 1};
}

}  // namespace

Orbit dragged(const Orbit& start, int dx, int dy) {
    Orbit o = start;
    o.azimuth = start.azimuth + static_cast<float>(dx) * orbit_degrees_per_pixel;
    o.elevation = std::clamp(start.elevation + static_cast<float>(dy) * orbit_degrees_per_pixel,
                             -max_orbit_elevation, max_orbit_elevation);
    return o;
}

float zoom_factor(int notches) {
    return std::exp2(-static_cast<float>(notches) / static_cast<float>(zoom_notches_per_halving));
}

glm::vec3 meshes_centre(const Scene& scene) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const SceneObject& object : scene.objects) {
        const glm::mat4 placed = model_matrix(object.rotation, object.translation);
        for (const glm::vec3& p : object.mesh.positions) {
            const glm::vec3 w(placed * glm::vec4(p, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    }
    return lo.x <= hi.x ? 0.5f * (lo + hi) : glm::vec3(0.0f);
}

glm::mat4 orbit_camera(const glm::mat4& world_to_camera, const glm::vec3& centre,
                       const Orbit& orbit) {
    // All zero is the file's camera exactly: the window without the mouse draws what it drew
    // before.
    if (orbit == Orbit{}) return world_to_camera;
    const glm::vec3 seen(world_to_camera * glm::vec4(centre, 1.0f));  // the centre in camera space
    const glm::mat4 turn = glm::translate(glm::mat4(1.0f), centre) * rotation_y(orbit.azimuth) *
                           glm::translate(glm::mat4(1.0f), -centre);
    const glm::mat4 tilt_and_zoom =
        glm::translate(glm::mat4(1.0f), zoom_factor(orbit.zoom) * seen) *
        rotation_x(orbit.elevation) * glm::translate(glm::mat4(1.0f), -seen);
    return tilt_and_zoom * world_to_camera * turn;
}

View initial_view(const Scene& scene) {
    View view;
    for (const Light& light : scene.lighting.lights)
        if (light.name == "blue") view.blue_on = light.on;
    return view;
}

// [press_keys]
void press_keys(View& view, const std::string& keys, const Scene& scene) {
    // BEGIN SOLUTION chapter-08
    const int cameras = static_cast<int>(scene.cameras.size());
    const bool has_blue = std::any_of(scene.lighting.lights.begin(), scene.lighting.lights.end(),
                                      [](const Light& l) { return l.name == "blue"; });
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const char key = keys[i];
        const std::string where = "key " + std::to_string(i + 1) + " of \"" + keys + "\"";
        if (key >= '1' && key <= '3') {
            const int camera = key - '1';
            if (camera >= cameras)
                throw Error(scene.file, where + ": the scene has no camera " + std::string(1, key) +
                                            " (it has " + std::to_string(cameras) + ")");
            view.camera = camera;
        } else if (key == 'R' || key == 'r') {
            // The angle is kept and the matrix rebuilt from it, so presses do not pile up
            // rounding errors in the vertices (the report turned its vertex array in place).
            view.turn_y += key_turn_degrees;
        } else if (key == 'B' || key == 'b') {
            if (!has_blue)
                throw Error(scene.file, where + ": the scene has no light named \"blue\"");
            view.blue_on = !view.blue_on;
        } else {
            // Braces, not "'" + std::string(1, key) + "'": that sets off a false -Wrestrict in GCC 12.
            const std::string shown = key >= 32 && key < 127 ? std::string{'\'', key, '\''}
                                                             : "byte " + std::to_string(key & 0xff);
            throw Error("", where + ": unknown key " + shown + " (the keys are 1, 2, 3, R and B)");
        }
    }
    // END SOLUTION
}

void apply_view(Scene& scene, const View& view) {
    // BEGIN SOLUTION chapter-08
    for (SceneObject& object : scene.objects) object.turn_y = view.turn_y;
    if (Light* blue = find_light(scene, "blue")) blue->on = view.blue_on;
    // END SOLUTION
}
// [press_keys]

Controls initial_controls(const Scene& scene) {
    Controls controls;
    controls.view = initial_view(scene);
    for (const SceneCamera& camera : scene.cameras)
        controls.loaded_cameras.push_back(camera.world_to_camera);
    controls.centre = meshes_centre(scene);
    controls.shading = scene.shading;
    controls.interpolation = scene.interpolation;
    return controls;
}

// [press_control]
KeyEffect press_control(Controls& controls, char key, const Scene& scene) {
    // The report's keys keep their one definition (press_keys); B alone leaves every
    // triangle where it was, so it only needs the pixels shaded again.
    if (is_report_key(key)) {
        press_keys(controls.view, std::string(1, key), scene);
        if (upper(key) == 'B') return KeyEffect::relight;
        if (key >= '1' && key <= '3') controls.orbit = Orbit{};  // that camera as the file has it
        return KeyEffect::redraw;
    }
    switch (upper(key)) {
        case '+':
        case '-':
            controls.orbit.zoom = std::clamp(controls.orbit.zoom + (key == '+' ? 1 : -1),
                                             -max_zoom_notches, max_zoom_notches);
            return KeyEffect::redraw;
        case 'M': {
            const int count = static_cast<int>(scene.materials.size());
            const int now = controls.material ? *controls.material : scene.objects.front().material;
            controls.material = (now + 1) % count;
            return KeyEffect::redraw;
        }
        case 'S':
            controls.shading = controls.shading == ShadingMode::flat      ? ShadingMode::gouraud
                               : controls.shading == ShadingMode::gouraud ? ShadingMode::phong
                                                                          : ShadingMode::flat;
            return KeyEffect::redraw;
        case 'T':
            controls.interpolation = controls.interpolation == Interpolation::perspective
                                         ? Interpolation::affine
                                         : Interpolation::perspective;
            return KeyEffect::redraw;
        case 'Q':
            return KeyEffect::quit;
        default:
            return KeyEffect::none;
    }
}
// [press_control]

void play_controls(Controls& controls, const std::string& keys, const Scene& scene) {
    for (std::size_t i = 0; i < keys.size(); ++i) {
        const char key = keys[i];
        const std::string where = "key " + std::to_string(i + 1) + " of \"" + keys + "\"";
        if (key == '(') {
            const auto [d, after] = read_drag(keys, i, where);
            controls.orbit = dragged(controls.orbit, d.x, d.y);
            i = after - 1;
            continue;
        }
        const char k = upper(key);
        if (is_report_key(key)) {
            // press_keys names the place within what it was given; say it within the whole.
            const int cameras = static_cast<int>(scene.cameras.size());
            if (k >= '1' && k <= '3' && k - '1' >= cameras)
                throw Error(scene.file, where + ": the scene has no camera " + std::string(1, key) +
                                            " (it has " + std::to_string(cameras) + ")");
            if (k == 'B' && !std::any_of(scene.lighting.lights.begin(), scene.lighting.lights.end(),
                                         [](const Light& l) { return l.name == "blue"; }))
                throw Error(scene.file, where + ": the scene has no light named \"blue\"");
        }
        if (k == 'Q' || press_control(controls, key, scene) == KeyEffect::none) {
            const std::string shown = key >= 32 && key < 127 ? std::string{'\'', key, '\''}
                                                             : "byte " + std::to_string(key & 0xff);
            throw Error(
                "", where + ": unknown key " + shown +
                        " (the keys are 1, 2, 3, R, B, M, S, T, + and -, and (dx,dy) for a drag)");
        }
    }
}

std::string drag_keys(int dx, int dy) {
    // Appended piece by piece: "literal" + std::string temporaries trip GCC 12's -Wrestrict.
    std::string keys = "(";
    keys += std::to_string(dx);
    keys += ',';
    keys += std::to_string(dy);
    keys += ')';
    return keys;
}

void apply_controls(Scene& scene, const Controls& controls) {
    apply_view(scene, controls.view);
    if (controls.loaded_cameras.size() == scene.cameras.size())
        for (std::size_t i = 0; i < scene.cameras.size(); ++i)
            scene.cameras[i].world_to_camera =
                static_cast<int>(i) == controls.view.camera
                    ? orbit_camera(controls.loaded_cameras[i], controls.centre, controls.orbit)
                    : controls.loaded_cameras[i];
    if (controls.material)
        for (SceneObject& object : scene.objects) object.material = *controls.material;
    scene.shading = controls.shading;
    scene.interpolation = controls.interpolation;
}

std::string describe_controls(const Scene& scene, const Controls& controls, const std::string& frame_line) {
    // A name is worth showing only when it says more than the number ("camera 1", "material1").
    const auto named = [](const std::string& kind, int index, const std::string& name) {
        const std::string number = std::to_string(index + 1);
        std::string shown = kind;
        shown += ' ';
        shown += number;
        if (name != shown && name != kind + number) {
            shown += " (";
            shown += name;
            shown += ')';
        }
        return shown;
    };
    const int camera = controls.view.camera;
    std::string s = camera >= 0 && camera < static_cast<int>(scene.cameras.size())
                        ? named("camera", camera, scene.cameras[camera].name)
                        : "camera " + std::to_string(camera + 1);
    char turn[48];
    std::snprintf(turn, sizeof turn, ", turned %g deg about y", static_cast<double>(controls.view.turn_y));
    s += turn;
    char orbit[96];
    std::snprintf(orbit, sizeof orbit, "\norbit: azimuth %g deg, elevation %g deg, distance x%.3g",
                  static_cast<double>(controls.orbit.azimuth),
                  static_cast<double>(controls.orbit.elevation),
                  static_cast<double>(zoom_factor(controls.orbit.zoom)));
    s += orbit;
    const int material = controls.material ? *controls.material : scene.objects.front().material;
    // Appended piece by piece: "literal" + std::string temporaries trip GCC 12's -Wrestrict.
    s += '\n';
    s += named("material", material, scene.materials[material].name);
    s += "\nshading ";
    s += enum_name(controls.shading);
    s += controls.interpolation == Interpolation::perspective ? ", texture perspective-correct"
                                                               : ", texture affine";
    s += "\nlights:";
    for (const Light& l : scene.lighting.lights) {
        s += ' ';
        s += l.name;
        s += l.on ? " on" : " off";
    }
    if (!frame_line.empty()) {
        s += '\n';
        s += frame_line;
    }
    s += "\nkeys: 1 2 3 camera (resets the orbit), R turn, B blue light,\n      M material, S shading, "
         "T texture, P screenshot, Q quit"
         "\nmouse: drag orbits, wheel (or + -) zooms";
    return s;
}

}  // namespace motor
