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
//   pct_diff,coverage_mismatch,ssim,plain_diff
// plain_diff is, for the fast rows, how many pixels differ from render()'s frame in any bit
// of colour or depth (−1 for the plain rows). Progress, the machine's load and the targets
// go to stderr; the table to stdout and to OUT/results.csv; for each configuration whose
// every variant ran, a data file for the plot, with the Pareto-optimal variants marked.
//
// Options: --quick (fewer frames and configurations), --only TEXT (variants whose name
// contains TEXT, e.g. `--only fast`), --scene TEXT (configurations whose label or size
// contains TEXT, e.g. `--scene 69k`), --repeat N (time every variant N times, round robin,
// and keep the median of the N medians: steadier when others use the CPU).

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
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

struct Row {
    std::string variant;
    bool full_frame = true;  ///< false for re-shading, which draws no frame of its own
    int threads = 1;
    std::vector<double> medians;  ///< one per repeat
    motor::Timing timing;
    motor::ImageError error;
    long long plain_diff = -1;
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
motor::Timing time_variant(const Bench& b, const Variant& v, motor::Framebuffer& target, motor::FastFrame& frame,
                           motor::ReferenceImage& reference) {
    RenderOptions options = motor::render_options(b.scene);
    v.change(options);
    motor::Light* blue = motor::find_light(b.scene, "blue");
    std::function<void()> draw;
    switch (v.renderer) {
        case Renderer::plain:
            draw = [&] { motor::render(b.scene, b.camera, options, target); };
            break;
        case Renderer::fast:
            draw = [&] { motor::render_fast(b.prepared, b.camera, options, target, v.fast, &frame); };
            break;
        case Renderer::reshade:
            motor::render_fast(b.prepared, b.camera, options, target, v.fast, &frame);
            draw = [&] {
                if (blue) blue->on = !blue->on;  // the report's B key
                motor::reshade(b.prepared, frame, target, v.fast);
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
    motor::Stopwatch total;
    while (static_cast<int>(samples.size()) < b.max_frames &&
           (static_cast<int>(samples.size()) < b.min_frames || total.ms() < b.min_ms)) {
        motor::Stopwatch one;
        draw();
        samples.push_back(one.ms());
    }
    if (v.renderer == Renderer::reshade && blue && blue->on != blue_was_on) {
        blue->on = blue_was_on;  // the image compared is the scene as it is
        motor::reshade(b.prepared, frame, target, v.fast);
    }
    return motor::summarize(samples);
}

std::string format_row(const Configuration& c, long long triangles, const Row& r) {
    char line[512];
    std::snprintf(line, sizeof line, "%s,%s,%lld,%d,%d,%d,%.3f,%.3f,%d,%.4f,%.2f,%.4f,%lld,%.5f,%lld",
                  r.variant.c_str(), c.scene_label.c_str(), triangles, c.width, c.height, r.threads,
                  r.timing.median_ms, r.timing.min_ms, r.error.max_abs, r.error.rmse,
                  std::isinf(r.error.psnr) ? 999.0 : r.error.psnr, r.error.pct_diff,
                  r.error.coverage_mismatch, r.error.ssim, r.plain_diff);
    return line;
}

/// Marks the rows no other row beats in both time and error (RMSE). Only whole frames
/// compete: re-shading after a light toggle is faster than any frame but is not one.
std::vector<bool> pareto_front(const std::vector<Row>& rows) {
    std::vector<bool> front(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) front[i] = rows[i].full_frame;
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t j = 0; j < rows.size(); ++j) {
            if (!rows[j].full_frame) continue;
            const bool no_worse = rows[j].timing.median_ms <= rows[i].timing.median_ms &&
                                  rows[j].error.rmse <= rows[i].error.rmse;
            const bool better = rows[j].timing.median_ms < rows[i].timing.median_ms ||
                                rows[j].error.rmse < rows[i].error.rmse;
            if (i != j && no_worse && better) front[i] = false;
        }
    return front;
}

/// A frame-time target of the fast renderer, and where it was measured.
struct Target {
    std::string label, variant, scene;
    int width, height;
    double limit_ms;
};

}  // namespace

int main(int argc, char** argv) {
    return motor::run_program("bench", argc, argv, [](motor::Args& args) {
        const std::string assets = args.text("assets", "");
        const fs::path out = args.text("out", "out/bench");
        const bool quick = args.flag("quick");
        const std::string only = args.text("only", "");
        const std::string scene_filter = args.text("scene", "");
        const int repeat = args.integer("repeat", 1, 1, 100);
        args.finish();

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
        // The report's scene (textured faces: where affine mapping shows), cameras 1 and 2.
        configs.push_back({"report:camera1", report, "", 400, 400, 0, true});
        configs.push_back({"report:camera2", report, "", 400, 400, 1, false});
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

        std::vector<std::string> table = {
            "variant,scene,triangles,width,height,threads,median_ms,min_ms,max_abs,rmse,psnr,"
            "pct_diff,coverage_mismatch,ssim,plain_diff"};
        std::puts(table.front().c_str());
        motor::Stopwatch elapsed;
        const std::vector<Variant> all = variants();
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
            std::fprintf(stderr, "bench: [%zu/%zu] %s %dx%d, %lld triangles (reference %.1f s, %.0f s so far, load %.2f)\n",
                         ci + 1, configs.size(), c.scene_label.c_str(), c.width, c.height, triangles,
                         reference_time.ms() / 1000, elapsed.ms() / 1000, load_average());
            motor::Framebuffer plain(c.width, c.height);
            motor::render(scene, c.camera, motor::render_options(scene), plain);

            std::vector<const Variant*> chosen;
            for (const Variant& v : all)
                if ((c.all_variants || v.basic) && (only.empty() || v.name.find(only) != std::string::npos))
                    chosen.push_back(&v);
            std::vector<Row> rows(chosen.size());
            motor::Framebuffer target(c.width, c.height);
            const Bench b{scene, prepared, c.camera, quick ? 3 : 5, quick ? 100.0 : 400.0, quick ? 200 : 2000};
            // Round robin over the variants, so that each repeat sees the machine alike.
            for (int r = 0; r < repeat; ++r)
                for (std::size_t vi = 0; vi < chosen.size(); ++vi) {
                    const Variant& v = *chosen[vi];
                    motor::FastFrame frame;
                    motor::ReferenceImage double_image;
                    const motor::Timing t = time_variant(b, v, target, frame, double_image);
                    Row& row = rows[vi];
                    row.medians.push_back(t.median_ms);
                    if (r == 0) {
                        row.variant = v.name;
                        row.full_frame = v.renderer != Renderer::reshade;
                        row.timing = t;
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
            for (Row& row : rows) {
                row.timing.median_ms = motor::summarize(row.medians).median_ms;
                table.push_back(format_row(c, triangles, row));
                std::puts(table.back().c_str());
                measured[row.variant + " " + c.scene_label + " " + std::to_string(c.width) + "x" +
                         std::to_string(c.height)] = row.timing.median_ms;
            }
            std::fflush(stdout);
            if (rows.size() > 1 && c.all_variants && only.empty()) {
                const std::vector<bool> front = pareto_front(rows);
                std::ostringstream dat;
                dat << "# median_ms rmse pareto variant\n";
                for (std::size_t i = 0; i < rows.size(); ++i)
                    dat << rows[i].timing.median_ms << ' ' << rows[i].error.rmse << ' ' << front[i] << ' '
                        << rows[i].variant << '\n';
                std::string file = c.scene_label + "_" + std::to_string(c.width) + "x" + std::to_string(c.height) + ".dat";
                for (char& ch : file) if (ch == ':') ch = '_';
                motor::write_text_file(dat.str(), out / file);
            }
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
        std::fprintf(stderr, "bench: wrote %s (%.0f s)\n", (out / "results.csv").c_str(), elapsed.ms() / 1000);
    });
}
