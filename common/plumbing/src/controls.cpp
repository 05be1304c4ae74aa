#include "motor/controls.hpp"

#include <algorithm>
#include <cstdio>

#include "motor/enum_names.hpp"
#include "motor/error.hpp"

namespace motor {

namespace {

char upper(char key) { return key >= 'a' && key <= 'z' ? static_cast<char>(key - 'a' + 'A') : key; }

bool is_report_key(char key) {
    const char k = upper(key);
    return (k >= '1' && k <= '3') || k == 'R' || k == 'B';
}

}  // namespace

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
        return upper(key) == 'B' ? KeyEffect::relight : KeyEffect::redraw;
    }
    switch (upper(key)) {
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
            throw Error("", where + ": unknown key " + shown +
                                " (the keys are 1, 2, 3, R, B, M, S and T)");
        }
    }
}

void apply_controls(Scene& scene, const Controls& controls) {
    apply_view(scene, controls.view);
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
    s += "\nkeys: 1 2 3 camera, R turn, B blue light,\n      M material, S shading, T texture, Q quit";
    return s;
}

}  // namespace motor
