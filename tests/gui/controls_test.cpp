// The window's keys and overlay without a window (controls.hpp, overlay.hpp): what the
// screenshot test (window_test.py) relies on, checked where no X server is needed.

#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "motor/controls.hpp"
#include "motor/error.hpp"
#include "motor/framebuffer.hpp"
#include "motor/overlay.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "motor/transform.hpp"
#include "test_support.hpp"

namespace {

motor::Scene report_scene() { return motor::load_scene(motor::test::asset("scenes/report.json")); }

motor::Image draw(const motor::Scene& scene, int camera) {
    motor::Framebuffer frame(96, 96);  // small: the comparisons are exact, the size is not the point
    motor::render(scene, camera, motor::render_options(scene), frame);
    return frame.to_image();
}

/// The camera that looks, after the controls are put into the scene.
glm::mat4 looking(motor::Scene& scene, const motor::Controls& c) {
    motor::apply_controls(scene, c);
    return scene.cameras[static_cast<std::size_t>(c.view.camera)].world_to_camera;
}

/// Where a camera matrix puts a world point.
glm::vec3 seen(const glm::mat4& world_to_camera, const glm::vec3& p) {
    return glm::vec3(world_to_camera * glm::vec4(p, 1.0f));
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
              "key 4 of \"MS2X\": unknown key 'X'"
              " (the keys are 1, 2, 3, R, B, M, S, T, + and -, and (dx,dy) for a drag)");
    EXPECT_EQ(error_of(c, "Rq", scene),
              "key 2 of \"Rq\": unknown key 'q'"
              " (the keys are 1, 2, 3, R, B, M, S, T, + and -, and (dx,dy) for a drag)");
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

TEST(Orbit, ADragOfNPixelsTurnsByHalfADegreeEachAndTheElevationStopsAtNinety) {
    motor::test::points(1);
    const motor::Orbit o = motor::dragged({}, 40, -10);
    EXPECT_EQ(o.azimuth, 40 * motor::orbit_degrees_per_pixel);
    EXPECT_EQ(o.azimuth, 20.0f);
    EXPECT_EQ(o.elevation, -5.0f);
    EXPECT_EQ(o.zoom, 0);
    EXPECT_EQ(motor::dragged(o, -40, 10), motor::Orbit{});  // back where the button went down
    EXPECT_EQ(motor::dragged({}, 0, 179).elevation, 89.5f);
    EXPECT_EQ(motor::dragged({}, 0, 181).elevation, 90.0f);
    EXPECT_EQ(motor::dragged({}, 0, -5000).elevation, -90.0f);
    EXPECT_EQ(motor::dragged({}, 1000, 0).azimuth, 500.0f);  // the azimuth goes round and round

    // --keys spells a drag (dx,dy); two drags add up.
    const motor::Scene scene = report_scene();
    motor::Controls c = motor::initial_controls(scene);
    EXPECT_EQ(motor::drag_keys(40, -10), "(40,-10)");
    motor::play_controls(c, "(40,-10)R" + motor::drag_keys(40, -10), scene);
    EXPECT_EQ(c.orbit.azimuth, 40.0f);
    EXPECT_EQ(c.orbit.elevation, -10.0f);
    EXPECT_EQ(c.view.turn_y, 30.0f);
}

TEST(Orbit, TheEyeTurnsAboutTheVerticalAndTiltsAboutTheCentreAtItsDistance) {
    motor::test::points(2);
    motor::Scene scene = report_scene();
    motor::Controls c = motor::initial_controls(scene);
    const glm::vec3 centre = c.centre;
    EXPECT_EQ(centre, motor::meshes_centre(scene));
    const glm::mat4 loaded = c.loaded_cameras[0];
    const glm::vec3 eye0(glm::inverse(loaded) * glm::vec4(0, 0, 0, 1));

    // 180 pixels right: 90°. The meshes turn +90° about the vertical through the centre, so
    // the eye goes round it by −90°, at the same height and distance.
    motor::play_controls(c, "(180,0)", scene);
    const glm::mat4 turned = looking(scene, c);
    const glm::vec3 eye(glm::inverse(turned) * glm::vec4(0, 0, 0, 1));
    const glm::vec3 expected = centre + glm::vec3(motor::rotation_y(-90.0f) * glm::vec4(eye0 - centre, 0.0f));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(eye[i], expected[i], 1e-5f) << "axis " << i;
    // The centre stays where the camera saw it: an orbit about it.
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(seen(turned, centre)[i], seen(loaded, centre)[i], 1e-5f);

    // Then 60 pixels down: 30° of elevation. Camera 1 looked level (along −z); now it looks
    // 30° down, still at the centre as before.
    motor::play_controls(c, "(0,60)", scene);
    const glm::mat4 tilted = looking(scene, c);
    const glm::vec3 forward = -glm::vec3(tilted[0][2], tilted[1][2], tilted[2][2]);  // −(third row)
    EXPECT_NEAR(forward.y, -std::sin(glm::radians(30.0f)), 1e-6f);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(seen(tilted, centre)[i], seen(loaded, centre)[i], 1e-5f);
}

TEST(Orbit, EachNotchIsAQuarterOfAHalvingOfTheDistanceUntilTheClamps) {
    motor::test::points(2);
    motor::Scene scene = report_scene();
    motor::Controls c = motor::initial_controls(scene);
    const float d0 = glm::length(seen(c.loaded_cameras[0], c.centre));
    ASSERT_GT(d0, 1.0f);
    EXPECT_EQ(motor::zoom_factor(4), 0.5f);
    EXPECT_EQ(motor::zoom_factor(-12), 8.0f);
    for (int k = 1; k <= 16; ++k) {
        EXPECT_EQ(motor::press_control(c, '+', scene), motor::KeyEffect::redraw);
        const int notches = std::min(k, motor::max_zoom_notches);
        EXPECT_EQ(c.orbit.zoom, notches);
        const glm::mat4 w = looking(scene, c);
        EXPECT_NEAR(glm::length(seen(w, c.centre)), d0 * std::exp2(-notches / 4.0f), 1e-5f * d0) << k << " notches";
        // Along the same line of sight: the centre stays at the same pixel, only nearer.
        const glm::vec3 along = glm::normalize(seen(w, c.centre));
        const glm::vec3 before = glm::normalize(seen(c.loaded_cameras[0], c.centre));
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(along[i], before[i], 1e-5f);
    }
    EXPECT_NEAR(glm::length(seen(looking(scene, c), c.centre)), d0 / 8.0f, 1e-5f * d0);  // never the centre itself
    for (int k = 0; k < 30; ++k) motor::play_controls(c, "-", scene);
    EXPECT_EQ(c.orbit.zoom, -motor::max_zoom_notches);
    EXPECT_NEAR(glm::length(seen(looking(scene, c), c.centre)), 8.0f * d0, 1e-5f * d0);  // nor infinity
}

TEST(Orbit, CameraKeysResetItAndApplyingTwiceChangesNothing) {
    motor::test::points(2);
    motor::Scene scene = report_scene();
    motor::Controls c = motor::initial_controls(scene);
    const std::vector<glm::mat4> loaded = c.loaded_cameras;
    motor::play_controls(c, "(40,-10)++", scene);
    const glm::mat4 once = looking(scene, c);
    EXPECT_NE(once, loaded[0]);
    EXPECT_EQ(looking(scene, c), once);  // from the loaded camera each time, not piled up
    EXPECT_EQ(scene.cameras[1].world_to_camera, loaded[1]);  // only the one looking is orbited

    // 2 looks through camera 2 as the file has it, and 1 then through camera 1 again.
    EXPECT_EQ(motor::press_control(c, '2', scene), motor::KeyEffect::redraw);
    EXPECT_EQ(c.orbit, motor::Orbit{});
    EXPECT_EQ(looking(scene, c), loaded[1]);
    EXPECT_EQ(scene.cameras[0].world_to_camera, loaded[0]);
    motor::play_controls(c, "(10,0)1", scene);  // even the camera already looking resets
    EXPECT_EQ(c.orbit, motor::Orbit{});
    EXPECT_EQ(looking(scene, c), loaded[0]);

    // The picture: a drag there and back draws the file's view bit for bit; a drag changes it.
    const motor::Scene plain = report_scene();
    motor::play_controls(c, "(10,0)(-10,0)", scene);
    motor::apply_controls(scene, c);
    EXPECT_TRUE(draw(scene, 0).pixels == draw(plain, 0).pixels);
    motor::play_controls(c, "(10,0)", scene);
    motor::apply_controls(scene, c);
    EXPECT_FALSE(draw(scene, 0).pixels == draw(plain, 0).pixels);

    // The overlay says where the orbit is and lists the mouse's controls and P.
    const std::string text = motor::describe_controls(scene, c, "");
    EXPECT_NE(text.find("orbit: azimuth 5 deg, elevation 0 deg, distance x1"), std::string::npos) << text;
    EXPECT_NE(text.find("P screenshot"), std::string::npos) << text;
    EXPECT_NE(text.find("drag orbits, wheel (or + -) zooms"), std::string::npos) << text;
}

TEST(Orbit, BadDragsAreNamedWithTheirPlace) {
    motor::test::points(1);
    const motor::Scene scene = report_scene();
    motor::Controls c = motor::initial_controls(scene);
    const std::string rule = ": a drag is (dx,dy) in whole pixels within ±1000000, as (40,-10); got ";
    EXPECT_EQ(error_of(c, "R(40)", scene), "key 2 of \"R(40)\"" + rule + "\"(40)\"");
    EXPECT_EQ(error_of(c, "(4a,1)", scene), "key 1 of \"(4a,1)\"" + rule + "\"(4a,1)\"");
    EXPECT_EQ(error_of(c, "1(1,2", scene), "key 2 of \"1(1,2\"" + rule + "\"(1,2\"");
    EXPECT_EQ(error_of(c, "(+1,2)", scene), "key 1 of \"(+1,2)\"" + rule + "\"(+1,2)\"");
    EXPECT_EQ(error_of(c, "(1,2000000)", scene), "key 1 of \"(1,2000000)\"" + rule + "\"(1,2000000)\"");
    EXPECT_EQ(error_of(c, "(1,2,3)", scene), "key 1 of \"(1,2,3)\"" + rule + "\"(1,2,3)\"");
    EXPECT_EQ(error_of(c, "(1,2))", scene),
              "key 6 of \"(1,2))\": unknown key ')'"
              " (the keys are 1, 2, 3, R, B, M, S, T, + and -, and (dx,dy) for a drag)");
}
