// The scene benchmark: run time against error. Renders the benchmark scene of DESIGN.md
// (and the report's scene) under each variant of the pipeline — the plain renderer's
// accuracy variants (sub-pixel bits, edge stepping, affine mapping, shading modes), the
// reference renderer itself (the pipeline in double precision: the float-against-double row),
// and the fast renderer (fast_render.hpp) with 1 and 2 threads, each of its skips off in turn,
// with exact or fast sqrt and pow (FastOptions::math), and re-shading after the blue light
// is toggled — times repeated frames after a warm-up (file loading and preparation
// excluded), holds every image against the reference renderer's, and prints one CSV row per
// variant:
//   variant,scene,triangles,width,height,threads,median_ms,min_ms,max_abs,rmse,psnr,
//   pct_diff,coverage_mismatch,ssim,plain_diff,stage_<name>_ms...
// plain_diff is, for the fast rows, how many pixels differ from render()'s frame in any bit
// of colour or depth (−1 for the plain rows); the stage_ columns are, for the fast rows, the
// median time of each of the frame's stages (FastCounts), empty for the others.
//
// Motor's peer: on the benchmark scene, Mesa's llvmpipe draws the same frame through EGL
// (tests/gl, gl-reference), in a child process per row because LP_NUM_THREADS is read when
// the driver loads: 1 and 2 threads, with and without back-face culling (rows
// `llvmpipe-2t-cull` ...), its image held against the reference like the others. Where
// gl-reference is not built or EGL cannot start, one line says so and the run goes on
// without those rows. OUT/peer_table.md (printed at the end) sets the fast renderer beside
// llvmpipe with culling for every mesh and size measured, with the ratio Motor/llvmpipe.
//
// Progress (a count and an estimate of the time left), the machine's load and the targets
// go to stderr, on one updating line when it is a terminal; the table to stdout and to
// OUT/results.csv, from which tools/plot_bench.py draws the plots (and finds the Pareto front).
//
// Options (`bench --help` lists them): --quick (fewer frames and configurations), --only
// TEXT (variants whose name contains TEXT, e.g. `--only fast`), --scene TEXT
// (configurations whose label or size contains TEXT, e.g. `--scene 69k`), --repeat N (time
// every variant N times, round robin, and keep the median of the N medians: steadier when
// others use the CPU), --table (only what the peer table needs: the fast renderer on 1 and
// 2 threads and llvmpipe with culling, on the three bunnies at 400x400, 1920x1080 and
// 3840x2160), --peer on|off (llvmpipe's rows).

#include <unistd.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "motor/assets.hpp"
#include "motor/cli.hpp"
#include "motor/fast_render.hpp"
#include "motor/framebuffer.hpp"
#include "motor/image.hpp"
#include "motor/metrics.hpp"
#include "motor/reference.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "motor/timing.hpp"

namespace {

namespace fs = std::filesystem;
using motor::RenderOptions;

/// Which renderer draws a variant.
enum class Renderer {
    plain,    ///< render()
    fast,     ///< render_fast()
    reshade,  ///< reshade() after the blue light is toggled, on a frame render_fast() drew
    reference,  ///< render_reference(): the same frame in double precision (the ground truth)
};

/// One way of drawing: a name, how it changes the scene's own options, and who draws it.
struct Variant {
    std::string name;
    std::function<void(RenderOptions&)> change = [](RenderOptions&) {};
    Renderer renderer = Renderer::plain;
    motor::FastOptions fast;  ///< for the fast and reshade rows
    bool basic = false;       ///< also run on the configurations that run few variants
};

/// The variants measured against each other (the first is Motor's default).
std::vector<Variant> variants() {
    using namespace motor;
    const auto plain = [](std::string name, std::function<void(RenderOptions&)> change, bool basic = false) {
        Variant row;
        row.name = std::move(name);
        row.change = std::move(change);
        row.basic = basic;
        return row;
    };
    std::vector<Variant> v = {
        plain("default", [](RenderOptions&) {}, true),
        plain("subpixel-0", [](RenderOptions& o) { o.raster.subpixel_bits = 0; }),
        plain("subpixel-4", [](RenderOptions& o) { o.raster.subpixel_bits = 4; }),
        plain("subpixel-none", [](RenderOptions& o) { o.raster.subpixel_bits = -1; }),
        plain("edges-incremental", [](RenderOptions& o) { o.raster.stepping = EdgeStepping::incremental; }),
        plain("affine", [](RenderOptions& o) { o.raster.interpolation = Interpolation::affine; }),
        plain("gouraud", [](RenderOptions& o) { o.shading = ShadingMode::gouraud; }),
        plain("flat", [](RenderOptions& o) { o.shading = ShadingMode::flat; }),
        plain("blinn-phong", [](RenderOptions& o) { o.specular = SpecularModel::blinn_phong; }),
        plain("cull-back", [](RenderOptions& o) { o.raster.cull = CullMode::back; }),
    };
    // Float against double: the reference renderer is the pipeline in double precision;
    // its row times it (its error is 0 by definition: it is what the others are held to).
    Variant reference;
    reference.name = "double-reference";
    reference.renderer = Renderer::reference;
    v.push_back(reference);
    const auto fast = [](std::string name, int threads, Renderer renderer, bool basic,
                         const std::function<void(FastOptions&)>& tweak) {
        Variant row;
        row.name = std::move(name);
        row.renderer = renderer;
        row.fast.threads = threads;
        row.basic = basic;
        tweak(row.fast);
        return row;
    };
    const auto none = [](FastOptions&) {};
    const auto no_skips = [](FastOptions& f) {
        f.cull_back_faces = f.cull_frustum = f.cull_small = f.visibility_buffer = f.specialise = false;
    };
    v.push_back(fast("fast-2t", 2, Renderer::fast, true, none));
    v.push_back(fast("fast-1t", 1, Renderer::fast, true, none));
    v.push_back(fast("fast-2t-no-cull-back", 2, Renderer::fast, false, [](FastOptions& f) { f.cull_back_faces = false; }));
    v.push_back(fast("fast-2t-no-cull-frustum", 2, Renderer::fast, false, [](FastOptions& f) { f.cull_frustum = false; }));
    v.push_back(fast("fast-2t-no-cull-small", 2, Renderer::fast, false, [](FastOptions& f) { f.cull_small = false; }));
    v.push_back(fast("fast-2t-no-visbuffer", 2, Renderer::fast, false, [](FastOptions& f) { f.visibility_buffer = false; }));
    v.push_back(fast("fast-2t-no-specialise", 2, Renderer::fast, false, [](FastOptions& f) { f.specialise = false; }));
    v.push_back(fast("fast-2t-no-skips", 2, Renderer::fast, true, no_skips));
    v.push_back(fast("fast-1t-no-skips", 1, Renderer::fast, false, no_skips));
    // Fast math (fast_math.hpp): the illumination model with approx_pow() for the highlight,
    // and with approx_inverse_sqrt() for every normalisation too. Their error is the point.
    v.push_back(fast("fast-pow", 2, Renderer::fast, false, [](FastOptions& f) { f.math = MathMode::fast_pow; }));
    v.push_back(fast("fast-pow-normalize", 2, Renderer::fast, false, [](FastOptions& f) { f.math = MathMode::fast; }));
    v.push_back(fast("reshade-2t", 2, Renderer::reshade, true, none));
    v.push_back(fast("reshade-1t", 1, Renderer::reshade, false, none));
    return v;
}

/// A scene at one size with one mesh: what a block of rows is measured on.
struct Configuration {
    std::string scene_label;   ///< e.g. "bench:bunny69k"
    fs::path scene_file;       ///< the scene file
    std::string mesh;          ///< replaces the scene's mesh when not empty
    int width = 400, height = 400;
    int camera = 0;
    bool all_variants = false; ///< every variant, or the basic ones only
};

/// The fast renderer's stages as FastCounts times them, in the order a frame runs them:
/// the stage_ columns of the table.
struct Stage {
    const char* name;
    double motor::FastCounts::*ms;
};
const std::array stages = {Stage{"vertex", &motor::FastCounts::vertex_ms}, Stage{"bin", &motor::FastCounts::bin_ms},
                           Stage{"raster", &motor::FastCounts::raster_ms}, Stage{"shade", &motor::FastCounts::shade_ms},
                           Stage{"resolve", &motor::FastCounts::resolve_ms}};

/// What timing one variant measured: the frame time and, for the fast rows, each stage's.
struct Measured {
    motor::Timing timing;
    std::vector<double> stage_ms;  ///< median per stage, or empty
};

struct Row {
    std::string variant;
    int threads = 1;
    std::vector<double> medians;  ///< one per repeat
    motor::Timing timing;
    motor::ImageError error;
    long long plain_diff = -1;
    std::vector<double> stage_ms;  ///< of the first repeat
};

/// llvmpipe drawing the benchmark scene, as one row of the table.
struct Peer {
    std::string name;
    int threads;
    bool cull;
    bool in_table;  ///< one of the peer table's columns
};
const std::vector<Peer> peers = {{"llvmpipe-2t-cull", 2, true, true},
                                 {"llvmpipe-1t-cull", 1, true, true},
                                 {"llvmpipe-2t", 2, false, false},
                                 {"llvmpipe-1t", 1, false, false}};

/// Counts the rows done and estimates the time left from what they cost so far (each row
/// weighed by its configuration's pixels and triangles). On a terminal one line updates in
/// place; otherwise each step is a line of its own.
class Progress {
public:
    Progress(int total_rows, double total_weight)
        : total_rows_(total_rows), total_(total_weight), tty_(isatty(STDERR_FILENO) == 1) {}
    /// A line that stays (a configuration's heading, a warning).
    void note(const std::string& line) {
        clear();
        std::fprintf(stderr, "%s\n", line.c_str());
    }
    /// Row `what` begins; it weighs `weight`.
    void step(const std::string& what, double weight) {
        ++rows_;
        const double elapsed = clock_.ms() / 1000;
        char line[320];
        std::snprintf(line, sizeof line, "bench: row %d/%d, %.0f%% done, %s, %s so far%s", rows_, total_rows_,
                      100 * done_ / total_, what.c_str(), duration(elapsed).c_str(),
                      done_ > 0 ? (", about " + duration(elapsed / done_ * (total_ - done_)) + " left").c_str() : "");
        if (tty_) {
            std::fprintf(stderr, "\r\033[K%s", line);
            shown_ = true;
        } else {
            std::fprintf(stderr, "%s\n", line);
        }
        done_ += weight;
    }
    /// Ends the updating line, so that what follows starts on a line of its own.
    void clear() {
        if (shown_) std::fprintf(stderr, "\r\033[K");
        shown_ = false;
    }
    /// Seconds since the start.
    double seconds() const { return clock_.ms() / 1000; }

private:
    static std::string duration(double s) {
        char text[32];
        if (s < 90) std::snprintf(text, sizeof text, "%.0f s", s);
        else std::snprintf(text, sizeof text, "%.0f min", s / 60);
        return text;
    }
    int total_rows_, rows_ = 0;
    double total_, done_ = 0;
    bool tty_, shown_ = false;
    motor::Stopwatch clock_;
};

/// The system's load average over the last minute.
double load_average() {
    std::ifstream in("/proc/loadavg");
    double load = -1;
    in >> load;
    return load;
}

/// Pixels whose colour or depth differ in any bit.
long long bit_differences(const motor::Framebuffer& a, const motor::Framebuffer& b) {
    long long n = 0;
    for (std::size_t i = 0; i < a.color.size(); ++i) {
        bool differs = std::bit_cast<std::uint32_t>(a.depth[i]) != std::bit_cast<std::uint32_t>(b.depth[i]);
        for (int c = 0; c < 3; ++c)
            differs = differs || std::bit_cast<std::uint32_t>(a.color[i][c]) != std::bit_cast<std::uint32_t>(b.color[i][c]);
        n += differs;
    }
    return n;
}

/// What one configuration's timings share.
struct Bench {
    motor::Scene& scene;
    const motor::FastScene& prepared;
    int camera;
    int min_frames;
    double min_ms;
    int max_frames;
};

/// Times frames of one variant: two warm-up frames, then at least `min_frames` and until
/// `min_ms` have passed (at most `max_frames`). Leaves the variant's image in `target`.
/// The fast renderer is timed as a user gets it: into the 8-bit image that is written
/// (chapter-08 --frames, the window); its float frame, which equals it after to_8bit() and
/// which plain_diff compares bit for bit with render()'s, is drawn once after the timing.
/// Re-shading keeps the visibility buffer (FastOptions::keep_visibility), as the window does.
Measured time_variant(const Bench& b, const Variant& v, motor::Framebuffer& target, motor::FastFrame& frame,
                      motor::ReferenceImage& reference) {
    RenderOptions options = motor::render_options(b.scene);
    v.change(options);
    motor::Light* blue = motor::find_light(b.scene, "blue");
    motor::FastOptions fast = v.fast;
    motor::Image image(target.width, target.height);
    std::function<void()> draw;
    switch (v.renderer) {
        case Renderer::plain:
            draw = [&] { motor::render(b.scene, b.camera, options, target); };
            break;
        case Renderer::fast:
            draw = [&] { motor::render_fast(b.prepared, b.camera, options, image, fast, &frame); };
            break;
        case Renderer::reshade:
            fast.keep_visibility = true;
            motor::render_fast(b.prepared, b.camera, options, image, fast, &frame);
            draw = [&] {
                if (blue) blue->on = !blue->on;  // the report's B key
                motor::reshade(b.prepared, frame, image, fast);
            };
            break;
        case Renderer::reference:
            draw = [&] { reference = motor::render_reference(b.scene, b.camera, target.width, target.height); };
            break;
    }
    const bool blue_was_on = blue && blue->on;
    const int warm_up = v.renderer == Renderer::reference ? 1 : 2;  // the reference takes seconds on large frames
    for (int i = 0; i < warm_up; ++i) draw();
    std::vector<double> samples;
    std::vector<std::vector<double>> stage_samples(v.renderer == Renderer::fast ? stages.size() : 0);
    motor::Stopwatch total;
    while (static_cast<int>(samples.size()) < b.max_frames &&
           (static_cast<int>(samples.size()) < b.min_frames || total.ms() < b.min_ms)) {
        motor::Stopwatch one;
        draw();
        samples.push_back(one.ms());
        for (std::size_t s = 0; s < stage_samples.size(); ++s) stage_samples[s].push_back(frame.counts().*stages[s].ms);
    }
    if (blue) blue->on = blue_was_on;  // the image compared is the scene as it is
    Measured m{motor::summarize(samples), {}};
    for (const std::vector<double>& s : stage_samples) m.stage_ms.push_back(motor::summarize(s).median_ms);
    if (v.renderer == Renderer::fast || v.renderer == Renderer::reshade) {
        // The float frame for the metrics: a re-shade of the kept buffer for the reshade row
        // (what it showed), a whole frame for the others.
        if (v.renderer == Renderer::reshade) {
            motor::render_fast(b.prepared, b.camera, options, target, fast, &frame);
            if (blue) blue->on = !blue->on;
            motor::reshade(b.prepared, frame, target, fast);
            if (blue) blue->on = blue_was_on;
            motor::reshade(b.prepared, frame, target, fast);
        } else {
            motor::render_fast(b.prepared, b.camera, options, target, fast, &frame);
        }
    }
    return m;
}

/// The frame time of llvmpipe, and its image, from gl-reference's output.
struct PeerRun {
    bool ok = false;
    motor::Timing timing;
    std::string failure;  ///< gl-reference's last line when it failed
};

/// Single-quotes a word for the shell.
std::string quoted(const std::string& word) {
    std::string q = "'";
    for (char ch : word) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return q + "'";
}

/// Runs gl-reference once: `peer` drawing `mesh` at the configuration's size into `png`,
/// timed like Motor's variants (at least `frames` frames and `min_ms`).
PeerRun run_peer(const fs::path& program, const Peer& peer, const std::string& mesh, const std::string& assets,
                 const Configuration& c, const fs::path& png, int frames, double min_ms) {
    std::string command = quoted(program.string()) + " --mesh " + quoted(mesh) + " --size " +
                          std::to_string(c.width) + "x" + std::to_string(c.height) + " --out " + quoted(png.string()) +
                          " --frames " + std::to_string(frames) + " --min-ms " + std::to_string(int(min_ms)) +
                          " --threads " + std::to_string(peer.threads) + " --cull " + (peer.cull ? "on" : "off");
    if (!assets.empty()) command += " --assets " + quoted(assets);
    command += " 2>&1";
    PeerRun run;
    FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) {
        run.failure = "cannot start " + program.string();
        return run;
    }
    char buffer[1024];
    std::string last;
    while (std::fgets(buffer, sizeof buffer, pipe)) {
        std::string line = buffer;
        while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
        if (!line.empty()) last = line;
        int n = 0;
        if (std::sscanf(line.c_str(), "frames=%d median_ms=%lf min_ms=%lf max_ms=%lf", &n, &run.timing.median_ms,
                        &run.timing.min_ms, &run.timing.max_ms) == 4)
            run.ok = true;
    }
    const int status = pclose(pipe);
    if (status != 0 || !run.ok) {
        run.ok = false;
        run.failure = last.empty() ? "gl-reference failed with no message" : last;
    }
    return run;
}

/// The gl-reference program built beside this one, or empty when there is none.
fs::path peer_program() {
    std::error_code e;
    const fs::path self = fs::read_symlink("/proc/self/exe", e);
    if (e) return {};
    const fs::path program = self.parent_path() / "gl-reference";
    return fs::exists(program, e) ? program : fs::path{};
}

/// The peer table of issue 15: for each mesh and size, llvmpipe with culling and the fast
/// renderer, 2 threads then 1, and each ratio Motor/llvmpipe. Empty when nothing was measured.
std::string peer_table(const std::map<std::string, double>& measured, const std::vector<Configuration>& configs) {
    const auto at = [&](const std::string& variant, const Configuration& c) {
        const auto it = measured.find(variant + " " + c.scene_label + " " + std::to_string(c.width) + "x" +
                                      std::to_string(c.height));
        return it == measured.end() ? -1.0 : it->second;
    };
    const auto cell = [](double ms) {
        char text[32];
        if (ms < 0) return std::string("—");
        std::snprintf(text, sizeof text, ms < 10 ? "%.2f" : ms < 100 ? "%.1f" : "%.0f", ms);
        return std::string(text);
    };
    const auto ratio = [](double motor_ms, double peer_ms) {
        char text[32];
        if (motor_ms < 0 || peer_ms <= 0) return std::string("—");
        std::snprintf(text, sizeof text, "%.2f", motor_ms / peer_ms);
        return std::string(text);
    };
    std::string table =
        "| mesh | size | llvmpipe 2 thr | Motor 2 thr | ratio | llvmpipe 1 thr | Motor 1 thr | ratio |\n"
        "|---|---|---|---|---|---|---|---|\n";
    bool any = false;
    // By mesh, then by size, as the table reads.
    const std::vector<std::string> meshes = {"bench:bunny3k", "bench:bunny69k", "bench:bunny1m"};
    const auto key = [&](const Configuration& c) {
        const auto m = std::find(meshes.begin(), meshes.end(), c.scene_label);
        return std::pair{m - meshes.begin(), static_cast<long long>(c.width) * c.height};
    };
    std::vector<Configuration> ordered;
    for (const Configuration& c : configs)
        if (std::find(meshes.begin(), meshes.end(), c.scene_label) != meshes.end()) ordered.push_back(c);
    std::sort(ordered.begin(), ordered.end(), [&](const Configuration& a, const Configuration& b) { return key(a) < key(b); });
    for (const Configuration& c : ordered) {
        const double p2 = at("llvmpipe-2t-cull", c), m2 = at("fast-2t", c);
        const double p1 = at("llvmpipe-1t-cull", c), m1 = at("fast-1t", c);
        if (p2 < 0 && p1 < 0) continue;
        any = true;
        const std::string mesh = c.scene_label.substr(6);
        const std::string name = mesh == "bunny3k" ? "3.7k bunny" : mesh == "bunny69k" ? "69k bunny"
                                 : mesh == "bunny1m" ? "1.1M bunny" : mesh;
        table += "| " + name + " | " + std::to_string(c.width) + "×" + std::to_string(c.height) + " | " + cell(p2) +
                 " | " + cell(m2) + " | " + ratio(m2, p2) + " | " + cell(p1) + " | " + cell(m1) + " | " +
                 ratio(m1, p1) + " |\n";
    }
    return any ? table : "";
}

std::string format_row(const Configuration& c, long long triangles, const Row& r) {
    char line[512];
    std::snprintf(line, sizeof line, "%s,%s,%lld,%d,%d,%d,%.3f,%.3f,%d,%.4f,%.2f,%.4f,%lld,%.5f,%lld",
                  r.variant.c_str(), c.scene_label.c_str(), triangles, c.width, c.height, r.threads,
                  r.timing.median_ms, r.timing.min_ms, r.error.max_abs, r.error.rmse,
                  std::isinf(r.error.psnr) ? 999.0 : r.error.psnr, r.error.pct_diff,
                  r.error.coverage_mismatch, r.error.ssim, r.plain_diff);
    std::string row = line;
    for (std::size_t s = 0; s < stages.size(); ++s) {
        char ms[32] = "";
        if (s < r.stage_ms.size()) std::snprintf(ms, sizeof ms, "%.3f", r.stage_ms[s]);
        row += std::string(",") + ms;
    }
    return row;
}

/// The table's header row.
std::string header() {
    std::string h = "variant,scene,triangles,width,height,threads,median_ms,min_ms,max_abs,rmse,psnr,"
                    "pct_diff,coverage_mismatch,ssim,plain_diff";
    for (const Stage& s : stages) h += std::string(",stage_") + s.name + "_ms";
    return h;
}

/// A frame-time target of the fast renderer, and where it was measured.
struct Target {
    std::string label, variant, scene;
    int width, height;
    double limit_ms;
};

}  // namespace

int main(int argc, char** argv) {
    return motor::run_program(
        "bench",
        "The scene benchmark: every variant's frame time and error against the reference renderer, "
        "Mesa's llvmpipe beside Motor; a CSV row per variant (stdout and OUT/results.csv).",
        argc, argv, [](motor::Options& options) {
        const std::string& assets = options.assets();
        const std::string& out_folder =
            options.text("out", "DIR", "out/bench", "where results.csv (the plots are drawn from it) and peer_table.md go");
        const bool& quick = options.flag("quick", "fewer frames and configurations");
        const std::string& only =
            options.text("only", "TEXT", "", "only the variants whose name contains TEXT (e.g. fast, llvmpipe)");
        options.describe_default("only", "every variant");
        const std::string& scene_filter = options.text(
            "scene", "TEXT", "", "only the configurations whose label or size contains TEXT (e.g. 69k, 1920x1080)");
        options.describe_default("scene", "every configuration");
        const int& repeat = options.integer("repeat", 1, 1, 100,
                                            "time every variant N times, round robin, and keep the median of the medians");
        const bool& table_only = options.flag(
            "table", "only the peer table's rows: the fast renderer and llvmpipe with culling, 1 and 2 threads, "
                     "the three bunnies at 400x400, 1920x1080 and 3840x2160");
        const bool& want_peer = options.on_off("peer", true, "time Mesa's llvmpipe (gl-reference) beside Motor");
        options.parse();
        const fs::path out = out_folder;

        const fs::path bench = motor::find_asset("scenes/bench.json", assets);
        const fs::path report = motor::find_asset("scenes/report.json", assets);
        const fs::path large = motor::asset_root(assets) / "large";
        const bool have69k = fs::exists(large / "bunny69k.obj");
        const bool have1m = fs::exists(large / "bunny1m.obj");
        if (!have69k || !have1m)
            std::fprintf(stderr, "bench: %s missing: run `make assets-large` for the 69k and 1.1M bunnies\n",
                         (large / (have69k ? "bunny1m.obj" : "bunny69k.obj")).c_str());
        const std::string m69k = have69k ? (large / "bunny69k.obj").string() : "";
        const std::string m1m = have1m ? (large / "bunny1m.obj").string() : "";

        std::vector<Configuration> configs;
        // Every variant on the 3.7k bunny and, when present, the 69k one, at 400² and 1080p.
        configs.push_back({"bench:bunny3k", bench, "", 400, 400, 0, true});
        if (have69k) {
            configs.push_back({"bench:bunny69k", bench, m69k, 400, 400, 0, true});
            configs.push_back({"bench:bunny69k", bench, m69k, 1920, 1080, 0, !quick});
        }
        // How cost grows with pixels and with triangles: the basic variants.
        configs.push_back({"bench:bunny3k", bench, "", 1920, 1080, 0, false});
        if (!quick) configs.push_back({"bench:bunny3k", bench, "", 3840, 2160, 0, false});
        if (have69k && !quick) configs.push_back({"bench:bunny69k", bench, m69k, 3840, 2160, 0, false});
        if (have1m) configs.push_back({"bench:bunny1m", bench, m1m, 400, 400, 0, !quick});
        if (have1m && !quick) {
            configs.push_back({"bench:bunny1m", bench, m1m, 1920, 1080, 0, false});
            configs.push_back({"bench:bunny1m", bench, m1m, 3840, 2160, 0, false});
        }
        // The report's scene (textured faces: where affine mapping shows), cameras 1 and 2.
        configs.push_back({"report:camera1", report, "", 400, 400, 0, true});
        configs.push_back({"report:camera2", report, "", 400, 400, 1, false});
        if (table_only) {
            std::erase_if(configs, [](const Configuration& c) { return c.scene_label.rfind("bench:", 0) != 0; });
            for (Configuration& c : configs) c.all_variants = false;
        }
        if (!scene_filter.empty())
            std::erase_if(configs, [&](const Configuration& c) {
                const std::string label = c.scene_label + " " + std::to_string(c.width) + "x" + std::to_string(c.height);
                return label.find(scene_filter) == std::string::npos;
            });

        const std::vector<Target> targets = {
            {"69k bunny, 400x400, 2 threads", "fast-2t", "bench:bunny69k", 400, 400, 1.5},
            {"69k bunny, 1920x1080, 2 threads", "fast-2t", "bench:bunny69k", 1920, 1080, 4.0},
            {"69k bunny, 400x400, 1 thread", "fast-1t", "bench:bunny69k", 400, 400, 2.5},
            {"1.1M bunny, 400x400, 2 threads", "fast-2t", "bench:bunny1m", 400, 400, 15.0},
            {"3.7k bunny, 1920x1080, 2 threads", "fast-2t", "bench:bunny3k", 1920, 1080, 2.5},
        };
        std::map<std::string, double> measured;  // "variant scene WxH" → median

        std::vector<std::string> table = {header()};
        std::puts(table.front().c_str());
        const std::vector<Variant> all = variants();
        const auto chosen_for = [&](const Configuration& c) {
            std::vector<const Variant*> chosen;
            for (const Variant& v : all) {
                const bool wanted = table_only ? (v.name == "fast-2t" || v.name == "fast-1t") : (c.all_variants || v.basic);
                if (wanted && (only.empty() || v.name.find(only) != std::string::npos)) chosen.push_back(&v);
            }
            return chosen;
        };
        std::vector<const Peer*> chosen_peers;
        for (const Peer& p : peers)
            if ((!table_only || p.in_table) && (only.empty() || p.name.find(only) != std::string::npos))
                chosen_peers.push_back(&p);
        fs::path gl_program = want_peer && !chosen_peers.empty() ? peer_program() : fs::path{};
        if (want_peer && !chosen_peers.empty() && gl_program.empty())
            std::fprintf(stderr, "bench: llvmpipe's rows left out: gl-reference is not built beside bench "
                                 "(EGL or OpenGL not found when CMake ran: make setup)\n");
        // A row's weight, for the estimate of the time left: its pixels and its triangles.
        const auto weight = [](const Configuration& c, long long triangles) {
            return double(c.width) * c.height + 40.0 * double(triangles);
        };
        double total_weight = 0;
        int total_rows = 0;
        for (const Configuration& c : configs) {
            const long long tris = c.mesh == m1m && !m1m.empty() ? 1114656 : c.mesh == m69k && !m69k.empty() ? 69666 : 3674;
            const std::size_t peer_rows = c.scene_label.rfind("bench:", 0) == 0 && !gl_program.empty() ? chosen_peers.size() : 0;
            const int rows = repeat * static_cast<int>(chosen_for(c).size() + peer_rows);
            total_rows += rows;
            total_weight += weight(c, tris) * rows;
        }
        Progress progress(total_rows, std::max(total_weight, 1.0));
        for (std::size_t ci = 0; ci < configs.size(); ++ci) {
            const Configuration& c = configs[ci];
            motor::Scene scene = motor::load_scene(c.scene_file, {assets, c.mesh});
            scene.width = c.width;
            scene.height = c.height;
            const motor::FastScene prepared = motor::prepare_fast(scene);
            long long triangles = 0;
            for (const motor::SceneObject& o : scene.objects) triangles += static_cast<long long>(o.mesh.triangles.size());
            motor::Stopwatch reference_time;
            const motor::ReferenceImage reference = motor::render_reference(scene, c.camera, c.width, c.height);
            char heading[256];
            std::snprintf(heading, sizeof heading,
                          "bench: [%zu/%zu] %s %dx%d, %lld triangles (reference %.1f s, %.0f s so far, load %.2f)",
                          ci + 1, configs.size(), c.scene_label.c_str(), c.width, c.height, triangles,
                          reference_time.ms() / 1000, progress.seconds(), load_average());
            progress.note(heading);
            motor::Framebuffer plain(c.width, c.height);
            motor::render(scene, c.camera, motor::render_options(scene), plain);

            const std::vector<const Variant*> chosen = chosen_for(c);
            const bool with_peer = !gl_program.empty() && c.scene_label.rfind("bench:", 0) == 0;
            const std::size_t n_peers = with_peer ? chosen_peers.size() : 0;
            std::vector<Row> rows(chosen.size() + n_peers);
            motor::Framebuffer target(c.width, c.height);
            const Bench b{scene, prepared, c.camera, quick ? 3 : 5, quick ? 100.0 : 400.0, quick ? 200 : 2000};
            const double row_weight = weight(c, triangles);
            const std::string where = c.scene_label + " " + std::to_string(c.width) + "x" + std::to_string(c.height);
            // Round robin over the variants, so that each repeat sees the machine alike.
            for (int r = 0; r < repeat; ++r) {
                for (std::size_t vi = 0; vi < chosen.size(); ++vi) {
                    const Variant& v = *chosen[vi];
                    progress.step(where + " " + v.name, row_weight);
                    motor::FastFrame frame;
                    motor::ReferenceImage double_image;
                    const Measured m = time_variant(b, v, target, frame, double_image);
                    const motor::Timing& t = m.timing;
                    Row& row = rows[vi];
                    row.medians.push_back(t.median_ms);
                    if (r == 0) {
                        row.variant = v.name;
                        row.timing = t;
                        row.stage_ms = m.stage_ms;
                        const bool one_thread = v.renderer == Renderer::plain || v.renderer == Renderer::reference;
                        row.threads = one_thread ? 1 : frame.counts().threads;
                        row.error = motor::compare_images(
                            v.renderer == Renderer::reference ? double_image.image : target.to_image(),
                            reference.image, motor::Rgb8{});
                        // The fast rows draw the default options: render()'s frame is theirs.
                        if (!one_thread) row.plain_diff = bit_differences(target, plain);
                    }
                    row.timing.min_ms = std::min(row.timing.min_ms, t.min_ms);
                    row.timing.max_ms = std::max(row.timing.max_ms, t.max_ms);
                }
                for (std::size_t pi = 0; pi < n_peers && !gl_program.empty(); ++pi) {
                    const Peer& p = *chosen_peers[pi];
                    progress.step(where + " " + p.name, row_weight);
                    const fs::path png = out / "llvmpipe.png";
                    const PeerRun run = run_peer(gl_program, p, c.mesh.empty() ? "meshes/bunny.obj" : c.mesh, assets, c,
                                                 png, b.min_frames, b.min_ms);
                    if (!run.ok) {
                        progress.note("bench: llvmpipe's rows left out from here on: " + run.failure);
                        gl_program.clear();
                        break;
                    }
                    Row& row = rows[chosen.size() + pi];
                    row.medians.push_back(run.timing.median_ms);
                    if (r == 0) {
                        row.variant = p.name;
                        row.threads = p.threads;
                        row.timing = run.timing;
                        row.error = motor::compare_images(motor::read_image(png), reference.image, motor::Rgb8{});
                    }
                    fs::remove(png);
                    row.timing.min_ms = std::min(row.timing.min_ms, run.timing.min_ms);
                    row.timing.max_ms = std::max(row.timing.max_ms, run.timing.max_ms);
                }
            }
            std::erase_if(rows, [](const Row& row) { return row.medians.empty(); });  // a peer that stopped
            progress.clear();
            for (Row& row : rows) {
                row.timing.median_ms = motor::summarize(row.medians).median_ms;
                table.push_back(format_row(c, triangles, row));
                std::puts(table.back().c_str());
                measured[row.variant + " " + c.scene_label + " " + std::to_string(c.width) + "x" +
                         std::to_string(c.height)] = row.timing.median_ms;
            }
            std::fflush(stdout);
        }
        std::string csv;
        for (const std::string& line : table) csv += line + "\n";
        motor::write_text_file(csv, out / "results.csv");
        std::fprintf(stderr, "bench: targets of the fast renderer (median frame time, load now %.2f):\n", load_average());
        for (const Target& t : targets) {
            const auto it = measured.find(t.variant + " " + t.scene + " " + std::to_string(t.width) + "x" +
                                          std::to_string(t.height));
            if (it == measured.end()) {
                std::fprintf(stderr, "  %-36s  not measured this run\n", t.label.c_str());
                continue;
            }
            std::fprintf(stderr, "  %-36s %8.3f ms  (target %5.1f ms: %s)\n", t.label.c_str(), it->second, t.limit_ms,
                         it->second <= t.limit_ms ? "met" : "missed");
        }
        const std::string peer_md = peer_table(measured, configs);
        if (!peer_md.empty()) {
            motor::write_text_file(peer_md, out / "peer_table.md");
            std::fprintf(stderr, "bench: the fast renderer against llvmpipe with culling (median ms per frame, ratio "
                                 "Motor/llvmpipe; %d cores, load now %.2f):\n%s",
                         int(sysconf(_SC_NPROCESSORS_ONLN)), load_average(), peer_md.c_str());
        }
        std::fprintf(stderr, "bench: wrote %s (%.0f s)\n", (out / "results.csv").c_str(), progress.seconds());
    });
}
