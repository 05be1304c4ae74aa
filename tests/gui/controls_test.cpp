// The window's keys and overlay without a window (controls.hpp, overlay.hpp): what the
// screenshot test (window_test.py) relies on, checked where no X server is needed.

#include <string>

#include "motor/controls.hpp"
#include "motor/error.hpp"
#include "motor/framebuffer.hpp"
#include "motor/overlay.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "test_support.hpp"

namespace {

motor::Scene report_scene() { return motor::load_scene(motor::test::asset("scenes/report.json")); }

motor::Image draw(const motor::Scene& scene, int camera) {
    motor::Framebuffer frame(96, 96);  // small: the comparisons are exact, the size is not the point
    motor::render(scene, camera, motor::render_options(scene), frame);
    return frame.to_image();
}

std::string error_of(motor::Controls& controls, const std::string& keys, const motor::Scene& scene) {
    try {
        motor::play_controls(controls, keys, scene);
    } catch (const motor::Error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(Controls, EachKeyChangesWhatItSaysAndAsksForTheLeastWork) {
    motor::test::points(2);
    const motor::Scene scene = report_scene();
    motor::Controls c = motor::initial_controls(scene);
    ASSERT_EQ(scene.objects[0].material, 1);  // the report's scene starts with material 2
    EXPECT_FALSE(c.material.has_value());
    EXPECT_EQ(c.shading, motor::ShadingMode::phong);
    EXPECT_EQ(c.interpolation, motor::Interpolation::perspective);

    EXPECT_EQ(motor::press_control(c, 'm', scene), motor::KeyEffect::redraw);
    EXPECT_EQ(c.material, 0);
    EXPECT_EQ(motor::press_control(c, 'M', scene), motor::KeyEffect::redraw);
    EXPECT_EQ(c.material, 1);  // two materials: M comes back

    const motor::ShadingMode cycle[] = {motor::ShadingMode::flat, motor::ShadingMode::gouraud,
                                        motor::ShadingMode::phong, motor::ShadingMode::flat};
    for (motor::ShadingMode expected : cycle) {
        EXPECT_EQ(motor::press_control(c, 'S', scene), motor::KeyEffect::redraw);
        EXPECT_EQ(c.shading, expected);
    }
    EXPECT_EQ(motor::press_control(c, 't', scene), motor::KeyEffect::redraw);
    EXPECT_EQ(c.interpolation, motor::Interpolation::affine);
    EXPECT_EQ(motor::press_control(c, 'T', scene), motor::KeyEffect::redraw);
    EXPECT_EQ(c.interpolation, motor::Interpolation::perspective);

    // The report's keys go through press_keys; only B leaves the geometry as it was.
    EXPECT_EQ(motor::press_control(c, '3', scene), motor::KeyEffect::redraw);
    EXPECT_EQ(c.view.camera, 2);
    EXPECT_EQ(motor::press_control(c, 'r', scene), motor::KeyEffect::redraw);
    EXPECT_EQ(c.view.turn_y, 30.0f);
    EXPECT_EQ(motor::press_control(c, 'b', scene), motor::KeyEffect::relight);
    EXPECT_FALSE(c.view.blue_on);
    EXPECT_EQ(motor::press_control(c, 'q', scene), motor::KeyEffect::quit);
    EXPECT_EQ(motor::press_control(c, 'x', scene), motor::KeyEffect::none);
    EXPECT_EQ(motor::press_control(c, '4', scene), motor::KeyEffect::none);
}

TEST(Controls, KeysDrawWhatTheOptionsDraw) {
    motor::test::points(3);
    // --keys MST against the same settings made by hand on the scene (as --material 1
    // --shading flat and "interpolation": "affine" would): the images must be equal.
    motor::Scene by_keys = report_scene();
    motor::Controls c = motor::initial_controls(by_keys);
    motor::play_controls(c, "2MSTB", by_keys);
    motor::apply_controls(by_keys, c);

    motor::Scene by_hand = report_scene();
    by_hand.objects[0].material = 0;
    by_hand.shading = motor::ShadingMode::flat;
    by_hand.interpolation = motor::Interpolation::affine;
    motor::find_light(by_hand, "blue")->on = false;

    EXPECT_EQ(c.view.camera, 1);
    EXPECT_TRUE(draw(by_keys, c.view.camera).pixels == draw(by_hand, 1).pixels);
    // And the keys did change something: the scene as loaded draws another picture.
    const motor::Scene plain = report_scene();
    EXPECT_FALSE(draw(plain, 1).pixels == draw(by_hand, 1).pixels);
}

TEST(Controls, BadKeysAreNamedWithTheirPlaceInTheWholeSequence) {
    motor::test::points(2);
    motor::Scene scene = report_scene();
    motor::Controls c = motor::initial_controls(scene);
    EXPECT_EQ(error_of(c, "MS2X", scene),
              "key 4 of \"MS2X\": unknown key 'X' (the keys are 1, 2, 3, R, B, M, S and T)");
    EXPECT_EQ(error_of(c, "Rq", scene),
              "key 2 of \"Rq\": unknown key 'q' (the keys are 1, 2, 3, R, B, M, S and T)");
    scene.cameras.resize(1);
    EXPECT_EQ(error_of(c, "TR2", scene),
              scene.file + ": key 3 of \"TR2\": the scene has no camera 2 (it has 1)");
    scene.lighting.lights.pop_back();  // the blue one
    EXPECT_EQ(error_of(c, "MB", scene), scene.file + ": key 2 of \"MB\": the scene has no light named \"blue\"");
}

TEST(Overlay, DrawsOnlyInsideItsBoxWhiteTextOnADarkenedGround) {
    motor::test::points(2);
    const motor::Rgb8 ground{200, 120, 40};
    motor::Image image(300, 200, ground);
    const motor::OverlayBox box = motor::draw_overlay(image, "camera 1\nlast frame 3.2 ms", 1);
    EXPECT_EQ(box.x0, 0);
    EXPECT_EQ(box.y0, 0);
    EXPECT_GT(box.x1, 40);  // "last frame 3.2 ms" is 17 characters of about 6 pixels
    EXPECT_LT(box.x1, 150);
    EXPECT_GT(box.y1, 20);  // two lines of 12 pixels
    EXPECT_LT(box.y1, 60);
    const motor::Rgb8 dark{50, 30, 10};
    int white = 0, other = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const motor::Rgb8 p = image.at(x, y);
            const bool inside = x < box.x1 && y < box.y1;
            if (!inside) {
                if (!(p == ground)) ++other;
            } else if (p == motor::Rgb8{255, 255, 255}) {
                ++white;
            } else if (!(p == dark)) {
                ++other;
            }
        }
    EXPECT_EQ(other, 0);
    EXPECT_GT(white, 100);

    // Doubled: the same text, each font pixel 2×2.
    motor::Image twice(300, 200, ground);
    const motor::OverlayBox big = motor::draw_overlay(twice, "camera 1\nlast frame 3.2 ms", 2);
    EXPECT_EQ(big.x1, 2 * box.x1);
    EXPECT_EQ(big.y1, 2 * box.y1);
    int white_twice = 0;
    for (const motor::Rgb8& p : twice.pixels) white_twice += p == motor::Rgb8{255, 255, 255};
    EXPECT_EQ(white_twice, 4 * white);

    // A box larger than the image is clipped to it.
    motor::Image tiny(10, 5, ground);
    const motor::OverlayBox clipped = motor::draw_overlay(tiny, "a long line of text");
    EXPECT_EQ(clipped.x1, 10);
    EXPECT_EQ(clipped.y1, 5);
}
