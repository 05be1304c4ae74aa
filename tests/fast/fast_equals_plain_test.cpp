// render_fast() against render(): the same frame bit for bit — every colour channel and every
// depth key — on the benchmark scene, the report's scene from its three cameras (textured
// faces), every shading mode and option the fast path takes, several objects at once,
// triangles clipped by the near plane, an orthographic camera; and the options it does not
// take drawn by render() itself.

#include <filesystem>
#include <string>

#include "fast_helpers.hpp"
#include "motor/error.hpp"
#include "motor/texture.hpp"

namespace {

using motor::test::asset;
using motor::test::fast_frame;
using motor::test::plain_frame;
using motor::test::same_bits;

motor::Scene load(const std::string& relative, const std::string& mesh = "") {
    return motor::load_scene(asset(relative), {"", mesh});
}

/// A scene with three objects (two bunnies and the textured cube) and three cameras: one so
/// close that the near plane cuts the bunny (and its vertices behind the eye), one
/// orthographic, one looking down from the side.
motor::Scene crowded_scene() {
    const std::string text = R"({
      "image": {"width": 360, "height": 270},
      "background": [0.1, 0.2, 0.3],
      "materials": [
        {"name": "m1", "ambient": 0.05, "diffuse": 0.5, "specular": 0.7, "shininess": 32,
         "texture": "textures/material1.png"},
        {"name": "m2", "ambient": 0.23125, "diffuse": 0.2775, "specular": 0.773911, "shininess": 89.6}
      ],
      "meshes": [
        {"name": "bunny", "path": "meshes/bunny.obj", "normalize": "unit_radius", "material": "m2"},
        {"name": "cube", "path": "meshes/cube.obj", "normals": "faces", "rotation": [25, -35, 0],
         "translation": [1.2, 0, -0.5], "material": "m1", "textured_faces": "all"},
        {"name": "small bunny", "path": "meshes/bunny.obj", "normalize": "unit_radius", "radius": 0.6,
         "rotation": [0, 120, 0], "translation": [-1.3, 0.4, -0.8], "material": "m1",
         "textured_faces": {"nearest": [0, 0, 0.6], "count": 200}}
      ],
      "lights": [
        {"name": "white", "position": [2, 2, 2]},
        {"name": "blue", "position": [-2, 0, 1], "color": [0, 0, 1]},
        {"name": "red", "position": [0, -3, 2], "color": [1, 0.2, 0.1], "intensity": 0.7}
      ],
      "cameras": [
        {"name": "close", "world_to_camera": [[1, 0, 0, 0], [0, 1, 0, -0.2], [0, 0, 1, -0.6]]},
        {"name": "ortho", "eye": [0.5, 0.8, 3], "target": [0, 0, 0], "projection": "orthographic",
         "half_height": 1.6},
        {"name": "above", "eye": [2.5, 2.2, 2.5], "target": [0, 0, 0], "fov_y": 50}
      ]
    })";
    return motor::parse_scene(text, "crowded.json", asset("scenes"), {asset("").string(), ""});
}

}  // namespace

TEST(FastEqualsPlain, BenchSceneBitForBit) {
    motor::test::points(3);
    const motor::Scene scene = load("scenes/bench.json");
    const motor::FastScene fast = motor::prepare_fast(scene);
    const motor::RenderOptions options = motor::render_options(scene);
    for (const auto& [w, h] : {std::pair{400, 400}, std::pair{333, 250}, std::pair{1920, 1080}}) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        motor::RenderStats stats;
        const motor::Framebuffer a = fast_frame(fast, 0, options, w, h, {}, nullptr, &stats);
        const motor::Framebuffer b = plain_frame(scene, 0, options, w, h);
        EXPECT_TRUE(same_bits(a, b));
        EXPECT_EQ(stats.pixels_covered, motor::test::covered_pixels(b));
        EXPECT_GT(stats.pixels_covered, w * h / 10);  // the bunny is there
    }
}

TEST(FastEqualsPlain, TinyTrianglesOnSmallImages) {
    motor::test::points(2);
    // The bunny on a few dozen pixels: nearly every triangle's box holds at most 2 × 2
    // centres, the case the cull pass tests in its vector loop. Back faces kept or culled (both
    // windings), sub-pixel grids of 8, 4 and 0 bits and one of 12 (beyond the vector test's
    // 10 bits: the scalar test takes them).
    const motor::Scene scene = load("scenes/bench.json");
    const motor::FastScene fast = motor::prepare_fast(scene);
    for (const int bits : {8, 4, 0, 12})
        for (const auto& [w, h] : {std::pair{64, 64}, std::pair{97, 53}, std::pair{31, 31}})
            for (const bool cull_back : {true, false}) {
                SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + ", bits " + std::to_string(bits) +
                             (cull_back ? ", back faces culled" : ", back faces kept"));
                motor::RenderOptions options = motor::render_options(scene);
                options.raster.subpixel_bits = bits;
                motor::FastOptions fast_options;
                fast_options.cull_back_faces = cull_back;
                motor::FastFrame frame;
                motor::RenderStats stats;
                const motor::Framebuffer a = fast_frame(fast, 0, options, w, h, fast_options, &frame, &stats);
                const motor::Framebuffer b = plain_frame(scene, 0, options, w, h);
                EXPECT_TRUE(same_bits(a, b));
                EXPECT_GT(frame.counts().culled_small, 100);  // most triangles fall between centres
                EXPECT_GT(stats.pixels_covered, w * h / 10);
            }
}

TEST(FastEqualsPlain, ReportSceneEveryCameraWithItsTexturedFaces) {
    motor::test::points(3);
    const motor::Scene scene = load("scenes/report.json");
    const motor::FastScene fast = motor::prepare_fast(scene);
    const motor::RenderOptions options = motor::render_options(scene);
    long long textured_pixels = 0;
    for (int camera = 0; camera < 3; ++camera) {
        SCOPED_TRACE("camera " + std::to_string(camera + 1));
        motor::FastFrame frame;
        const motor::Framebuffer a = fast_frame(fast, camera, options, 400, 400, motor::test::keeping(), &frame);
        EXPECT_TRUE(same_bits(a, plain_frame(scene, camera, options, 400, 400)));
        for (int y = 0; y < 400; ++y)
            for (int x = 0; x < 400; ++x) {
                const int t = frame.triangle_at(x, y);
                if (t >= 0 && motor::carries_texture(scene.objects[0].mesh.triangles[static_cast<std::size_t>(t)]))
                    ++textured_pixels;
            }
    }
    EXPECT_GT(textured_pixels, 100);  // the comparison did cover sampled pixels
}

TEST(FastEqualsPlain, EveryShadingModeAndOption) {
    motor::test::points(3);
    const motor::Scene scene = load("scenes/report.json");
    const motor::FastScene fast = motor::prepare_fast(scene);
    const motor::RenderOptions base = motor::render_options(scene);
    struct Case {
        const char* name;
        void (*change)(motor::RenderOptions&);
    };
    const Case cases[] = {
        {"gouraud", [](motor::RenderOptions& o) { o.shading = motor::ShadingMode::gouraud; }},
        {"flat", [](motor::RenderOptions& o) { o.shading = motor::ShadingMode::flat; }},
        {"blinn-phong", [](motor::RenderOptions& o) { o.specular = motor::SpecularModel::blinn_phong; }},
        {"affine", [](motor::RenderOptions& o) { o.raster.interpolation = motor::Interpolation::affine; }},
        {"scene culls back faces", [](motor::RenderOptions& o) { o.raster.cull = motor::CullMode::back; }},
        {"nearest, clamp", [](motor::RenderOptions& o) { o.sampler = {motor::Filter::nearest, motor::Wrap::clamp}; }},
        {"no textures", [](motor::RenderOptions& o) { o.textures = false; }},
        {"subpixel 0", [](motor::RenderOptions& o) { o.raster.subpixel_bits = 0; }},
        {"subpixel 4", [](motor::RenderOptions& o) { o.raster.subpixel_bits = 4; }},
        {"subpixel 12", [](motor::RenderOptions& o) { o.raster.subpixel_bits = 12; }},
        {"gouraud, blinn, affine",
         [](motor::RenderOptions& o) {
             o.shading = motor::ShadingMode::gouraud;
             o.specular = motor::SpecularModel::blinn_phong;
             o.raster.interpolation = motor::Interpolation::affine;
         }},
    };
    for (const Case& c : cases)
        for (int camera : {0, 1}) {
            SCOPED_TRACE(std::string(c.name) + ", camera " + std::to_string(camera + 1));
            motor::RenderOptions options = base;
            c.change(options);
            EXPECT_TRUE(same_bits(fast_frame(fast, camera, options, 400, 400),
                                  plain_frame(scene, camera, options, 400, 400)));
        }
}

TEST(FastEqualsPlain, SeveralObjectsNearPlaneClippingAndOrthographic) {
    motor::test::points(3);
    const motor::Scene scene = crowded_scene();
    const motor::FastScene fast = motor::prepare_fast(scene);
    for (const auto mode : {motor::ShadingMode::phong, motor::ShadingMode::gouraud, motor::ShadingMode::flat})
        for (int camera = 0; camera < 3; ++camera) {
            SCOPED_TRACE("mode " + std::to_string(static_cast<int>(mode)) + ", camera " + std::to_string(camera + 1));
            motor::RenderOptions options = motor::render_options(scene);
            options.shading = mode;
            motor::FastFrame frame;
            motor::RenderStats fast_stats;
            const motor::Framebuffer a = fast_frame(fast, camera, options, scene.width, scene.height,
                                                    motor::test::keeping(), &frame, &fast_stats);
            const motor::Framebuffer b = plain_frame(scene, camera, options, scene.width, scene.height);
            EXPECT_TRUE(same_bits(a, b));
            if (camera == 0) {
                // The near plane cuts the bunny: those triangles take the exact slow path, and
                // the closed mesh keeps its back faces (the eye is inside it).
                EXPECT_GT(frame.counts().slow_path, 0);
                EXPECT_GT(fast_stats.clipped_cut, 0);
            }
            // Every object shows somewhere.
            std::array<bool, 3> seen{};
            for (int y = 0; y < scene.height; ++y)
                for (int x = 0; x < scene.width; ++x)
                    if (const int o = frame.object_at(x, y); o >= 0) seen[static_cast<std::size_t>(o)] = true;
            if (camera > 0) {
                EXPECT_TRUE(seen[0] && seen[1] && seen[2]);
            }
        }
}

TEST(FastEqualsPlain, OptionsItDoesNotTakeAreDrawnByRender) {
    motor::test::points(2);
    const motor::Scene scene = load("scenes/report.json");
    const motor::FastScene fast = motor::prepare_fast(scene);
    for (int which = 0; which < 2; ++which) {
        motor::RenderOptions options = motor::render_options(scene);
        if (which == 0) options.raster.stepping = motor::EdgeStepping::incremental;
        else options.raster.subpixel_bits = -1;
        motor::FastFrame frame;
        const motor::Framebuffer a = fast_frame(fast, 0, options, 400, 400, {}, &frame);
        EXPECT_TRUE(frame.counts().fell_back);
        EXPECT_TRUE(same_bits(a, plain_frame(scene, 0, options, 400, 400)));
        EXPECT_FALSE(frame.can_reshade());
        motor::Framebuffer target = a;
        EXPECT_THROW(motor::reshade(fast, frame, target), motor::Error);
    }
}

TEST(FastEqualsPlain, BadInputFailsAsRenderDoes) {
    motor::test::points(1);
    const motor::Scene scene = load("scenes/bench.json");
    const motor::FastScene fast = motor::prepare_fast(scene);
    motor::Framebuffer target(64, 64);
    const motor::RenderOptions options = motor::render_options(scene);
    EXPECT_THROW(motor::render(scene, 1, options, target), motor::Error);
    EXPECT_THROW(motor::render_fast(fast, 1, options, target), motor::Error);
    EXPECT_THROW(motor::render_fast(fast, -1, options, target), motor::Error);
    EXPECT_THROW(motor::render_fast(motor::FastScene{}, 0, options, target), motor::Error);
    // The convenience form prepares the scene itself.
    EXPECT_TRUE(same_bits([&] {
        motor::Framebuffer f(64, 64);
        motor::render_fast(scene, 0, options, f);
        return f;
    }(), plain_frame(scene, 0, options, 64, 64)));
}

TEST(FastEqualsPlain, The69kBunnyWhenPresent) {
    motor::test::points(2);
    const std::filesystem::path mesh = asset("large/bunny69k.obj");
    if (!std::filesystem::exists(mesh)) GTEST_SKIP() << "make assets-large makes " << mesh;
    const motor::Scene scene = load("scenes/bench.json", mesh.string());
    const motor::FastScene fast = motor::prepare_fast(scene);
    const motor::RenderOptions options = motor::render_options(scene);
    EXPECT_TRUE(fast.meshes[0].closed);
    EXPECT_TRUE(same_bits(fast_frame(fast, 0, options, 400, 400), plain_frame(scene, 0, options, 400, 400)));
}
