// Chapter 07's classic mistakes, one named test each. Each test holds the texture mapping
// to an independent answer (a ray cast in double, the faces chosen by hand) and checks that
// the case tells the right answer from the mistaken one.

#include <cmath>
#include <sstream>
#include <vector>

#include <glm/geometric.hpp>

#include "motor/framebuffer.hpp"
#include "motor/mesh.hpp"
#include "motor/pipeline.hpp"
#include "motor/projection.hpp"
#include "motor/texture.hpp"
#include "test_support.hpp"

namespace {

constexpr int size = 96;

/// A square receding from the eye (z from −1.2 to −8), uv (0,0) … (1,1), seen in perspective.
motor::Mesh receding_square() {
    motor::Mesh m;
    m.positions = {{-1, -1, -1.2f}, {1, -1, -1.2f}, {1, 0.6f, -8}, {-1, 0.6f, -8}};
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.triangles.push_back({{motor::Corner{0, -1, 0}, motor::Corner{1, -1, 1}, motor::Corner{2, -1, 2}}, 0});
    m.triangles.push_back({{motor::Corner{0, -1, 0}, motor::Corner{2, -1, 2}, motor::Corner{3, -1, 3}}, 0});
    m.groups.push_back({});
    return m;
}

/// A texture whose red is the column: 256 × 1, texel i = i/255. With nearest sampling the
/// red of a pixel tells u to 1/256.
motor::Texture u_ramp() {
    motor::Texture t;
    t.width = 256;
    t.height = 1;
    for (int i = 0; i < 256; ++i) t.texels.emplace_back(i / 255.0f, 0.0f, 0.0f);
    return t;
}

/// Draws the square textured, unlit, with the given interpolation.
motor::Framebuffer draw(const motor::Mesh& mesh, motor::Interpolation interpolation, motor::TriangleIds* ids = nullptr) {
    const motor::Projection projection = motor::perspective_fov(60.0f, 1.0f, 0.1f, 100.0f);
    const std::vector<glm::vec4> clip = motor::transform_positions(mesh, motor::projection_matrix(projection));
    motor::RasterOptions options;
    options.interpolation = interpolation;
    options.subpixel_bits = -1;
    motor::Framebuffer fb(size, size);
    motor::Sampler nearest;
    nearest.filter = motor::Filter::nearest;
    nearest.wrap = motor::Wrap::clamp;
    motor::draw_textured_mesh(mesh, clip, motor::ProjectionKind::perspective, options, u_ramp(), nearest,
                              glm::vec3(0.0f, 1.0f, 0.0f), fb, ids,
                              [](int, const motor::Fragment&, glm::vec3 albedo) { return albedo; });
    return fb;
}

/// u where pixel (x, y)'s ray meets the square (the plane through corners 0, 1, 3), in double.
double ray_cast_u(const motor::Mesh& m, int x, int y) {
    const double f = motor::perspective_fov(60.0f, 1.0f, 0.1f, 100.0f).focal;
    const double xn = (x + 0.5) / size * 2 - 1, yn = 1 - (y + 0.5) / size * 2;
    const glm::dvec3 d(xn / f, yn / f, -1.0);
    const glm::dvec3 a(m.positions[0]), eu = glm::dvec3(m.positions[1]) - a, ev = glm::dvec3(m.positions[3]) - a;
    const glm::dvec3 n = glm::cross(eu, ev);
    const glm::dvec3 hit = d * (glm::dot(n, a) / glm::dot(n, d));
    // hit = a + u·eu + v·ev; eu is along x, so u comes from x alone.
    return (hit.x - a.x) / eu.x;
}

/// The check: every covered pixel shows the texel column the ray cast says (±1 texel).
::testing::AssertionResult u_matches_ray_cast(const motor::Framebuffer& fb, const motor::Mesh& m) {
    int covered = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (!fb.covered(x, y)) continue;
            ++covered;
            const double want = ray_cast_u(m, x, y);
            const double got = (fb.color[fb.index(x, y)].r * 255.0 + 0.5) / 256.0;  // the texel's centre
            if (std::abs(got - want) > 1.5 / 256.0)
                return ::testing::AssertionFailure() << "pixel (" << x << ", " << y << "): texture u " << got
                                                     << ", the ray cast says " << want;
        }
    if (covered < 500) return ::testing::AssertionFailure() << "only " << covered << " pixels covered";
    return ::testing::AssertionSuccess();
}

}  // namespace

// In perspective, u and v are not affine on the screen: u/w, v/w and 1/w are. Affine
// weights bunch the far half of the texture and bend its lines at the quad's diagonal.
TEST(ClassicMistakes, AffineWherePerspectiveCorrectWasAsked) {
    motor::test::points(4);
    const motor::Mesh m = receding_square();
    EXPECT_TRUE(u_matches_ray_cast(draw(m, motor::Interpolation::perspective), m))
        << " (perspective-correct: u/w and 1/w are affine on the screen, u = (u/w)/(1/w) per pixel; within 1.5 "
           "texels of the ray cast)";
    EXPECT_FALSE(u_matches_ray_cast(draw(m, motor::Interpolation::affine), m))
        << "affine interpolation matched the ray cast on the receding square: is affine mode dividing by w too?";
}

// Only the faces that carry uvs are textured; every other face keeps the plain albedo and
// is never sampled. Sampling every face smears untextured faces with one texel, or paints
// them magenta (missing_texel_color) where they have no uv.
TEST(ClassicMistakes, TextureOnEveryFaceInsteadOfTheChosenOnes) {
    motor::test::points(4);
    motor::Mesh m = receding_square();
    for (motor::Corner& c : m.triangles[1].corners) c.uv = -1;  // only triangle 0 is textured
    const auto only_chosen_faces = [&](const motor::Framebuffer& fb, const motor::TriangleIds& ids) -> ::testing::AssertionResult {
        int textured = 0, plain = 0;
        for (std::size_t i = 0; i < ids.size(); ++i) {
            if (ids[i] < 0) continue;
            const glm::vec3 c = fb.color[i];
            const bool is_plain = c == glm::vec3(0.0f, 1.0f, 0.0f);
            if (ids[i] == 1 && !is_plain)
                return ::testing::AssertionFailure() << "pixel " << i % size << ", " << i / size
                                                     << " of the untextured face shows (" << c.r << ", " << c.g << ", " << c.b
                                                     << ") instead of its plain albedo (0, 1, 0)";
            if (ids[i] == 0 && is_plain)
                return ::testing::AssertionFailure() << "pixel " << i % size << ", " << i / size << " of the textured face is plain";
            ++(ids[i] == 1 ? plain : textured);
        }
        if (textured < 100 || plain < 100) return ::testing::AssertionFailure() << textured << " textured, " << plain << " plain pixels";
        return ::testing::AssertionSuccess();
    };
    motor::TriangleIds ids;
    const motor::Framebuffer fb = draw(m, motor::Interpolation::perspective, &ids);
    EXPECT_TRUE(only_chosen_faces(fb, ids)) << " (triangle 0 textured, triangle 1 without uvs)";
    // The other way round: triangle 1 keeps its uvs, triangle 0 has none. A face's own
    // corners decide, not the mesh as a whole (which has uvs in both cases).
    motor::Mesh other = receding_square();
    for (motor::Corner& c : other.triangles[0].corners) c.uv = -1;
    const motor::Framebuffer fb_other = draw(other, motor::Interpolation::perspective, &ids);
    for (int& id : ids)
        if (id >= 0) id = 1 - id;  // the check's names: 0 textured, 1 plain
    EXPECT_TRUE(only_chosen_faces(fb_other, ids)) << " (triangle 1 textured, triangle 0 without uvs)";
}

// The texel is the albedo: it scales the ambient and diffuse terms and never the highlight
// (a red texture under a white light has a white highlight). draw_textured_mesh() hands the
// texel to light(), which knows which terms it scales, and writes what light() returns.
// Lighting the face as white and multiplying the result by the texel tints the highlight.
TEST(ClassicMistakes, TextureTintsTheHighlight) {
    motor::test::points(2);
    const motor::Mesh m = receding_square();
    const motor::Projection projection = motor::perspective_fov(60.0f, 1.0f, 0.1f, 100.0f);
    const std::vector<glm::vec4> clip = motor::transform_positions(m, motor::projection_matrix(projection));
    motor::Framebuffer fb(size, size);
    const motor::Sampler nearest{motor::Filter::nearest, motor::Wrap::clamp};
    // A light() with a highlight of 0.6 that the albedo does not scale and a diffuse part of
    // 0.3 that it does. The texture is red (u, 0, 0): green and blue are the highlight alone.
    const glm::vec3 highlight(0.6f), diffuse(0.3f);
    motor::draw_textured_mesh(m, clip, motor::ProjectionKind::perspective, {}, u_ramp(), nearest, glm::vec3(1.0f), fb,
                              nullptr, [&](int, const motor::Fragment&, glm::vec3 albedo) {
                                  return highlight + albedo * diffuse;
                              });
    int covered = 0;
    for (int i = 0; i < size * size; ++i) {
        if (fb.depth[static_cast<std::size_t>(i)] == -INFINITY) continue;
        ++covered;
        const glm::vec3 c = fb.color[static_cast<std::size_t>(i)];
        ASSERT_EQ(c.g, 0.6f) << "pixel (" << i % size << ", " << i / size << "): green " << c.g
                             << ", expected 0.6, the highlight light() returned for a texel with no green ("
                             << c.r << " red): the texel goes into light(), not onto its result";
    }
    EXPECT_GT(covered, 500) << "the receding square covers only " << covered << " pixels, expected more than 500";
}
