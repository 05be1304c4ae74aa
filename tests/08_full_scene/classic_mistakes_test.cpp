// Chapter 08's classic mistakes, one named test each, on the student's own code.

#include <sstream>

#include "motor/controls.hpp"
#include "motor/framebuffer.hpp"
#include "motor/render.hpp"
#include "motor/scene.hpp"
#include "test_support.hpp"

namespace {

motor::Framebuffer draw(const motor::Scene& scene, int camera) {
    motor::Framebuffer frame(scene.width, scene.height);
    motor::render(scene, camera, motor::render_options(scene), frame);
    return frame;
}

/// The check of the B key: red and green bit-identical, blue lower somewhere and nowhere higher.
::testing::AssertionResult only_blue_went_down(const motor::Framebuffer& on, const motor::Framebuffer& off) {
    int darker = 0;
    for (std::size_t i = 0; i < on.color.size(); ++i) {
        const glm::vec3 a = on.color[i], b = off.color[i];
        if (a.r != b.r || a.g != b.g)
            return ::testing::AssertionFailure() << "pixel " << i % on.width << ", " << i / on.width
                                                 << ": red or green changed with the blue light";
        if (b.b > a.b) return ::testing::AssertionFailure() << "pixel " << i % on.width << ", " << i / on.width << ": more blue with it off";
        darker += b.b < a.b;
    }
    if (darker < 1000)
        return ::testing::AssertionFailure() << "only " << darker << " pixels lost blue when the blue light went off";
    return ::testing::AssertionSuccess();
}

}  // namespace

// The report's B key turns the blue light off and on. The view keeps the toggle, and
// apply_view() must hand it to the scene's light: a toggle that is read but never applied
// leaves the picture as it was.
TEST(ClassicMistakes, BlueLightToggleIgnored) {
    motor::test::points(5);
    motor::Scene scene = motor::load_scene(motor::test::asset("scenes/report.json"));
    motor::View view = motor::initial_view(scene);
    ASSERT_TRUE(view.blue_on) << "initial_view() of the report's scene starts with the blue light on";
    motor::apply_view(scene, view);
    const motor::Framebuffer on = draw(scene, view.camera);

    motor::press_keys(view, "B", scene);
    EXPECT_FALSE(view.blue_on) << "press_keys(view, \"B\") should turn view.blue_on off";
    motor::apply_view(scene, view);
    const motor::Framebuffer off = draw(scene, view.camera);
    EXPECT_FALSE(motor::find_light(scene, "blue")->on)
        << "after B and apply_view(), the scene's blue light is still on: apply_view() must hand "
           "view.blue_on to the light named \"blue\"";
    EXPECT_TRUE(only_blue_went_down(on, off))
        << " (the blue light off: red and green stay, blue goes down in more than 1000 pixels)";

    motor::press_keys(view, "B", scene);  // and back on
    motor::apply_view(scene, view);
    const motor::Framebuffer again = draw(scene, view.camera);
    EXPECT_TRUE(again.color == on.color)
        << "B pressed twice should give the first picture back, bit for bit: the toggle turns the light on again";
}
