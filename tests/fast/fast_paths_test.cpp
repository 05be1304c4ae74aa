// The vector paths (vector_path.hpp): every path this CPU can run draws render()'s image bit
// for bit, on every shading mode, so that a machine without AVX-512 (or without AVX2) gets
// the same picture as this one; a path is chosen as asked, and a wrong one is a clear error.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "fast_helpers.hpp"
#include "motor/error.hpp"
#include "motor/vector_path.hpp"

namespace {

using motor::VectorPath;
using motor::test::asset;
using motor::test::fast_frame;
using motor::test::plain_frame;
using motor::test::same_bits;

constexpr VectorPath every_path[] = {VectorPath::sse2, VectorPath::avx2, VectorPath::avx512};

/// MOTOR_VECTOR_PATH set for one scope (and unset after it).
struct PathFromTheEnvironment {
    explicit PathFromTheEnvironment(const char* name) { setenv("MOTOR_VECTOR_PATH", name, 1); }
    ~PathFromTheEnvironment() { unsetenv("MOTOR_VECTOR_PATH"); }
    PathFromTheEnvironment(const PathFromTheEnvironment&) = delete;
    PathFromTheEnvironment& operator=(const PathFromTheEnvironment&) = delete;
};

}  // namespace

TEST(FastPaths, EveryPathTheCpuHasDrawsRendersImage) {
    motor::test::points(3);
    unsetenv("MOTOR_VECTOR_PATH");
    std::vector<std::string> meshes = {""};
    if (std::filesystem::exists(asset("large/bunny69k.obj"))) meshes.push_back(asset("large/bunny69k.obj").string());
    int paths_run = 0;
    for (const VectorPath path : every_path) {
        if (motor::vector_path_supported(path)) ++paths_run;
        else std::printf("  vector path %s: not on this CPU, not tested here\n", motor::vector_path_name(path));
    }
    for (const std::string& mesh : meshes)
        for (const char* file : {"scenes/report.json", "scenes/bench.json"})
            for (const auto mode : {motor::ShadingMode::phong, motor::ShadingMode::gouraud, motor::ShadingMode::flat}) {
                const motor::Scene scene = motor::load_scene(asset(file), {"", mesh});
                const motor::FastScene fast = motor::prepare_fast(scene);
                motor::RenderOptions options = motor::render_options(scene);
                options.shading = mode;
                const int camera = 1 % static_cast<int>(scene.cameras.size());
                const motor::Framebuffer plain = plain_frame(scene, camera, options, 333, 251);
                for (const VectorPath path : every_path) {
                    if (!motor::vector_path_supported(path)) continue;
                    SCOPED_TRACE(std::string(motor::vector_path_name(path)) + ", " + file +
                                 (mesh.empty() ? "" : ", 69k") + ", mode " + std::to_string(static_cast<int>(mode)));
                    motor::FastOptions f;
                    f.vector_path = path;
                    motor::FastFrame frame;
                    EXPECT_TRUE(same_bits(fast_frame(fast, camera, options, 333, 251, f, &frame), plain));
                    EXPECT_EQ(frame.counts().vector_path, path);
                    EXPECT_TRUE(motor::test::same_pixels(motor::test::fast_image(fast, camera, options, 333, 251, f),
                                                         plain.to_image()));
                }
            }
    EXPECT_GE(paths_run, 1);  // sse2 runs everywhere
}

TEST(FastPaths, TheWidestByDefaultOrWhatTheEnvironmentSays) {
    motor::test::points(1);
    unsetenv("MOTOR_VECTOR_PATH");
    const motor::Scene scene = motor::load_scene(asset("scenes/bench.json"));
    const motor::FastScene fast = motor::prepare_fast(scene);
    const motor::RenderOptions options = motor::render_options(scene);
    motor::FastFrame frame;
    fast_frame(fast, 0, options, 64, 64, {}, &frame);
    EXPECT_EQ(frame.counts().vector_path, motor::widest_vector_path());
    {
        const PathFromTheEnvironment sse2("sse2");
        fast_frame(fast, 0, options, 64, 64, {}, &frame);
        EXPECT_EQ(frame.counts().vector_path, VectorPath::sse2);
    }
    {
        const PathFromTheEnvironment unknown("avx1024");
        EXPECT_THROW(fast_frame(fast, 0, options, 64, 64), motor::Error);
    }
    for (const VectorPath path : every_path)
        if (!motor::vector_path_supported(path)) {
            motor::FastOptions f;
            f.vector_path = path;
            EXPECT_THROW(fast_frame(fast, 0, options, 64, 64, f), motor::Error);
        }
}
