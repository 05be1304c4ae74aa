// Re-shading from the visibility buffer: after the blue light is toggled (the report's key),
// reshade() gives the frame a full render gives, without rasterising again.

#include "fast_helpers.hpp"
#include "motor/error.hpp"

namespace {

using motor::test::asset;
using motor::test::fast_frame;
using motor::test::plain_frame;
using motor::test::same_bits;

void toggle_blue(motor::Scene& scene) {
    motor::Light* blue = motor::find_light(scene, "blue");
    ASSERT_NE(blue, nullptr);
    blue->on = !blue->on;
}

}  // namespace

TEST(FastReshade, BlueLightToggledEqualsAFullRender) {
    motor::test::points(3);
    for (const char* file : {"scenes/bench.json", "scenes/report.json"})
        for (const auto mode : {motor::ShadingMode::phong, motor::ShadingMode::gouraud, motor::ShadingMode::flat}) {
            SCOPED_TRACE(std::string(file) + ", mode " + std::to_string(static_cast<int>(mode)));
            motor::Scene scene = motor::load_scene(asset(file));
            const motor::FastScene fast = motor::prepare_fast(scene);
            motor::RenderOptions options = motor::render_options(scene);
            options.shading = mode;
            motor::FastFrame frame;
            motor::Framebuffer target(400, 400);
            motor::render_fast(fast, 0, options, target, motor::test::keeping(), &frame);
            const motor::Framebuffer with_blue = target;
            toggle_blue(scene);
            const motor::RenderStats stats = motor::reshade(fast, frame, target);
            EXPECT_EQ(stats.drawn, 0);  // nothing rasterised
            EXPECT_EQ(stats.pixels_covered, motor::test::covered_pixels(target));
            EXPECT_TRUE(same_bits(target, fast_frame(fast, 0, options, 400, 400)));
            EXPECT_TRUE(same_bits(target, plain_frame(scene, 0, options, 400, 400)));
            EXPECT_FALSE(same_bits(target, with_blue));  // the light did change the picture
            toggle_blue(scene);
            motor::reshade(fast, frame, target);
            EXPECT_TRUE(same_bits(target, with_blue));
        }
}

TEST(FastReshade, RefusesAFrameItCannotUse) {
    motor::test::points(1);
    const motor::Scene scene = motor::load_scene(asset("scenes/bench.json"));
    const motor::FastScene fast = motor::prepare_fast(scene);
    motor::FastFrame empty;
    motor::Framebuffer target(400, 400);
    EXPECT_FALSE(empty.can_reshade());
    EXPECT_THROW(motor::reshade(fast, empty, target), motor::Error);
    motor::FastFrame frame;
    motor::render_fast(fast, 0, motor::render_options(scene), target, motor::test::keeping(), &frame);
    EXPECT_TRUE(frame.can_reshade());
    motor::Framebuffer other(200, 200);
    EXPECT_THROW(motor::reshade(fast, frame, other), motor::Error);
    const motor::FastScene another = motor::prepare_fast(scene);
    EXPECT_THROW(motor::reshade(another, frame, target), motor::Error);
}

TEST(FastReshade, IntoTheImageAndWithoutAKeptBuffer) {
    motor::test::points(2);
    motor::Scene scene = motor::load_scene(asset("scenes/report.json"));
    const motor::FastScene fast = motor::prepare_fast(scene);
    const motor::RenderOptions options = motor::render_options(scene);
    for (const bool keep : {true, false}) {
        SCOPED_TRACE(keep ? "visibility kept" : "nothing kept");
        motor::FastOptions f;
        f.keep_visibility = keep;
        motor::FastFrame frame;
        motor::Image target(400, 300);
        motor::render_fast(fast, 0, options, target, f, &frame);
        EXPECT_EQ(frame.can_reshade(), keep);
        toggle_blue(scene);
        const motor::RenderStats stats = motor::reshade(fast, frame, target, f);
        // Without the buffer, the frame is drawn again: its triangles are rasterised.
        EXPECT_EQ(stats.drawn > 0, !keep);
        EXPECT_TRUE(motor::test::same_pixels(target, plain_frame(scene, 0, options, 400, 300).to_image()));
        toggle_blue(scene);
        motor::Image wrong(300, 400);
        EXPECT_THROW(motor::reshade(fast, frame, wrong, f), motor::Error);
    }
}
