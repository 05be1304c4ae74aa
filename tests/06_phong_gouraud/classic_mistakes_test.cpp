// Chapter 06's classic mistakes, one named test each. Each test holds the shading to an
// independent evaluation (the model written out here in double, or phong_model() at hand-
// chosen points) on a case where the mistake shows, and checks first that the case can tell
// the right answer from the mistaken one.

#include <array>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

#include "motor/framebuffer.hpp"
#include "motor/mesh.hpp"
#include "motor/projection.hpp"
#include "motor/shading.hpp"
#include "test_support.hpp"

namespace {

/// Specular only, ρ = 2: a highlight that is not there shows at once.
const motor::Material shiny{glm::vec3(0.0f), glm::vec3(0.0f), glm::vec3(1.0f), 2.0f};

/// The colour at a camera-space point p with normal n, the eye at the origin, one white
/// light at p + 3·l.
glm::vec3 lit(const motor::Material& m, glm::vec3 p, glm::vec3 n, glm::vec3 l) {
    const std::vector<motor::LightInCamera> lights{{p + 3.0f * l, glm::vec3(1.0f)}};
    return motor::phong_model(m, glm::vec3(1.0f), p, n, glm::vec3(0.0f), lights, motor::SpecularModel::phong);
}

::testing::AssertionResult no_highlight(glm::vec3 c, const char* where) {
    if (c == glm::vec3(0.0f)) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << where << ": specular (" << c.r << ", " << c.g << ", " << c.b
                                         << "), expected 0";
}

/// One triangle facing the eye at z = −2, its corner normals tilted outward by about 35°,
/// the light at the eye: Phong finds a highlight in the middle, Gouraud cannot.
struct Dome {
    motor::Mesh mesh;
    motor::Lighting lighting;
    motor::Material material = motor::report_material(1);
    motor::Projection projection = motor::perspective_fov(60.0f, 1.0f, 0.1f, 100.0f);
    int size = 400;

    Dome() {
        mesh.positions = {{-1.2f, -0.8f, -2.0f}, {1.2f, -0.8f, -2.0f}, {0.0f, 1.6f, -2.0f}};
        for (const glm::vec3& p : mesh.positions) mesh.normals.push_back(glm::normalize(glm::vec3(0.6f * p.x, 0.6f * p.y, 1.0f)));
        mesh.triangles.push_back({{motor::Corner{0, 0}, motor::Corner{1, 1}, motor::Corner{2, 2}}, 0});
        mesh.groups.push_back({});
        lighting.ambient = glm::vec3(0.0f);
        lighting.lights.push_back({"white", glm::vec3(0.0f), glm::vec3(1.0f), 1.0f, true});
    }

    motor::Framebuffer draw(motor::ShadingMode mode) const {
        motor::ShadingOptions options;
        options.mode = mode;
        motor::Framebuffer fb(size, size);
        motor::draw_lit_mesh(mesh, material, lighting, glm::mat4(1.0f), projection, options, fb);
        return fb;
    }

    /// The barycentric weights of pixel (x, y)'s centre (the triangle is parallel to the
    /// screen, so the screen's weights are the surface's), in double.
    glm::dvec3 weights(int x, int y) const {
        std::array<glm::dvec2, 3> s;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 c(mesh.positions[k]);
            const double xn = c.x * projection.focal / -c.z, yn = c.y * projection.focal / -c.z;
            s[k] = {(xn + 1) / 2 * size, (1 - yn) / 2 * size};
        }
        const glm::dvec2 p(x + 0.5, y + 0.5);
        const auto area = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 c) {
            return (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        };
        const double total = area(s[0], s[1], s[2]);
        return {area(p, s[1], s[2]) / total, area(s[0], p, s[2]) / total, area(s[0], s[1], p) / total};
    }

    /// The model at a point with a normal, the light at the eye.
    glm::vec3 model(glm::vec3 p, glm::vec3 n) const {
        const std::vector<motor::LightInCamera> lights{{glm::vec3(0.0f), glm::vec3(1.0f)}};
        return motor::phong_model(material, glm::vec3(1.0f), p, n, glm::vec3(0.0f), lights, motor::SpecularModel::phong);
    }

    glm::vec3 blend(const std::array<glm::vec3, 3>& v, glm::dvec3 b) const {
        return glm::vec3(glm::dvec3(v[0]) * b.x + glm::dvec3(v[1]) * b.y + glm::dvec3(v[2]) * b.z);
    }

    /// Gouraud at pixel (x, y): the model at the corners, blended.
    glm::vec3 gouraud(int x, int y) const {
        std::array<glm::vec3, 3> c;
        for (int k = 0; k < 3; ++k) c[k] = model(mesh.positions[k], mesh.normals[k]);
        return blend(c, weights(x, y));
    }
    /// Phong at pixel (x, y): the model at the blended point with the blended normal,
    /// renormalised (or, the mistake, not).
    glm::vec3 phong(int x, int y, bool renormalise = true) const {
        const glm::dvec3 b = weights(x, y);
        const glm::vec3 n = blend({mesh.normals[0], mesh.normals[1], mesh.normals[2]}, b);
        return model(blend({mesh.positions[0], mesh.positions[1], mesh.positions[2]}, b), renormalise ? glm::normalize(n) : n);
    }
};

/// The check: the drawn pixel equals `want` (within float rounding of the blend).
::testing::AssertionResult pixel_is(const motor::Framebuffer& fb, int x, int y, glm::vec3 want, const char* what) {
    const glm::vec3 got = fb.color[fb.index(x, y)];
    if (glm::length(got - want) < 2e-4f) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << what << " at pixel (" << x << ", " << y << "): drawn (" << got.r << ", "
                                         << got.g << ", " << got.b << "), expected (" << want.r << ", " << want.g
                                         << ", " << want.b << ")";
}

}  // namespace

// No highlight where the mirror direction points away from the eye (o·r < 0) or where the
// light is behind the surface (n·l ≤ 0). Without max(·, 0), an even ρ turns a negative
// o·r into a highlight (and a fractional ρ, like material 2's 89.6, into NaN); without the
// n·l condition a light behind a thin ear puts a highlight on its front.
TEST(ClassicMistakes, SpecularOnANegativeDotProduct) {
    motor::test::points(6);
    const glm::vec3 n(0, 0, 1);
    // o·r < 0: light from the right, eye on the same side (o = (0.8, 0, 0.6)).
    // Unclamped, ρ = 2 makes (−0.28)² = 0.078 of light out of nothing.
    const glm::vec3 p1 = -2.0f * glm::vec3(0.8f, 0.0f, 0.6f), l1(0.8f, 0.0f, 0.6f);
    EXPECT_TRUE(no_highlight(lit(shiny, p1, n, l1), "o·r = -0.28 (is the cosine clamped by max(o·r, 0)?)"))
        << "a specular-only material (ρ = 2): (−0.28)² = 0.078 would be light out of nothing";
    // n·l < 0: the light below the surface, the eye grazing it near the mirror direction.
    const glm::vec3 o2 = glm::normalize(glm::vec3(0.0f, -1.0f, 0.05f)), p2 = -2.0f * o2, l2(0.0f, 0.6f, -0.8f);
    EXPECT_TRUE(no_highlight(lit(shiny, p2, n, l2), "n·l = -0.8, the eye grazing (is the highlight gated by n·l > 0?)"))
        << "the light is below the surface: no diffuse and no specular term";
    // n·l < 0 with the eye exactly on the mirror direction below the surface: o = r, o·r = 1,
    // a full highlight (1 with ρ = 2) unless the highlight is gated by n·l > 0.
    const glm::vec3 l3(0.0f, 0.6f, -0.8f), r3(0.0f, -0.6f, -0.8f), p3 = -2.0f * r3;
    EXPECT_TRUE(no_highlight(lit(shiny, p3, n, l3), "n·l = -0.8, o·r = 1 (is the highlight gated by n·l > 0?)"))
        << "the eye on the mirror direction below the surface: a full highlight 1 unless n·l > 0 gates it";
    // Material 2's ρ = 89.6: the model stays finite where pow(negative, 89.6) is NaN.
    const glm::vec3 c = lit(motor::report_material(2), p1, n, l1);
    EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b))
        << "material 2 (ρ = 89.6) where o·r = -0.28: pow(-0.28, 89.6) is NaN, so clamp the cosine (or skip it) "
           "before the power; seen " << c;
}

// Gouraud evaluates the model at the corners and blends colours; Phong blends the point and
// the normal and evaluates the model per pixel. Swapped, the picture with the highlight is
// the one that should not have it.
TEST(ClassicMistakes, GouraudAndPhongSwapped) {
    motor::test::points(5);
    const Dome dome;
    const int x = 200, y = 200;  // the middle of the triangle, where the highlight is
    const motor::Framebuffer g = dome.draw(motor::ShadingMode::gouraud);
    const motor::Framebuffer p = dome.draw(motor::ShadingMode::phong);
    ASSERT_GT(glm::length(dome.phong(x, y) - dome.gouraud(x, y)), 0.05f) << "the scene does not tell them apart";
    const char* gouraud_rule = "Gouraud: the model at the three corners, the colours blended with the pixel's "
                               "barycentric weights";
    const char* phong_rule = "Phong: the position and the normal blended, the normal renormalised, the model at "
                             "the pixel";
    EXPECT_TRUE(pixel_is(g, x, y, dome.gouraud(x, y), "Gouraud")) << gouraud_rule;
    EXPECT_TRUE(pixel_is(p, x, y, dome.phong(x, y), "Phong")) << phong_rule;
    // Swapped: each picture fails the other's check.
    EXPECT_FALSE(pixel_is(p, x, y, dome.gouraud(x, y), "Phong's picture as Gouraud"))
        << "the Phong picture shows Gouraud's colour at the middle pixel: are the two modes swapped?";
    EXPECT_FALSE(pixel_is(g, x, y, dome.phong(x, y), "Gouraud's picture as Phong"))
        << "the Gouraud picture has Phong's highlight at the middle pixel: are the two modes swapped?";
    // A few more pixels, off the middle.
    for (const auto& [px, py] : {std::pair{180, 230}, std::pair{215, 190}, std::pair{200, 160}}) {
        EXPECT_TRUE(pixel_is(g, px, py, dome.gouraud(px, py), "Gouraud")) << gouraud_rule;
        EXPECT_TRUE(pixel_is(p, px, py, dome.phong(px, py), "Phong")) << phong_rule;
    }
}

// A blend of unit normals is shorter than 1 inside the triangle: Phong shading must
// renormalise it before the model, or the diffuse term dims and the highlight breaks up.
TEST(ClassicMistakes, NormalNotRenormalisedAfterInterpolation) {
    motor::test::points(4);
    const Dome dome;
    const motor::Framebuffer p = dome.draw(motor::ShadingMode::phong);
    for (const auto& [x, y] : {std::pair{200, 200}, std::pair{185, 225}, std::pair{212, 185}}) {
        ASSERT_GT(glm::length(dome.phong(x, y, true) - dome.phong(x, y, false)), 1e-3f)
            << "the scene does not tell a renormalised normal from a blended one";
        EXPECT_TRUE(pixel_is(p, x, y, dome.phong(x, y, true), "Phong, renormalised"))
            << "a blend of unit normals is shorter than 1 inside the triangle: renormalise it before the model";
        EXPECT_FALSE(pixel_is(p, x, y, dome.phong(x, y, false), "the blended normal as it is"))
            << ": the picture is the model with the blended normal not renormalised";
    }
}
