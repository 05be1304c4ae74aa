// The skips: each leaves the image as it is (bit for bit) and does skip something; the box
// test never drops a triangle that render() would draw a pixel of; back faces go only on
// closed meshes, whatever way the camera turns them; whole meshes outside the view go.

#include <bit>
#include <random>

#include "fast_helpers.hpp"
#include "motor/obj.hpp"
#include "motor/raster.hpp"

namespace {

using motor::test::asset;
using motor::test::fast_frame;
using motor::test::plain_frame;
using motor::test::same_bits;

/// Each skip turned off in turn.
std::vector<std::pair<std::string, motor::FastOptions>> skips_off() {
    std::vector<std::pair<std::string, motor::FastOptions>> cases;
    motor::FastOptions f;
    f.cull_back_faces = false;
    cases.emplace_back("cull_back_faces off", f);
    f = {};
    f.cull_frustum = false;
    cases.emplace_back("cull_frustum off", f);
    f = {};
    f.cull_small = false;
    cases.emplace_back("cull_small off", f);
    f = {};
    f.visibility_buffer = false;
    cases.emplace_back("visibility_buffer off", f);
    f = {};
    f.specialise = false;
    cases.emplace_back("specialise off", f);
    f.cull_back_faces = f.cull_frustum = f.cull_small = f.visibility_buffer = false;
    cases.emplace_back("every skip off", f);
    return cases;
}

}  // namespace

TEST(FastSkips, EachSkipLeavesTheImageAsItIs) {
    motor::test::points(4);
    for (const char* file : {"scenes/bench.json", "scenes/report.json"}) {
        SCOPED_TRACE(file);
        const motor::Scene scene = motor::load_scene(asset(file));
        const motor::FastScene fast = motor::prepare_fast(scene);
        const motor::RenderOptions options = motor::render_options(scene);
        motor::FastFrame on;
        motor::RenderStats on_stats;
        const motor::Framebuffer all = fast_frame(fast, 0, options, 400, 400, {}, &on, &on_stats);
        // The skips did skip: half the bunny faces away, some triangles hold no pixel
        // centre, each visible pixel was shaded once, powf only where the highlight matters.
        EXPECT_GT(on.counts().culled_back, static_cast<long long>(scene.objects[0].mesh.triangles.size()) / 3);
        EXPECT_GT(on.counts().culled_small, 0);
        EXPECT_EQ(on_stats.fragments_shaded, on_stats.pixels_covered);
        EXPECT_LT(on.counts().powf_calls, on_stats.pixels_covered);
        for (const auto& [name, f] : skips_off()) {
            SCOPED_TRACE(name);
            motor::FastFrame off;
            motor::RenderStats off_stats;
            EXPECT_TRUE(same_bits(fast_frame(fast, 0, options, 400, 400, f, &off, &off_stats), all));
            if (!f.cull_back_faces) {
                EXPECT_EQ(off.counts().culled_back, 0);
            }
            if (!f.cull_small) {
                EXPECT_EQ(off.counts().culled_small, 0);
            }
            if (!f.visibility_buffer) {
                EXPECT_GT(off_stats.fragments_shaded, off_stats.pixels_covered);
            }
        }
    }
}

TEST(FastSkips, MeshesOutsideTheViewAreDroppedWhole) {
    motor::test::points(2);
    const std::string text = R"({
      "materials": [{"name": "m", "ambient": 0.2, "diffuse": 0.5, "specular": 0.5, "shininess": 20}],
      "meshes": [
        {"path": "meshes/bunny.obj", "normalize": "unit_radius"},
        {"path": "meshes/bunny.obj", "normalize": "unit_radius", "translation": [0, 0, 4]},
        {"path": "meshes/bunny.obj", "normalize": "unit_radius", "translation": [6, 0, 0]},
        {"path": "meshes/bunny.obj", "normalize": "unit_radius", "translation": [1.9, 0, 0]}
      ],
      "lights": [{"name": "white", "position": [2, 2, 2]}],
      "cameras": [{"world_to_camera": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, -2.5]]}]
    })";
    const motor::Scene scene = motor::parse_scene(text, "four.json", asset("scenes"), {asset("").string(), ""});
    const motor::FastScene fast = motor::prepare_fast(scene);
    const motor::RenderOptions options = motor::render_options(scene);
    motor::FastFrame frame;
    const motor::Framebuffer a = fast_frame(fast, 0, options, 400, 400, {}, &frame);
    // Behind the eye and far to the right: dropped; half in the picture: kept.
    EXPECT_EQ(frame.counts().culled_frustum, 2 * static_cast<long long>(scene.objects[1].mesh.triangles.size()));
    EXPECT_TRUE(same_bits(a, plain_frame(scene, 0, options, 400, 400)));
    motor::FastOptions off;
    off.cull_frustum = false;
    EXPECT_TRUE(same_bits(fast_frame(fast, 0, options, 400, 400, off), a));
}

TEST(FastSkips, TheBoxTestNeverDropsATriangleRenderWouldDraw) {
    motor::test::points(3);
    // Small random triangles on the sub-pixel grid, around and across the device's edges.
    std::mt19937 rng(12345);
    const int width = 37, height = 23;
    long long dropped = 0, kept = 0;
    motor::EdgeBuffer edges;
    for (const int bits : {8, 4, 0}) {
        const int scale = 1 << bits;
        std::uniform_int_distribution<int> corner_x(-3 * scale, (width + 3) * scale), corner_y(-3 * scale, (height + 3) * scale);
        std::uniform_int_distribution<int> offset(-2 * scale, 2 * scale);
        motor::RasterOptions raster;
        raster.subpixel_bits = bits;
        for (int i = 0; i < 40000; ++i) {
            const int x = corner_x(rng), y = corner_y(rng);
            const std::array<motor::GridPoint, 3> g{motor::GridPoint{x, y}, motor::GridPoint{x + offset(rng), y + offset(rng)},
                                                    motor::GridPoint{x + offset(rng), y + offset(rng)}};
            std::array<motor::ScreenVertex, 3> v;
            for (int k = 0; k < 3; ++k)
                v[k] = {static_cast<float>(g[k].x) / static_cast<float>(scale),
                        static_cast<float>(g[k].y) / static_cast<float>(scale), 1.0f, 1.0f};
            long long fragments = 0;
            motor::scan_triangle(v, {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)},
                                 motor::Viewport{width, height}, raster, edges,
                                 [&](const motor::Fragment&) { ++fragments; });
            if (!motor::box_holds_pixel_centre(g, bits, width, height)) {
                ++dropped;
                EXPECT_EQ(fragments, 0) << "bits " << bits << ": (" << g[0].x << "," << g[0].y << ") (" << g[1].x
                                        << "," << g[1].y << ") (" << g[2].x << "," << g[2].y << ")";
            } else {
                ++kept;
            }
        }
    }
    EXPECT_GT(dropped, 10000);  // the test is not vacuous: many are dropped
    EXPECT_GT(kept, 10000);
}

TEST(FastSkips, GridCentresAreTheScanConvertersCentres) {
    motor::test::points(2);
    std::mt19937 rng(7);
    std::uniform_int_distribution<std::int32_t> any(-(1 << 23) + 1, (1 << 23) - 1), near(-3000, 3000);
    for (const int bits : {0, 1, 4, 8, 10, 16})
        for (int i = 0; i < 20000; ++i) {
            const std::int32_t g = i % 2 ? any(rng) : near(rng);
            const float v = static_cast<float>(g) / static_cast<float>(1 << bits);
            ASSERT_EQ(motor::grid_first_centre(g, bits, -(1 << 30), 1 << 30),
                      motor::first_centre_at_or_after(v, -(1 << 30), 1 << 30))
                << "g " << g << ", bits " << bits;
            ASSERT_EQ(motor::grid_first_centre(g, bits, 0, 400), motor::first_centre_at_or_after(v, 0, 400));
        }
}

TEST(FastSkips, GridRoundIsSnapInIntegers) {
    // Every float v·2^bits below 2^23 in a stride, halves and their neighbours among them.
    for (const int bits : {0, 1, 4, 8, 16}) {
        const float scale = static_cast<float>(1 << bits);
        for (std::uint32_t u = 0; u < std::bit_cast<std::uint32_t>(8388607.0f); u += 997) {
            for (const float scaled : {std::bit_cast<float>(u), -std::bit_cast<float>(u)}) {
                const float v = scaled / scale;  // exact: a power of two
                ASSERT_EQ(static_cast<float>(motor::grid_round(scaled)), motor::snap(v, bits) * scale)
                    << "scaled " << scaled << ", bits " << bits;
            }
        }
        for (int k = -2000; k <= 2000; ++k) {  // the halves themselves, where the rule shows
            const float half = static_cast<float>(k) + 0.5f;
            for (const float scaled : {half, std::nextafter(half, 0.0f), std::nextafter(half, 1e9f)})
                ASSERT_EQ(static_cast<float>(motor::grid_round(scaled)), motor::snap(scaled / scale, bits) * scale)
                    << "scaled " << scaled;
        }
    }
}

TEST(FastSkips, ClosedMeshesAreRecognised) {
    motor::test::points(2);
    const motor::Mesh bunny = motor::load_obj(asset("meshes/bunny.obj"));
    const motor::Mesh tetrahedron = motor::load_obj(asset("meshes/tetrahedron.obj"));
    const motor::Mesh cube = motor::load_obj(asset("meshes/cube.obj"));
    EXPECT_TRUE(motor::is_closed(bunny));
    EXPECT_TRUE(motor::is_closed(tetrahedron));
    EXPECT_TRUE(motor::is_closed(cube));
    EXPECT_FALSE(motor::is_closed(motor::load_obj(asset("meshes/quad_v.obj"))));
    motor::Mesh holed = bunny;
    holed.triangles.erase(holed.triangles.begin() + 100);
    EXPECT_FALSE(motor::is_closed(holed));
    motor::Mesh doubled = tetrahedron;
    doubled.triangles.push_back(doubled.triangles[0]);  // one edge twice the same way
    EXPECT_FALSE(motor::is_closed(doubled));
    motor::Mesh flipped = tetrahedron;
    std::swap(flipped.triangles[0].corners[1], flipped.triangles[0].corners[2]);
    EXPECT_FALSE(motor::is_closed(flipped));
    EXPECT_EQ(motor::prepare_fast(motor::load_scene(asset("scenes/bench.json"))).meshes[0].outward, 1);
}

TEST(FastSkips, BackFacesGoOnlyOnClosedMeshesAndWhicheverWayTheCameraTurns) {
    motor::test::points(2);
    // An open bunny keeps its back faces: through the hole they can be the nearest surface.
    motor::Scene open = motor::load_scene(asset("scenes/bench.json"));
    auto& triangles = open.objects[0].mesh.triangles;
    triangles.erase(triangles.begin() + 1000, triangles.begin() + 1100);
    const motor::FastScene fast_open = motor::prepare_fast(open);
    EXPECT_FALSE(fast_open.meshes[0].closed);
    motor::FastFrame frame;
    const motor::RenderOptions options = motor::render_options(open);
    for (const int camera : {0}) {
        EXPECT_TRUE(same_bits(fast_frame(fast_open, camera, options, 400, 400, {}, &frame),
                              plain_frame(open, camera, options, 400, 400)));
        EXPECT_EQ(frame.counts().culled_back, 0);
    }
    // A mirroring camera (x → −x) turns front faces clockwise on the screen: the cull
    // follows, and the image is still render()'s.
    motor::Scene mirrored = motor::load_scene(asset("scenes/bench.json"));
    mirrored.cameras[0].world_to_camera[0][0] = -1.0f;
    const motor::FastScene fast_mirrored = motor::prepare_fast(mirrored);
    EXPECT_TRUE(same_bits(fast_frame(fast_mirrored, 0, options, 400, 400, {}, &frame),
                          plain_frame(mirrored, 0, options, 400, 400)));
    EXPECT_GT(frame.counts().culled_back, 1000);
}
