// Chapter 08 — the full scene. Reads a scene file, plays the report's keys, renders the
// frame through every stage of chapters 02–07 and writes Figs. 8, 9 and 10.

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "motor/assets.hpp"
#include "motor/cli.hpp"
#include "motor/controls.hpp"
#include "motor/enum_names.hpp"
#include "motor/error.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/memory.hpp"
#include "motor/output.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "motor/timing.hpp"
#include "frame_renderer.hpp"
#include "window.hpp"

namespace {

/// What the command line asks one render to be.
struct Request {
    std::string scene = "scenes/report.json";   ///< relative to the assets folder, or a path
    int camera = 1;                             ///< 1-based, as the report's keys
    int material = 0;                           ///< 1-based; 0 keeps the scene's
    std::optional<motor::ShadingMode> shading;  ///< the scene's when empty
    float rotate_y = 0.0f;                      ///< degrees, before any key
    std::optional<bool> blue;                   ///< the scene's when empty
    std::string keys;                           ///< the report's key presses, in order
    std::optional<std::pair<int, int>> size;    ///< the scene's when empty
    std::string mesh;                           ///< replaces the scene's mesh when not empty
};

/// One line about what was loaded: the scene's own statistics.
std::string describe(const motor::Scene& scene) {
    std::string s = std::to_string(scene.width) + "x" + std::to_string(scene.height) + ", " +
                    std::string(motor::enum_name(scene.shading)) + "; meshes:";
    for (const motor::SceneObject& o : scene.objects) {
        const motor::SceneMaterial& m = scene.materials[o.material];
        const int textured = m.texture ? o.textured_faces : 0;  // uvs alone show nothing
        s += " " + o.name + " (" + std::to_string(o.mesh.positions.size()) + " vertices, " +
             std::to_string(o.mesh.triangles.size()) + " triangles, " + std::to_string(textured) +
             " textured, material " + m.name + ")";
    }
    s += "; lights:";
    for (const motor::Light& l : scene.lighting.lights) s += " " + l.name + (l.on ? " on" : " off");
    s += "; " + std::to_string(scene.cameras.size()) + " camera(s)";
    return s;
}

/// Every file the scene read, so that --out cannot name one of them.
std::vector<motor::InputFile> inputs_of(const motor::Scene& scene) {
    std::vector<motor::InputFile> inputs{{scene.file, "the scene file"}};
    for (const motor::SceneObject& o : scene.objects) inputs.push_back({o.path, "the mesh of " + o.name});
    for (const motor::SceneMaterial& m : scene.materials)
        if (!m.texture_path.empty()) inputs.push_back({m.texture_path, "the texture of material " + m.name});
    return inputs;
}

// [prepare]
/// Loads the scene and sets it up as the request says: the options first, then the keys in
/// the order they were pressed.
motor::Scene prepare(const Request& r, const std::string& assets, motor::View& view) {
    motor::Stopwatch watch;
    motor::Scene scene = motor::load_scene(motor::find_asset(r.scene, assets), {assets, r.mesh});
    const int cameras = static_cast<int>(scene.cameras.size());
    if (r.camera > cameras)
        throw motor::Error(scene.file, "--camera " + std::to_string(r.camera) + ": no camera " +
                                           std::to_string(r.camera) + " (the scene has " +
                                           std::to_string(cameras) + ")");
    if (r.material > static_cast<int>(scene.materials.size()))
        throw motor::Error(scene.file, "--material " + std::to_string(r.material) + ": no material " +
                                           std::to_string(r.material) +
                                           " (the scene has " +
                                           std::to_string(scene.materials.size()) + ")");
    if (r.material > 0)
        for (motor::SceneObject& o : scene.objects) o.material = r.material - 1;
    if (r.shading) scene.shading = *r.shading;
    if (r.size) std::tie(scene.width, scene.height) = *r.size;

    view = motor::initial_view(scene);
    view.camera = r.camera - 1;
    view.turn_y = r.rotate_y;
    if (r.blue) {
        if (!motor::find_light(scene, "blue"))
            throw motor::Error(scene.file, "--blue: the scene has no light named \"blue\"");
        view.blue_on = *r.blue;
    }
    // The report's keys and Motor's M, S, T, exactly as the window plays them (controls.hpp).
    motor::Controls controls = motor::initial_controls(scene);
    controls.view = view;
    motor::play_controls(controls, r.keys, scene);
    motor::apply_controls(scene, controls);
    view = controls.view;
    motor::report_stage("load scene", watch.ms(), scene.file);
    std::printf("  scene: %s\n", describe(scene).c_str());
    return scene;
}
// [prepare]

/// Renders once, prints what each stage did, and returns the frame.
motor::Framebuffer render_view(const motor::Scene& scene, const motor::View& view) {
    motor::Framebuffer frame(scene.width, scene.height);
    const motor::RenderStats stats =
        motor::render(scene, view.camera, motor::render_options(scene), frame);
    motor::report_stage("clear", stats.times.clear_ms);
    motor::report_stage("vertices", stats.times.vertex_ms,
                        "camera and clip space, normals, lights");
    motor::report_stage("raster and shade", stats.times.raster_ms,
                        std::to_string(stats.fragments_shaded) + " fragments shaded");
    motor::report_stage("frame", stats.times.total_ms, "camera " + std::to_string(view.camera + 1));
    std::printf("  stats: %s\n", motor::describe(stats).c_str());
    return frame;
}

void write(const motor::Framebuffer& frame, const std::string& path) {
    motor::Stopwatch watch;
    motor::write_png(frame.to_image(), path);
    motor::report_stage("write png", watch.ms(), path);
    std::printf("wrote %s\n", path.c_str());
}

/// Which renderer --frames times: the fast one (fast_render.hpp, the same image bit for
/// bit; where the tree has it) or the plain one this chapter's text walks through (render.hpp).
struct Timed {
    bool fast = true;  ///< render_fast() rather than render()
    int threads = 0;   ///< the fast renderer's threads; 0 = every core
};

/// The most frames --frames times, and the rendering time after which it stops early: a
/// bound on the run whatever the scene and the size (100,000 frames ran for minutes).
constexpr int max_timed_frames = 1000;
constexpr double max_timed_ms = 60'000.0;

/// --frames N: one warm-up frame, then up to N timed frames (rendering only: the scene is
/// loaded; fewer when they pass max_timed_ms), and the memory the frames needed beside the
/// scene's own data.
void time_frames(const motor::Scene& scene, const motor::View& view, int frames, const Timed& timed) {
    const std::size_t loaded_peak = motor::peak_resident_bytes();
    const bool phase_peak = motor::reset_peak_resident();
    // The image as it is written: 8-bit, what the fast renderer draws directly.
    motor::Image frame(scene.width, scene.height);
    const motor::RenderOptions options = motor::render_options(scene);
    chapter08::FrameRenderer renderer(scene, timed.fast, timed.threads, false);
    auto draw = [&] { return renderer.draw(view.camera, options, frame); };
    draw();
    std::vector<double> ms;
    constexpr int stage_count = 5;
    std::vector<double> shares[stage_count];  // per stage: its share of each frame, in %
    double spent = 0.0;
    for (int i = 0; i < frames && spent < max_timed_ms; ++i) {
        const motor::RenderStats stats = draw();
        ms.push_back(stats.times.total_ms);
        spent += ms.back();
        const chapter08::FrameStages s = renderer.stages(stats);
        const double stage_ms[stage_count] = {s.vertex_ms, s.bin_ms, s.raster_ms, s.shade_ms, s.resolve_ms};
        for (int k = 0; k < stage_count; ++k)
            shares[k].push_back(ms.back() > 0.0 ? 100.0 * stage_ms[k] / ms.back() : 0.0);
    }
    if (static_cast<int>(ms.size()) < frames)
        std::printf("  --frames %d: stopped after %zu frames, at the %.0f s limit\n", frames, ms.size(),
                    max_timed_ms / 1000.0);
    const motor::Timing t = motor::summarize(ms);
    std::printf("frames=%zu median_ms=%.3f min_ms=%.3f max_ms=%.3f\n", ms.size(), t.median_ms, t.min_ms,
                t.max_ms);
    // Each share's own median over the frames, so they need not add up to 100 exactly.
    const char* stage_names[stage_count] = {"vertex", "bin", "raster", "shade", "resolve"};
    std::printf("  stages (median share of a frame):");
    for (int k = 0; k < stage_count; ++k)
        std::printf(" %s %.1f%%", stage_names[k], motor::summarize(shares[k]).median_ms);
    std::printf("\n");
    std::size_t mesh = 0;
    for (const motor::SceneObject& o : scene.objects) mesh += motor::mesh_bytes(o.mesh);
    const std::size_t framebuffer = frame.pixels.size() * sizeof(frame.pixels[0]) + renderer.float_target_bytes();
    constexpr double mb = 1024.0 * 1024.0;
    std::printf("  renderer %s, %d thread(s), vector path %s; mesh data %.1f MB, framebuffer %.1f MB; peak "
                "resident %.1f MB after loading",
                renderer.name(), renderer.threads_used(), renderer.vector_path(), mesh / mb, framebuffer / mb,
                loaded_peak / mb);
    if (phase_peak) {
        const double rendering_peak = static_cast<double>(motor::peak_resident_bytes());
        std::printf(", %.1f MB while rendering (%.2fx mesh data + framebuffer)", rendering_peak / mb,
                    rendering_peak / static_cast<double>(mesh + framebuffer));
    }
    std::printf("\n");
}

/// The report's three figures, each from the committed scene files.
struct Figure {
    const char* file;   ///< under the output folder
    const char* scene;  ///< under the assets folder
    int camera;         ///< 1-based
    int material;       ///< 1-based
};
constexpr Figure figures[] = {
    {"fig8_cube_phong_texture.png", "scenes/cube.json", 1, 1},
    {"fig9_bunny_camera1_material2.png", "scenes/report.json", 1, 2},
    {"fig10_bunny_camera2_material2.png", "scenes/report.json", 2, 2},
};

}  // namespace

int main(int argc, char** argv) {
    return motor::run_program("chapter-08", "Chapter 08: the full scene: a scene file, the report's keys, Figs. 8, 9 and 10.",
                              argc, argv, [](motor::Options& cli) {
        const std::string& assets = cli.assets();
        const std::string& out = cli.text("out", "FILE.png|DIR", "out/chapter-08",
                                          "one image, or the folder (and the window's P screenshots)");
        const Request defaults;
        const std::string& scene_name =
            cli.text("scene", "FILE", defaults.scene, "a scene file, in the assets folder or as a path");
        // Up to what a scene file may hold; prepare() checks the scene's own count, so a
        // scene with four cameras can be seen from camera 4.
        const int& camera = cli.integer("camera", defaults.camera, 1, 1 << 20, "the camera, 1 to the scene's count");
        const int& material = cli.integer("material", 1, 1, 1 << 20, "the material of every mesh, 1 to the scene's count");
        const std::string& shading = cli.choice("shading", "phong", motor::enum_names<motor::ShadingMode>(),
                                                "where the model is evaluated");
        const float& rotate_y = cli.number("rotate-y", "DEG", defaults.rotate_y, "turn about y before any key");
        const bool& blue = cli.on_off("blue", true, "the blue light");
        const std::string& keys = cli.text(
            "keys", "SEQ", "",
            "key presses in order: the report's 1 2 3 R B, Motor's M S T, the window's zoom + - and drags (dx,dy)");
        const std::pair<int, int>& size = cli.size("size", {400, 400}, "the image; the aspect follows");
        const std::string& mesh = cli.text("mesh", "FILE", "", "read every mesh of the scene from this OBJ instead");
        for (const char* from_the_scene : {"material", "shading", "blue", "size"})
            cli.describe_default(from_the_scene, "the scene's");
        const bool& window = cli.flag("window", "open the window instead of writing an image");
        chapter08::WindowOptions window_options;
        const bool& overlay = cli.on_off("overlay", window_options.overlay, "the window's text overlay");
        const int& frames = cli.integer("frames", 0, 1, max_timed_frames,
                                        "time N frames after a warm-up and print their median");
        cli.describe_default("frames", "");
        const std::string& renderer = cli.choice("renderer", "fast", {"fast", "plain"}, "the renderer --frames times");
        const int& threads = cli.integer("threads", 0, 0, 256, "the fast renderer's threads; 0: every core");
        cli.parse();

        Request r;
        r.scene = scene_name;
        r.camera = camera;
        if (cli.given("material")) r.material = material;
        if (cli.given("shading")) r.shading = motor::parse_enum<motor::ShadingMode>(shading);
        r.rotate_y = rotate_y;
        if (cli.given("blue")) r.blue = blue;
        r.keys = keys;
        if (cli.given("size")) r.size = size;
        r.mesh = mesh;
        window_options.overlay = overlay;
        Timed timed;
        timed.fast = renderer == "fast";
        if (timed.fast && !chapter08::FrameRenderer::fast_available() && cli.given("renderer"))
            throw motor::Error("", "--renderer fast: this tree has no fast renderer (a starter copy)");
        timed.threads = threads;
        const bool out_given = cli.given("out");
        bool one_view = motor::has_png_extension(out);
        for (const char* view_option : {"scene", "camera", "material", "shading", "rotate-y", "blue", "keys", "size",
                                        "mesh", "frames"})
            one_view = one_view || cli.given(view_option);

        if (window) {
            // The same scene, options and keys as one image, then the keys live (window.hpp).
            if (!chapter08::window_available()) throw motor::Error("", "--window: built without SDL2");
            // The keys are played on the controls, not into the scene, so that 1, 2 and 3 bring
            // back the file's camera after a drag given in --keys.
            Request options_only = r;
            options_only.keys.clear();
            motor::View view;
            motor::Scene scene = prepare(options_only, assets, view);
            motor::Controls controls = motor::initial_controls(scene);
            controls.view = view;
            motor::play_controls(controls, r.keys, scene);
            window_options.screenshots = out;
            chapter08::run_window(scene, controls, window_options);
            return;
        }
        if (!one_view) {
            if (out_given) motor::png_output(out, true, figures[0].file);  // a folder that exists
            for (const Figure& f : figures) {
                Request figure;
                figure.scene = f.scene;
                figure.camera = f.camera;
                figure.material = f.material;
                std::printf("%s\n", f.file);
                motor::View view;
                const motor::Scene scene = prepare(figure, assets, view);
                const std::string path = (std::filesystem::path(out) / f.file).string();
                motor::refuse_overwriting_inputs(path, inputs_of(scene));
                write(render_view(scene, view), path);
            }
            return;
        }
        // Checked before the scene is read, so that a wrong --out costs nothing.
        // With --frames, only a .png --out is written.
        std::string path = motor::png_output(out, out_given, "view.png").string();
        if (frames > 0 && !motor::has_png_extension(out)) path.clear();
        motor::View view;
        const motor::Scene scene = prepare(r, assets, view);
        if (!path.empty()) motor::refuse_overwriting_inputs(path, inputs_of(scene));
        if (frames > 0) {
            time_frames(scene, view, frames, timed);
            if (!path.empty()) write(render_view(scene, view), path);
            return;
        }
        write(render_view(scene, view), path);
    });
}
