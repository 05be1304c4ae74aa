// Chapter 06's graded suite, part 1: the illumination model of eqs. (2)–(5), corrected,
// against values computed by hand; its edge cases; the two interpolations.

#include <array>
#include <cmath>
#include <cstdio>
#include <exception>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>

#include "motor/camera.hpp"
#include "motor/error.hpp"
#include "motor/shading.hpp"
#include "test_support.hpp"

using namespace motor;

namespace {

constexpr double pi = std::numbers::pi;

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

/// `v` as "(r, g, b)" with 6 decimals, the precision the hand computations are given in.
std::string rgb(const glm::dvec3& v) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.6f, %.6f, %.6f)", v.x, v.y, v.z);
    return text;
}

/// `x` as printf's %g writes it: "1e-06", not the 17 digits of the double nearest to it.
std::string short_number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", x);
    return text;
}

/// The check: each channel of `actual` within `tolerance` of `expected`. On failure the first
/// line is `what` up to its first ": " (the case), the two colours; then the rest of `what`
/// (its hand computation) and `hint`.
void expect_near(const glm::vec3& actual, const glm::dvec3& expected, double tolerance, const std::string& what,
                 const std::string& hint = "") {
    const glm::dvec3 off = glm::abs(glm::dvec3(actual) - expected);
    const std::size_t colon = what.find(": ");
    const std::string head = what.substr(0, colon), how = colon == std::string::npos ? "" : what.substr(colon + 2);
    EXPECT_TRUE(off.x <= tolerance && off.y <= tolerance && off.z <= tolerance)
        << head << ": expected " << rgb(expected) << ", seen " << rgb(glm::dvec3(actual)) << "\n  "
        << (how.empty() ? "" : how + " ") << "(±" << short_number(tolerance) << " per channel)" << hint;
}

/// For a failed model value: the terms the model sums, as the student's term functions give
/// them for `light`, so that the message shows which one differs from the hand computation
/// (evaluated only when a check has failed; a term not written yet says so).
std::string terms_seen(const Material& m, const glm::vec3& albedo, const glm::vec3& p, const glm::vec3& n,
                       const glm::vec3& ambient_light, const LightInCamera& light, SpecularModel model) {
    const auto v = [](const glm::vec3& x) {
        return "(" + short_number(x.x) + ", " + short_number(x.y) + ", " + short_number(x.z) + ")";
    };
    try {
        const glm::vec3 o = view_direction(p), l = light_direction(light.position, p);
        const float n_dot_l = glm::dot(n, l);
        const float cosine = specular_cosine(model, n, l, o, n_dot_l);
        return "\n  your terms: o " + v(o) + ", l " + v(l) + ", n·l " + short_number(n_dot_l) + ", ambient " +
               v(ambient_term(m, albedo, ambient_light)) + ", diffuse " +
               v(diffuse_term(m, albedo, light.radiance, n_dot_l)) + ", specular cosine " + short_number(cosine) +
               ", specular " + v(specular_term(m, light.radiance, cosine));
    } catch (const std::exception& e) {
        return std::string("\n  (a term of the model is not ready: ") + e.what() + ")";
    }
}

/// A test material with a low shininess, so the specular term is a number one can check by hand.
Material test_material() { return {{0.1f, 0.2f, 0.3f}, {0.5f, 0.5f, 0.5f}, {0.7f, 0.7f, 0.7f}, 2.0f}; }

std::vector<LightInCamera> one_light(const glm::vec3& position, const glm::vec3& radiance = glm::vec3(1.0f)) {
    return {{position, radiance}};
}

/// For the interpolation tests, which evaluate the model at the interpolated point: "" when
/// the model gives its hand value (material 1, light and eye on n: 1.2), else a first line
/// saying that the model, not the interpolation, is what is broken.
std::string model_note() {
    try {
        const glm::vec3 c = phong_model(report_material(1), glm::vec3(1), {0, 0, -2}, {0, 0, 1}, glm::vec3(1),
                                        one_light({0, 0, 5}), SpecularModel::phong);
        if (glm::length(c - glm::vec3(1.2f)) <= 1e-5f) return "";
    } catch (const std::exception&) {
    }
    return "this test needs phong_model(), which is broken (see PhongModel.HandComputedMirrorAndOffMirror)\n";
}

}  // namespace

// ---------------------------------------------------------------------------------------
// The report's numbers

TEST(ReportScene, MaterialsAndLightsAreTheReportsNumbers) {
    test::points(3);
    const Material m1 = report_material(1), m2 = report_material(2);
    EXPECT_EQ(m1.ambient, glm::vec3(0.0f)) << "material 1's κ_A is 0 in the report, seen " << m1.ambient;
    EXPECT_EQ(m1.diffuse, glm::vec3(0.5f)) << "material 1's κ_D is 0.5 in the report, seen " << m1.diffuse;
    EXPECT_EQ(m1.specular, glm::vec3(0.7f)) << "material 1's κ_E is 0.7 in the report, seen " << m1.specular;
    EXPECT_EQ(m1.shininess, 32.0f) << "material 1's ρ is 32 in the report, seen " << m1.shininess;
    EXPECT_EQ(m2.ambient, glm::vec3(0.23125f)) << "material 2's κ_A is 0.23125 in the report, seen " << m2.ambient;
    EXPECT_EQ(m2.diffuse, glm::vec3(0.2775f)) << "material 2's κ_D is 0.2775 in the report, seen " << m2.diffuse;
    EXPECT_EQ(m2.specular, glm::vec3(0.773911f)) << "material 2's κ_E is 0.773911 in the report, seen "
                                                 << m2.specular;
    EXPECT_EQ(m2.shininess, 89.6f) << "material 2's ρ is 89.6 in the report, seen " << m2.shininess;
    EXPECT_THROW(report_material(0), Error) << "the report has materials 1 and 2 only: 0 is an error";
    EXPECT_THROW(report_material(3), Error) << "the report has materials 1 and 2 only: 3 is an error";

    const Lighting l = report_lighting();
    EXPECT_EQ(l.ambient, glm::vec3(1.0f)) << "the report's ambient light Λ_A is (1, 1, 1), seen " << l.ambient;
    ASSERT_EQ(l.lights.size(), 2u) << "the report has two lights, seen " << l.lights.size();
    EXPECT_EQ(l.lights[0].position, glm::vec3(2, 2, 2)) << "light 1 is at (2, 2, 2) in the world, seen "
                                                        << l.lights[0].position;
    EXPECT_EQ(l.lights[0].color * l.lights[0].intensity, glm::vec3(1, 1, 1))
        << "light 1 is white, radiance (1, 1, 1); seen " << l.lights[0].color * l.lights[0].intensity;
    EXPECT_EQ(l.lights[1].position, glm::vec3(-2, 0, 1)) << "light 2 is at (-2, 0, 1) in the world, seen "
                                                         << l.lights[1].position;
    EXPECT_EQ(l.lights[1].color * l.lights[1].intensity, glm::vec3(0, 0, 1))
        << "light 2 is blue, radiance (0, 0, 1); seen " << l.lights[1].color * l.lights[1].intensity;
    EXPECT_TRUE(l.lights[0].on && l.lights[1].on) << "both of the report's lights are on";
}

TEST(LightsInCamera, OnlyTheLightsThatAreOnInCameraSpace) {
    test::points(3);
    Lighting lighting;
    lighting.lights = {{"a", {2, 2, 2}, {1, 0.5f, 0.25f}, 2.0f, true},
                       {"b", {9, 9, 9}, {1, 1, 1}, 1.0f, false},
                       {"c", {-2, 0, 1}, {0, 0, 1}, 0.5f, true}};
    // Camera 1 is the translation (0, 0, −2): world (2,2,2) is camera (2,2,0).
    const std::vector<LightInCamera> lights = lights_in_camera(lighting, report_camera(1));
    ASSERT_EQ(lights.size(), 2u) << "lights a and c are on, b is off: lights_in_camera() keeps 2, seen "
                                 << lights.size() << (lights.size() == 3 ? " (light b is off: leave it out)" : "");
    EXPECT_EQ(lights[0].position, glm::vec3(2, 2, 0))
        << "light a at world (2, 2, 2), camera 1 moves the world by (0, 0, -2): camera (2, 2, 0); seen "
        << lights[0].position;
    EXPECT_EQ(lights[0].radiance, glm::vec3(2, 1, 0.5f))
        << "light a's radiance is colour (1, 0.5, 0.25) times intensity 2 = (2, 1, 0.5); seen " << lights[0].radiance;
    EXPECT_EQ(lights[1].position, glm::vec3(-2, 0, -1))
        << "light c at world (-2, 0, 1) is camera (-2, 0, -1) from camera 1; seen " << lights[1].position;
    EXPECT_EQ(lights[1].radiance, glm::vec3(0, 0, 0.5f))
        << "light c's radiance is colour (0, 0, 1) times intensity 0.5 = (0, 0, 0.5); seen " << lights[1].radiance;
    // Camera 3 turns half round y: x → −x, z → −z, then −2 in z.
    const glm::vec3 from_3 = lights_in_camera(lighting, report_camera(3))[0].position;
    EXPECT_EQ(from_3, glm::vec3(-2, 2, -4))
        << "camera 3 turns half round y (x → −x, z → −z), then moves by −2 in z: light a at world (2, 2, 2) is camera "
        << "(-2, 2, -4); seen " << from_3 << " (a light's position is a point: w = 1, so the translation applies)";
}

// ---------------------------------------------------------------------------------------
// Eqs. (2)–(5) by hand

TEST(PhongModel, HandComputedLightAtSixtyDegrees) {
    test::points(6);
    // Surface point (0,0,−2) facing the eye: n = (0,0,1), o = normalize(−p) = (0,0,1).
    // Light 3 units away at 60° from n in the xz plane: l = (sin 60°, 0, cos 60°).
    //   n·l = ½;  r = 2(n·l)n − l = (−sin 60°, 0, ½);  o·r = ½.
    //   ambient  κ_A·Λ_A           = (0.1, 0.2, 0.3)
    //   diffuse  κ_D·L·(n·l)       = 0.5·½ = 0.25
    //   specular κ_E·L·(o·r)^ρ     = 0.7·(½)² = 0.175            (ρ = 2)
    const glm::vec3 p(0, 0, -2), n(0, 0, 1);
    const double s60 = std::sin(pi / 3), c60 = 0.5;
    const auto lights = one_light(p + 3.0f * glm::vec3(float(s60), 0.0f, float(c60)));
    const glm::vec3 phong = phong_model(test_material(), glm::vec3(1), p, n, glm::vec3(1), lights, SpecularModel::phong);
    expect_near(phong, {0.1 + 0.25 + 0.175, 0.2 + 0.25 + 0.175, 0.3 + 0.25 + 0.175}, 1e-6,
                "Phong, light at 60° from n, eye on n: ambient (0.1, 0.2, 0.3) + diffuse 0.5·½ = 0.25 + specular "
                "0.7·(o·r)² = 0.7·(½)² = 0.175, with r = 2(n·l)n − l",
                terms_seen(test_material(), glm::vec3(1), p, n, glm::vec3(1), lights[0], SpecularModel::phong));
    // Blinn-Phong: h = normalize(l + o) = normalize(sin 60°, 0, 3/2), n·h = (3/2)/√3 = cos 30°,
    // (n·h)² = ¾, specular 0.7·¾ = 0.525. Blue goes past 1: the model does not clamp.
    const glm::vec3 blinn = phong_model(test_material(), glm::vec3(1), p, n, glm::vec3(1), lights, SpecularModel::blinn_phong);
    expect_near(blinn, {0.1 + 0.25 + 0.525, 0.2 + 0.25 + 0.525, 0.3 + 0.25 + 0.525}, 1e-6,
                "Blinn-Phong, light at 60° from n, eye on n: h = normalize(l + o) is 30° from n, specular "
                "0.7·cos²30° = 0.525",
                terms_seen(test_material(), glm::vec3(1), p, n, glm::vec3(1), lights[0], SpecularModel::blinn_phong));
    EXPECT_GT(blinn.z, 1.0f) << "Blinn-Phong's blue channel is 0.3 + 0.25 + 0.525 = 1.075, seen " << blinn.z
                             << ": the model does not clamp (the framebuffer does)";
}

TEST(PhongModel, HandComputedMirrorAndOffMirror) {
    test::points(5);
    // Light straight along n, eye straight along n: r = o, so (o·r)^ρ = 1 for any ρ, and
    // material 1 gives 0 + 0.5 + 0.7 = 1.2 exactly.
    const Material m1 = report_material(1);
    const glm::vec3 p(0, 0, -2), n(0, 0, 1);
    const glm::vec3 head_on = phong_model(m1, glm::vec3(1), p, n, glm::vec3(1), one_light({0, 0, 5}), SpecularModel::phong);
    expect_near(head_on, {1.2, 1.2, 1.2}, 1e-6,
                "material 1, light and eye both on n: r = o, so (o·r)^32 = 1 and the colour is 0 + 0.5 + 0.7 = 1.2",
                terms_seen(m1, glm::vec3(1), p, n, glm::vec3(1), one_light({0, 0, 5})[0], SpecularModel::phong));
    // Light 10° off n: n·l = cos 10°, and r lies 10° off n on the other side. The eye is on
    // n, so o·r = cos 10° too:
    //   0.5·cos 10° + 0.7·cos(10°)^32 = 0.492404 + 0.7·0.612698 = 0.921293.
    const double a = 10 * pi / 180;
    const glm::vec3 light = p + 4.0f * glm::vec3(float(std::sin(a)), 0.0f, float(std::cos(a)));
    const glm::vec3 off = phong_model(m1, glm::vec3(1), p, n, glm::vec3(1), one_light(light), SpecularModel::phong);
    const double expected = 0.5 * std::cos(a) + 0.7 * std::pow(std::cos(a), 32.0);
    expect_near(off, {expected, expected, expected}, 2e-6,
                "material 1, light 10° off n, eye on n: 0.5·cos 10° + 0.7·cos(10°)^32 = 0.492404 + 0.428889",
                terms_seen(m1, glm::vec3(1), p, n, glm::vec3(1), one_light(light)[0], SpecularModel::phong));
    EXPECT_NEAR(expected, 0.921293, 1e-6) << "the test's own hand value (not your code): " << expected;
    // Blinn for the same light: h halves the angle between l and o, 5° off n:
    //   0.5·cos 10° + 0.7·cos(5°)^32 = 0.492404 + 0.7·0.885147 = 1.112007.
    const glm::vec3 blinn = phong_model(m1, glm::vec3(1), p, n, glm::vec3(1), one_light(light), SpecularModel::blinn_phong);
    const double expected_blinn = 0.5 * std::cos(a) + 0.7 * std::pow(std::cos(a / 2), 32.0);
    expect_near(blinn, {expected_blinn, expected_blinn, expected_blinn}, 2e-6,
                "Blinn-Phong, material 1, light 10° off n, eye on n: h is 5° off n, 0.5·cos 10° + 0.7·cos(5°)^32",
                terms_seen(m1, glm::vec3(1), p, n, glm::vec3(1), one_light(light)[0], SpecularModel::blinn_phong));
    EXPECT_NEAR(expected_blinn, 1.112007, 1e-6) << "the test's own hand value (not your code): " << expected_blinn;
}

TEST(PhongModel, ObliqueEyeHighlightOnlyInTheMirrorDirection) {
    test::points(5);
    // Eye 45° off n on one side, light 45° off n on the other: the highlight is full.
    // The point is (1, 0, −1), so o = (−1, 0, 1)/√2; with n = (0,0,1) the light must come from
    // l = (1, 0, 1)/√2.
    const glm::vec3 p(1, 0, -1), n(0, 0, 1);
    const glm::vec3 l_dir = glm::normalize(glm::vec3(1, 0, 1));
    const Material m = test_material();
    const glm::vec3 mirror = phong_model(m, glm::vec3(1), p, n, glm::vec3(0), one_light(p + 2.0f * l_dir), SpecularModel::phong);
    const double c45 = std::sqrt(0.5);
    expect_near(mirror, {0.5 * c45 + 0.7, 0.5 * c45 + 0.7, 0.5 * c45 + 0.7}, 1e-6,
                "eye 45° off n on one side, light 45° on the other: r = o, diffuse 0.5·cos 45° + a full highlight "
                "0.7 (no ambient light here)",
                terms_seen(m, glm::vec3(1), p, n, glm::vec3(0), one_light(p + 2.0f * l_dir)[0], SpecularModel::phong));
    // The light on the eye's side (l = o): r is the mirror of o, at 90° to it: o·r = 0.
    const glm::vec3 o = glm::normalize(-p);
    const glm::vec3 same_side = phong_model(m, glm::vec3(1), p, n, glm::vec3(0), one_light(p + 2.0f * o), SpecularModel::phong);
    expect_near(same_side, {0.5 * c45, 0.5 * c45, 0.5 * c45}, 1e-6,
                "light on the eye's side (l = o, 45° off n): r is 90° from o, o·r = 0, so diffuse 0.5·cos 45° alone",
                terms_seen(m, glm::vec3(1), p, n, glm::vec3(0), one_light(p + 2.0f * o)[0], SpecularModel::phong) +
                    "\n  a highlight here means the cosine is o·l (the report's eq. (4)), not o·r");
    // ... and that is where the report's eq. (4), (o·l)^ρ, would put its brightest highlight.
}

TEST(PhongModel, ColouredLightsAddAndTheAlbedoScalesAmbientAndDiffuseOnly) {
    test::points(4);
    // Two lights along n (n·l = 1, o·r = 1), red (1,0,0) and blue (0,0,2):
    //   colour = κ_A·a·Λ_A + κ_D·a·(L₁ + L₂) + κ_E·(L₁ + L₂)
    // with albedo a = (0.5, 1, 0.25), Λ_A = (1, 1, 0.5), test material.
    const glm::vec3 p(0, 0, -2), n(0, 0, 1);
    const std::vector<LightInCamera> lights = {{{0, 0, 3}, {1, 0, 0}}, {{0, 0, 7}, {0, 0, 2}}};
    const glm::vec3 c = phong_model(test_material(), {0.5f, 1.0f, 0.25f}, p, n, {1.0f, 1.0f, 0.5f}, lights,
                                    SpecularModel::phong);
    const bool tinted = std::abs(c.z - (0.3 * 0.25 * 0.5 + 0.5 * 0.25 * 2 + 0.7 * 0.25 * 2)) < 1e-4;
    expect_near(c, {0.1 * 0.5 + 0.5 * 0.5 * 1 + 0.7 * 1, 0.2 * 1.0, 0.3 * 0.25 * 0.5 + 0.5 * 0.25 * 2 + 0.7 * 2},
                1e-6,
                "albedo (0.5, 1, 0.25), Λ_A (1, 1, 0.5), a red light (1, 0, 0) and a blue one (0, 0, 2) on n: "
                "κ_A·a·Λ_A + κ_D·a·(L₁ + L₂) + κ_E·(L₁ + L₂), the terms of the two lights added",
                tinted ? "\n  the highlight is tinted by the albedo: the albedo multiplies the ambient and diffuse "
                         "terms only, not the specular one"
                       : "");
    // No lights: the ambient term alone.
    const glm::vec3 none = phong_model(test_material(), glm::vec3(1), p, n, glm::vec3(1), {}, SpecularModel::phong);
    EXPECT_EQ(none, glm::vec3(0.1f, 0.2f, 0.3f))
        << "no lights: the ambient term κ_A·albedo·Λ_A = (0.1, 0.2, 0.3) alone; seen " << rgb(glm::dvec3(none));
}

TEST(PhongModel, NoNaNWhereTheGeometryDegenerates) {
    test::points(4);
    const Material m = report_material(2);
    const glm::vec3 ambient = m.ambient;  // κ_A·Λ_A with Λ_A = 1
    const glm::vec3 p(0, 0, -2), n(0, 0, 1);
    // safe_normalize() is what every case below relies on: checked first, so that a broken
    // one is named as such rather than as a broken model.
    ASSERT_EQ(safe_normalize(glm::vec3(0)), glm::vec3(0))
        << "safe_normalize((0, 0, 0)) must be (0, 0, 0), not NaN: every case of this test needs it";
    ASSERT_EQ(safe_normalize(glm::vec3(0, 3, 4)), glm::vec3(0, 0.6f, 0.8f))
        << "safe_normalize((0, 3, 4)) is (0, 0.6, 0.8): every case of this test needs it";
    const std::string want = "expected the ambient term alone, " + rgb(glm::dvec3(ambient));
    for (SpecularModel model : {SpecularModel::phong, SpecularModel::blinn_phong}) {
        const std::string name = model == SpecularModel::phong ? "Phong" : "Blinn-Phong";
        // Light behind the surface (n·l < 0): neither diffuse nor specular.
        const glm::vec3 behind = phong_model(m, glm::vec3(1), p, n, glm::vec3(1), one_light({0, 0, -5}), model);
        EXPECT_EQ(behind, ambient) << name << ", light behind the surface (n·l = -1): " << want << ", seen "
                                   << rgb(glm::dvec3(behind)) << "; skip both terms where n·l ≤ 0 (no max(), no "
                                   << "highlight through the back)";
        // Grazing light, exactly in the tangent plane (n·l = 0).
        const glm::vec3 grazing = phong_model(m, glm::vec3(1), p, n, glm::vec3(1), one_light({5, 0, -2}), model);
        EXPECT_EQ(grazing, ambient) << name << ", grazing light (n·l = 0 exactly): " << want << ", seen "
                                    << rgb(glm::dvec3(grazing)) << "; the specular term too is 0 where n·l ≤ 0";
        // Light at the surface point: l has no direction; the light adds nothing.
        const glm::vec3 light_here = phong_model(m, glm::vec3(1), p, n, glm::vec3(1), one_light(p), model);
        EXPECT_EQ(light_here, ambient) << name << ", the light at the surface point (l = 0): " << want << ", seen "
                                       << rgb(glm::dvec3(light_here));
        // A zero normal (a degenerate face): ambient only.
        const glm::vec3 no_normal =
            phong_model(m, glm::vec3(1), p, glm::vec3(0), glm::vec3(1), one_light({0, 0, 5}), model);
        EXPECT_EQ(no_normal, ambient) << name << ", a zero normal (n·l = 0): " << want << ", seen "
                                      << rgb(glm::dvec3(no_normal));
        // Eye at the point (o has no direction): the diffuse term, no highlight.
        const glm::vec3 at_eye = phong_model(m, glm::vec3(1), glm::vec3(0), n, glm::vec3(1), one_light({0, 0, 5}), model);
        expect_near(at_eye, glm::dvec3(0.23125 + 0.2775), 1e-6,
                    name + ", eye at the surface point (o = 0), light on n: ambient 0.23125 + diffuse 0.2775, no "
                           "highlight",
                    model == SpecularModel::blinn_phong
                        ? "\n  with o = 0, h = normalize(l + o) is l itself and n·h = n·l = 1: a full highlight "
                          "unless the specular term is skipped when o = 0"
                        : "\n  with o = 0 there is no view direction: skip the specular term");
        // Eye, light and point all at one place.
        const glm::vec3 one_place =
            phong_model(m, glm::vec3(1), glm::vec3(0), n, glm::vec3(1), one_light(glm::vec3(0)), model);
        EXPECT_TRUE(finite(one_place)) << name << ", eye, light and point all at (0, 0, 0): expected a finite colour, "
                                       << "seen " << one_place << " (normalise through safe_normalize)";
        // Light exactly opposite the eye behind the point (l = −o): Blinn's l + o is zero.
        const glm::vec3 opposite = phong_model(m, glm::vec3(1), p, glm::normalize(glm::vec3(1, 0, 1)), glm::vec3(1),
                                               one_light({0, 0, -4}), model);
        EXPECT_TRUE(finite(opposite)) << name << ", the light exactly behind the point from the eye (l = −o, so "
                                      << "l + o = 0): expected a finite colour, seen " << opposite;
    }
}

// ---------------------------------------------------------------------------------------
// Gouraud and Phong interpolation

TEST(Interpolation, GouraudAndPhongAgreeAtTheCorners) {
    test::points(4);
    // At bary = a corner, Phong's interpolated position and normal are that corner's, and
    // Gouraud's colour is the corner's colour: both are the model at the corner, bit for bit.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    const ShadingContext context{report_material(2), glm::vec3(1), glm::vec3(1),
                                 lights_in_camera(report_lighting(), report_camera(1)), SpecularModel::phong};
    for (int trial = 0; trial < 200; ++trial) {
        CameraTriangle t;
        for (int k = 0; k < 3; ++k) {
            t.position[k] = {u(rng), u(rng), -2.0f + u(rng)};
            t.normal[k] = glm::vec3(u(rng), u(rng), 0.2f + std::abs(u(rng)));  // not unit: both renormalise
        }
        const std::array<glm::vec3, 3> colors = gouraud_corner_colors(context, t);
        const std::array<glm::vec3, 3> corner = {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)};
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 model_here = shade_point(context, t.position[k], safe_normalize(t.normal[k]));
            ASSERT_EQ(colors[k], model_here)
                << "trial " << trial << ", corner " << k << ": gouraud_corner_colors() should give the model at the "
                << "corner, with its normal normalised, " << rgb(glm::dvec3(model_here)) << "; seen "
                << rgb(glm::dvec3(colors[k]));
            const glm::vec3 g = gouraud_fragment(colors, corner[k]), ph = phong_fragment(context, t, corner[k]);
            EXPECT_EQ(g, ph) << "trial " << trial << ", at corner " << k << " (barycentric " << corner[k]
                             << "): Gouraud " << rgb(glm::dvec3(g)) << " and Phong " << rgb(glm::dvec3(ph))
                             << " must both be the model at that corner, bit for bit";
        }
    }
}

TEST(Interpolation, PhongFindsTheHighlightGouraudMisses) {
    test::points(4);
    // A triangle curved like a sphere cap (normals spread outward from its centre) with the
    // light and the eye on the axis: the mirror point is the centroid. Phong puts the full
    // highlight there; Gouraud only blends the dim corners — the classic Gouraud artefact.
    CameraTriangle t;
    for (int k = 0; k < 3; ++k) {
        const double a = 2 * pi * k / 3;
        t.position[k] = {float(0.5 * std::cos(a)), float(0.5 * std::sin(a)), -2.0f};
        t.normal[k] = glm::normalize(glm::vec3(float(0.5 * std::cos(a)), float(0.5 * std::sin(a)), 1.0f));
    }
    const ShadingContext context{report_material(1), glm::vec3(1), glm::vec3(1), {{{0, 0, 0}, {1, 1, 1}}},
                                 SpecularModel::phong};
    const glm::vec3 centre(1.0f / 3.0f);
    const glm::vec3 phong = phong_fragment(context, t, centre);
    const glm::vec3 gouraud = gouraud_fragment(gouraud_corner_colors(context, t), centre);
    // At the centroid n = (0,0,1) = l = o: 0.5 + 0.7 = 1.2 exactly as by hand.
    expect_near(phong, {1.2, 1.2, 1.2}, 1e-5,
                model_note() +
                    "Phong interpolation at the centroid: the interpolated normal is (0, 0, 1) = l = o, so 0.5 + 0.7");
    // At a corner the normal leans atan(½) = 26.57° outward and the eye (where the light is)
    // lies atan(¼) = 14.04° inward: n·l = cos 40.6°, diffuse 0.5·cos 40.6° = 0.380, and r is
    // 81° from o, (o·r)^32 < 1e-25. Gouraud's centroid blends three such corners: 0.380.
    const double corner = 0.5 * std::cos(std::atan(0.5) + std::atan(0.25));
    expect_near(gouraud, {corner, corner, corner}, 1e-5,
                model_note() +
                    "Gouraud at the centroid: the mean of the three corner colours, each 0.5·cos 40.6° = 0.380 with "
                    "no highlight");
    EXPECT_GT(phong.x - gouraud.x, 0.8f) << "Phong's centroid " << phong.x << " should be brighter than Gouraud's "
                                         << gouraud.x << " by more than 0.8 (the highlight Gouraud misses)";
}

TEST(Interpolation, InterpolatingPositionIsInterpolatingLAndO) {
    test::points(4);
    // The report interpolates N, L and O from the vertices. L = light − P and O = −P are
    // affine in P, so interpolated (unnormalised) L and O equal light − P(b) and −P(b), where
    // P(b) is the interpolated position: Motor's way gives the same picture with two vectors
    // fewer per pixel. (Normalising L and O at the corners first would not be the same.)
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const ShadingContext context{report_material(2), glm::vec3(1), glm::vec3(1),
                                 lights_in_camera(report_lighting(), report_camera(1)), SpecularModel::phong};
    CameraTriangle t;
    t.position = {glm::vec3(-0.4f, -0.3f, -1.8f), glm::vec3(0.5f, -0.2f, -2.1f), glm::vec3(0.0f, 0.6f, -2.3f)};
    t.normal = {glm::normalize(glm::vec3(-0.3f, -0.2f, 1)), glm::normalize(glm::vec3(0.4f, -0.1f, 1)),
                glm::normalize(glm::vec3(0.0f, 0.5f, 1))};
    for (int trial = 0; trial < 100; ++trial) {
        glm::vec3 b(u(rng), u(rng), u(rng));
        b /= b.x + b.y + b.z;
        // The report's way, in double: N, L, O per corner, interpolated, then normalised.
        const glm::dvec3 n = glm::normalize(glm::dvec3(interpolate(t.normal, b)));
        glm::dvec3 o(0.0);
        for (int k = 0; k < 3; ++k) o += double(b[k]) * -glm::dvec3(t.position[k]);
        o = glm::normalize(o);
        glm::dvec3 expected = glm::dvec3(context.material.ambient);
        for (const LightInCamera& light : context.lights) {
            glm::dvec3 l(0.0);
            for (int k = 0; k < 3; ++k) l += double(b[k]) * (glm::dvec3(light.position) - glm::dvec3(t.position[k]));
            l = glm::normalize(l);
            const double nl = glm::dot(n, l);
            if (nl <= 0) continue;
            const double ro = std::max(glm::dot(o, 2.0 * nl * n - l), 0.0);
            expected += glm::dvec3(light.radiance) * (double(context.material.diffuse.x) * nl +
                                                      double(context.material.specular.x) *
                                                          std::pow(ro, double(context.material.shininess)));
        }
        expect_near(phong_fragment(context, t, b), expected, 2e-5,
                    model_note() + "Phong interpolation, trial " + std::to_string(trial) + ", barycentric (" +
                        std::to_string(b.x) + ", " + std::to_string(b.y) + ", " + std::to_string(b.z) +
                        "): against N, L, O interpolated from the corners; interpolate the position and the normal, "
                        "normalise the normal");
    }
}

TEST(NormalMatrix, NormalsStayPerpendicularUnderTheReportsPrintedCamera2) {
    test::points(4);
    // The printed camera 2 has rows (0.86, 0, 0.5), which are not quite unit: its 3×3 block
    // is not a rotation, and carrying a normal by the block itself would tilt it off its
    // surface. The inverse transpose keeps n·t = 0 for every tangent t.
    const glm::mat4 m = report_camera(2, Camera2Reading::as_printed);
    const glm::vec3 n = glm::normalize(glm::vec3(1, 2, 3));
    const glm::vec3 t1 = glm::cross(n, glm::vec3(0, 0, 1)), t2 = glm::cross(n, t1);
    const glm::vec3 n_cam = normal_matrix(m) * n;
    const glm::vec3 t1_cam = glm::mat3(m) * t1, t2_cam = glm::mat3(m) * t2;
    EXPECT_NEAR(glm::dot(n_cam, t1_cam), 0.0f, 1e-6f)
        << "the printed camera 2 is not a rotation: the normal carried by normal_matrix() must stay perpendicular "
        << "to the carried tangent, n·t = 0; seen " << glm::dot(n_cam, t1_cam)
        << " (the normal matrix is the inverse transpose of the 3×3 block)";
    EXPECT_NEAR(glm::dot(n_cam, t2_cam), 0.0f, 1e-6f)
        << "the second tangent: n·t = 0 expected, seen " << glm::dot(n_cam, t2_cam)
        << " (the normal matrix is the inverse transpose of the 3×3 block)";
    EXPECT_GT(std::abs(glm::dot(glm::mat3(m) * n, t1_cam)), 1e-3f)  // the naive way is off
        << "the test's own premise: the 3×3 block itself tilts the normal off its surface (not your code)";
    EXPECT_THROW(normal_matrix(glm::mat4(0.0f)), Error)
        << "a zero matrix has no inverse: normal_matrix() must throw motor::Error";
}
