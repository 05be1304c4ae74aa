// Chapter 06's graded suite, part 1: the illumination model of eqs. (2)–(5), corrected,
// against values computed by hand; its edge cases; the two interpolations.

#include <array>
#include <cmath>
#include <numbers>
#include <random>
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

void expect_near(const glm::vec3& actual, const glm::dvec3& expected, double tolerance, const char* what) {
    EXPECT_NEAR(actual.x, expected.x, tolerance) << what;
    EXPECT_NEAR(actual.y, expected.y, tolerance) << what;
    EXPECT_NEAR(actual.z, expected.z, tolerance) << what;
}

/// A test material with a low shininess, so the specular term is a number one can check by hand.
Material test_material() { return {{0.1f, 0.2f, 0.3f}, {0.5f, 0.5f, 0.5f}, {0.7f, 0.7f, 0.7f}, 2.0f}; }

std::vector<LightInCamera> one_light(const glm::vec3& position, const glm::vec3& radiance = glm::vec3(1.0f)) {
    return {{position, radiance}};
}

}  // namespace

// ---------------------------------------------------------------------------------------
// The report's numbers

TEST(ReportScene, MaterialsAndLightsAreTheReportsNumbers) {
    test::points(3);
    const Material m1 = report_material(1), m2 = report_material(2);
    EXPECT_EQ(m1.ambient, glm::vec3(0.0f));
    EXPECT_EQ(m1.diffuse, glm::vec3(0.5f));
    EXPECT_EQ(m1.specular, glm::vec3(0.7f));
    EXPECT_EQ(m1.shininess, 32.0f);
    EXPECT_EQ(m2.ambient, glm::vec3(0.23125f));
    EXPECT_EQ(m2.diffuse, glm::vec3(0.2775f));
    EXPECT_EQ(m2.specular, glm::vec3(0.773911f));
    EXPECT_EQ(m2.shininess, 89.6f);
    EXPECT_THROW(report_material(0), Error);
    EXPECT_THROW(report_material(3), Error);

    const Lighting l = report_lighting();
    EXPECT_EQ(l.ambient, glm::vec3(1.0f));
    ASSERT_EQ(l.lights.size(), 2u);
    EXPECT_EQ(l.lights[0].position, glm::vec3(2, 2, 2));
    EXPECT_EQ(l.lights[0].color * l.lights[0].intensity, glm::vec3(1, 1, 1));
    EXPECT_EQ(l.lights[1].position, glm::vec3(-2, 0, 1));
    EXPECT_EQ(l.lights[1].color * l.lights[1].intensity, glm::vec3(0, 0, 1));
    EXPECT_TRUE(l.lights[0].on && l.lights[1].on);
}

TEST(LightsInCamera, OnlyTheLightsThatAreOnInCameraSpace) {
    test::points(3);
    Lighting lighting;
    lighting.lights = {{"a", {2, 2, 2}, {1, 0.5f, 0.25f}, 2.0f, true},
                       {"b", {9, 9, 9}, {1, 1, 1}, 1.0f, false},
                       {"c", {-2, 0, 1}, {0, 0, 1}, 0.5f, true}};
    // Camera 1 is the translation (0, 0, −2): world (2,2,2) is camera (2,2,0).
    const std::vector<LightInCamera> lights = lights_in_camera(lighting, report_camera(1));
    ASSERT_EQ(lights.size(), 2u);
    EXPECT_EQ(lights[0].position, glm::vec3(2, 2, 0));
    EXPECT_EQ(lights[0].radiance, glm::vec3(2, 1, 0.5f));
    EXPECT_EQ(lights[1].position, glm::vec3(-2, 0, -1));
    EXPECT_EQ(lights[1].radiance, glm::vec3(0, 0, 0.5f));
    // Camera 3 turns half round y: x → −x, z → −z, then −2 in z.
    EXPECT_EQ(lights_in_camera(lighting, report_camera(3))[0].position, glm::vec3(-2, 2, -4));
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
    expect_near(phong, {0.1 + 0.25 + 0.175, 0.2 + 0.25 + 0.175, 0.3 + 0.25 + 0.175}, 1e-6, "Phong");
    // Blinn-Phong: h = normalize(l + o) = normalize(sin 60°, 0, 3/2), n·h = (3/2)/√3 = cos 30°,
    // (n·h)² = ¾, specular 0.7·¾ = 0.525. Blue goes past 1: the model does not clamp.
    const glm::vec3 blinn = phong_model(test_material(), glm::vec3(1), p, n, glm::vec3(1), lights, SpecularModel::blinn_phong);
    expect_near(blinn, {0.1 + 0.25 + 0.525, 0.2 + 0.25 + 0.525, 0.3 + 0.25 + 0.525}, 1e-6, "Blinn-Phong");
    EXPECT_GT(blinn.z, 1.0f);
}

TEST(PhongModel, HandComputedMirrorAndOffMirror) {
    test::points(5);
    // Light straight along n, eye straight along n: r = o, so (o·r)^ρ = 1 for any ρ, and
    // material 1 gives 0 + 0.5 + 0.7 = 1.2 exactly.
    const Material m1 = report_material(1);
    const glm::vec3 p(0, 0, -2), n(0, 0, 1);
    const glm::vec3 head_on = phong_model(m1, glm::vec3(1), p, n, glm::vec3(1), one_light({0, 0, 5}), SpecularModel::phong);
    expect_near(head_on, {1.2, 1.2, 1.2}, 1e-6, "mirror");
    // Light 10° off n: n·l = cos 10°, and r lies 10° off n on the other side. The eye is on
    // n, so o·r = cos 10° too:
    //   0.5·cos 10° + 0.7·cos(10°)^32 = 0.492404 + 0.7·0.612698 = 0.921293.
    const double a = 10 * pi / 180;
    const glm::vec3 light = p + 4.0f * glm::vec3(float(std::sin(a)), 0.0f, float(std::cos(a)));
    const glm::vec3 off = phong_model(m1, glm::vec3(1), p, n, glm::vec3(1), one_light(light), SpecularModel::phong);
    const double expected = 0.5 * std::cos(a) + 0.7 * std::pow(std::cos(a), 32.0);
    expect_near(off, {expected, expected, expected}, 2e-6, "10 degrees off");
    EXPECT_NEAR(expected, 0.921293, 1e-6);
    // Blinn for the same light: h halves the angle between l and o, 5° off n:
    //   0.5·cos 10° + 0.7·cos(5°)^32 = 0.492404 + 0.7·0.885147 = 1.112007.
    const glm::vec3 blinn = phong_model(m1, glm::vec3(1), p, n, glm::vec3(1), one_light(light), SpecularModel::blinn_phong);
    const double expected_blinn = 0.5 * std::cos(a) + 0.7 * std::pow(std::cos(a / 2), 32.0);
    expect_near(blinn, {expected_blinn, expected_blinn, expected_blinn}, 2e-6, "Blinn 10 degrees off");
    EXPECT_NEAR(expected_blinn, 1.112007, 1e-6);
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
    expect_near(mirror, {0.5 * c45 + 0.7, 0.5 * c45 + 0.7, 0.5 * c45 + 0.7}, 1e-6, "mirror at 45 degrees");
    // The light on the eye's side (l = o): r is the mirror of o, at 90° to it: o·r = 0.
    const glm::vec3 o = glm::normalize(-p);
    const glm::vec3 same_side = phong_model(m, glm::vec3(1), p, n, glm::vec3(0), one_light(p + 2.0f * o), SpecularModel::phong);
    expect_near(same_side, {0.5 * c45, 0.5 * c45, 0.5 * c45}, 1e-6, "light beside the eye");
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
    expect_near(c, {0.1 * 0.5 + 0.5 * 0.5 * 1 + 0.7 * 1, 0.2 * 1.0, 0.3 * 0.25 * 0.5 + 0.5 * 0.25 * 2 + 0.7 * 2},
                1e-6, "two coloured lights");
    // No lights: the ambient term alone.
    const glm::vec3 none = phong_model(test_material(), glm::vec3(1), p, n, glm::vec3(1), {}, SpecularModel::phong);
    EXPECT_EQ(none, glm::vec3(0.1f, 0.2f, 0.3f));
}

TEST(PhongModel, NoNaNWhereTheGeometryDegenerates) {
    test::points(4);
    const Material m = report_material(2);
    const glm::vec3 ambient = m.ambient;  // κ_A·Λ_A with Λ_A = 1
    const glm::vec3 p(0, 0, -2), n(0, 0, 1);
    for (SpecularModel model : {SpecularModel::phong, SpecularModel::blinn_phong}) {
        // Light behind the surface (n·l < 0): neither diffuse nor specular.
        EXPECT_EQ(phong_model(m, glm::vec3(1), p, n, glm::vec3(1), one_light({0, 0, -5}), model), ambient);
        // Grazing light, exactly in the tangent plane (n·l = 0).
        EXPECT_EQ(phong_model(m, glm::vec3(1), p, n, glm::vec3(1), one_light({5, 0, -2}), model), ambient);
        // Light at the surface point: l has no direction; the light adds nothing.
        EXPECT_EQ(phong_model(m, glm::vec3(1), p, n, glm::vec3(1), one_light(p), model), ambient);
        // A zero normal (a degenerate face): ambient only.
        EXPECT_EQ(phong_model(m, glm::vec3(1), p, glm::vec3(0), glm::vec3(1), one_light({0, 0, 5}), model), ambient);
        // Eye at the point (o has no direction): the diffuse term, no highlight.
        const glm::vec3 at_eye = phong_model(m, glm::vec3(1), glm::vec3(0), n, glm::vec3(1), one_light({0, 0, 5}), model);
        expect_near(at_eye, glm::dvec3(0.23125 + 0.2775), 1e-6, "eye at the point");
        // Eye, light and point all at one place.
        EXPECT_TRUE(finite(phong_model(m, glm::vec3(1), glm::vec3(0), n, glm::vec3(1), one_light(glm::vec3(0)), model)));
        // Light exactly opposite the eye behind the point (l = −o): Blinn's l + o is zero.
        EXPECT_TRUE(finite(phong_model(m, glm::vec3(1), p, glm::normalize(glm::vec3(1, 0, 1)), glm::vec3(1),
                                       one_light({0, 0, -4}), model)));
    }
    EXPECT_EQ(safe_normalize(glm::vec3(0)), glm::vec3(0));
    EXPECT_EQ(safe_normalize(glm::vec3(0, 3, 4)), glm::vec3(0, 0.6f, 0.8f));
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
            EXPECT_EQ(gouraud_fragment(colors, corner[k]), phong_fragment(context, t, corner[k]));
            EXPECT_EQ(colors[k], shade_point(context, t.position[k], safe_normalize(t.normal[k])));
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
    expect_near(phong, {1.2, 1.2, 1.2}, 1e-5, "Phong at the centroid");
    // At a corner the normal leans atan(½) = 26.57° outward and the eye (where the light is)
    // lies atan(¼) = 14.04° inward: n·l = cos 40.6°, diffuse 0.5·cos 40.6° = 0.380, and r is
    // 81° from o, (o·r)^32 < 1e-25. Gouraud's centroid blends three such corners: 0.380.
    const double corner = 0.5 * std::cos(std::atan(0.5) + std::atan(0.25));
    expect_near(gouraud, {corner, corner, corner}, 1e-5, "Gouraud at the centroid");
    EXPECT_GT(phong.x - gouraud.x, 0.8f);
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
        expect_near(phong_fragment(context, t, b), expected, 2e-5, "Phong against interpolated N, L, O");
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
    EXPECT_NEAR(glm::dot(n_cam, t1_cam), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(n_cam, t2_cam), 0.0f, 1e-6f);
    EXPECT_GT(std::abs(glm::dot(glm::mat3(m) * n, t1_cam)), 1e-3f);  // the naive way is off
    EXPECT_THROW(normal_matrix(glm::mat4(0.0f)), Error);
}
