// The image does not depend on how the work is split: 1, 2, 3 or 7 threads, square tiles of
// 1 to 400 pixels (a triangle then spans many tiles), bit for bit, into a Framebuffer and
// into the 8-bit image — each pixel sees its triangles in mesh order whoever scans its tile.

#include "fast_helpers.hpp"

using motor::test::fast_frame;
using motor::test::same_bits;

TEST(FastThreads, BitIdenticalForAnyThreadCount) {
    motor::test::points(3);
    for (const char* file : {"scenes/bench.json", "scenes/report.json"}) {
        SCOPED_TRACE(file);
        const motor::Scene scene = motor::load_scene(motor::test::asset(file));
        const motor::FastScene fast = motor::prepare_fast(scene);
        for (const auto mode : {motor::ShadingMode::phong, motor::ShadingMode::gouraud}) {
            motor::RenderOptions options = motor::render_options(scene);
            options.shading = mode;
            motor::FastOptions one;
            one.threads = 1;
            const motor::Framebuffer reference = fast_frame(fast, 1 % static_cast<int>(scene.cameras.size()), options,
                                                            400, 300, one);
            for (int threads : {2, 3, 7}) {
                SCOPED_TRACE(std::to_string(threads) + " threads");
                motor::FastOptions f;
                f.threads = threads;
                motor::FastFrame frame;
                EXPECT_TRUE(same_bits(fast_frame(fast, 1 % static_cast<int>(scene.cameras.size()), options, 400, 300,
                                                 f, &frame),
                                      reference));
                EXPECT_EQ(frame.counts().threads, threads);
            }
        }
    }
}

TEST(FastThreads, BitIdenticalForAnyTileSize) {
    motor::test::points(2);
    const motor::Scene scene = motor::load_scene(motor::test::asset("scenes/report.json"));
    const motor::FastScene fast = motor::prepare_fast(scene);
    const motor::RenderOptions options = motor::render_options(scene);
    const motor::Framebuffer plain = motor::test::plain_frame(scene, 0, options, 400, 300);
    const motor::Image plain_image = plain.to_image();
    motor::FastOptions f;
    // One tile, tiles of one pixel (every triangle in many), sizes that do not divide the
    // image, the default; with the record kept and not.
    for (int size : {400, 1, 7, 37, 0}) {
        for (int threads : {1, 3}) {
            for (const bool keep : {false, true}) {
                SCOPED_TRACE(std::to_string(size) + " pixels a tile, " + std::to_string(threads) + " threads" +
                             (keep ? ", visibility kept" : ""));
                f.tile_size = size;
                f.threads = threads;
                f.keep_visibility = keep;
                motor::FastFrame frame;
                EXPECT_TRUE(same_bits(fast_frame(fast, 0, options, 400, 300, f, &frame), plain));
                const int side = size > 0 ? size : frame.counts().tile_size;
                EXPECT_EQ(frame.counts().tiles, ((400 + side - 1) / side) * ((300 + side - 1) / side));
                EXPECT_TRUE(motor::test::same_pixels(motor::test::fast_image(fast, 0, options, 400, 300, f),
                                                     plain_image));
            }
        }
    }
}
