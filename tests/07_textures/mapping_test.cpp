// Chapter 07: texture mapping in the rasterizer. uv at the corners, the affine error against
// its closed form, perspective-correct uv against a double-precision ray cast, and the
// orientation of the texture on the cube.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include "motor/camera.hpp"
#include "motor/framebuffer.hpp"
#include "motor/obj.hpp"
#include "motor/pipeline.hpp"
#include "motor/projection.hpp"
#include "motor/raster.hpp"
#include "motor/texture.hpp"
#include "test_support.hpp"

namespace {

using motor::Fragment;
using motor::Interpolation;
using motor::Mesh;

constexpr int size = 400;

/// A planar quad p0 p1 p2 p3 (counter-clockwise) as two triangles (0,1,2) and (0,2,3).
Mesh quad(const std::array<glm::vec3, 4>& p, const std::array<glm::vec2, 4>& uv) {
    Mesh mesh;
    mesh.positions.assign(p.begin(), p.end());
    mesh.uvs.assign(uv.begin(), uv.end());
    mesh.triangles = {{{{{0, -1, 0}, {1, -1, 1}, {2, -1, 2}}}, 0}, {{{{0, -1, 0}, {2, -1, 2}, {3, -1, 3}}}, 0}};
    mesh.groups = {{"quad", ""}};
    return mesh;
}

/// Camera 1 with the report's perspective (60°, 400 × 400).
glm::mat4 world_to_clip() {
    return motor::projection_matrix(motor::perspective_fov(60.0f, 1.0f, 0.1f, 100.0f)) *
           motor::report_camera(1);
}

/// The uv the rasterizer gives every pixel centre the mesh covers; NaN where it covers none.
/// Also counts pixels written twice (a planar quad must write each pixel once).
std::vector<glm::vec2> render_uvs(const Mesh& mesh, Interpolation interpolation, int subpixel_bits,
                                  int* written_twice = nullptr) {
    motor::RasterOptions options;
    options.interpolation = interpolation;
    options.subpixel_bits = subpixel_bits;
    const auto clip = motor::transform_positions(mesh, world_to_clip());
    std::vector<glm::vec2> uv(size * size, glm::vec2(std::numeric_limits<float>::quiet_NaN()));
    int twice = 0;
    motor::draw_mesh(mesh, clip, motor::ProjectionKind::perspective, motor::Viewport{size, size}, options,
                     [&](int t, const Fragment& f) {
                         glm::vec2& out = uv[static_cast<std::size_t>(f.y) * size + f.x];
                         if (!std::isnan(out.x)) ++twice;
                         out = motor::interpolate_uv(motor::triangle_uvs(mesh, mesh.triangles[t]), f.bary);
                     });
    if (written_twice) *written_twice = twice;
    return uv;
}

/// What the tests below build on, each checked on one case worked by hand: "" when all give
/// the hand value, else a first line naming the broken stage and the test that shows it
/// (streamed first into a failed check's message, and only evaluated then).
std::string broken_stage(bool sampling_too = false) {
    try {
        const glm::vec2 uv = motor::interpolate_uv({glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(0, 1)},
                                                   glm::vec3(0.2f, 0.3f, 0.5f));
        if (glm::length(uv - glm::vec2(0.3f, 0.5f)) > 1e-6f)
            return "this test needs interpolate_uv(), which is broken: corner uvs (0,0), (1,0), (0,1) with weights "
                   "(0.2, 0.3, 0.5) give " + ::testing::PrintToString(uv) + ", expected (0.3, 0.5)\n";
        if (sampling_too) {
            motor::Texture two;
            two.width = 2;
            two.height = 1;
            two.texels = {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)};
            if (motor::sample(two, {0.25f, 0.5f}, {motor::Filter::nearest, motor::Wrap::clamp}) != glm::vec3(1, 0, 0))
                return "this test needs sample() with nearest filtering, which is broken: see the Sampling tests\n";
        }
    } catch (const std::exception& e) {
        return std::string("this test needs a function that is not ready: ") + e.what() + "\n";
    }
    return "";
}

// ---- uv at the corners -------------------------------------------------------------

/// Scan-converts a device triangle with the given corner uvs and 1/w, and returns the uv
/// the fragment at pixel (px, py) got, or NaN when that pixel is not covered.
glm::vec2 uv_at_pixel(const std::array<glm::vec2, 3>& xy, const std::array<glm::vec2, 3>& uv,
                      const std::array<float, 3>& inv_w, Interpolation interpolation, int px, int py) {
    std::array<motor::ScreenVertex, 3> v;
    for (int k = 0; k < 3; ++k) v[k] = {xy[k].x, xy[k].y, inv_w[k], inv_w[k]};
    motor::RasterOptions options;
    options.interpolation = interpolation;
    motor::EdgeBuffer edges;
    glm::vec2 found(std::numeric_limits<float>::quiet_NaN());
    motor::scan_triangle(v, {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)},
                         motor::Viewport{size, size}, options, edges, [&](const Fragment& f) {
                             if (f.x == px && f.y == py) found = motor::interpolate_uv(uv, f.bary);
                         });
    return found;
}

TEST(Mapping, UvIsExactAtTheCornersForBothInterpolations) {
    motor::test::points(4);
    // Corners on pixel centres. By the fill rule a triangle covers the pixel of a corner
    // that is the top-left end of a flat top edge, or the leftmost point of a row; each
    // triangle below has one such corner, checked as corner 0, 1 and 2 in turn.
    struct Case {
        std::array<glm::vec2, 3> xy;  // the covered corner first
        std::array<glm::vec2, 3> uv;
        std::array<float, 3> inv_w;
    };
    const Case cases[] = {
        {{{{40.5f, 30.5f}, {300.5f, 30.5f}, {150.5f, 350.5f}}},  // flat top: top-left corner
         {{{0.1f, 0.9f}, {0.8f, 0.7f}, {0.3f, 0.05f}}},
         {1.0f, 0.25f, 0.6f}},
        {{{{30.5f, 200.5f}, {250.5f, 380.5f}, {200.5f, 20.5f}}},  // leftmost corner of its row
         {{{0.75f, 0.2f}, {0.05f, 0.6f}, {0.9f, 0.95f}}},
         {0.2f, 1.0f, 0.45f}},
    };
    for (const Case& c : cases)
        for (int rotation = 0; rotation < 3; ++rotation) {
            // Rotate the corner order so the covered corner sits at index `rotation`.
            std::array<glm::vec2, 3> xy, uv;
            std::array<float, 3> inv_w;
            for (int k = 0; k < 3; ++k) {
                const int from = (k - rotation + 3) % 3;
                xy[k] = c.xy[from], uv[k] = c.uv[from], inv_w[k] = c.inv_w[from];
            }
            const int px = static_cast<int>(c.xy[0].x), py = static_cast<int>(c.xy[0].y);
            for (const Interpolation mode : {Interpolation::affine, Interpolation::perspective}) {
                const glm::vec2 got = uv_at_pixel(xy, uv, inv_w, mode, px, py);
                const char* name = mode == Interpolation::affine ? "affine" : "perspective";
                ASSERT_FALSE(std::isnan(got.x))
                    << "the pixel (" << px << ", " << py << ") of the corner " << rotation << " is not covered ("
                    << name << "): scan conversion (chapter 04) must cover it by the fill rule";
                // Float evaluation of the screen planes away from their base corner.
                EXPECT_NEAR(got.x, c.uv[0].x, 2e-6f)
                    << broken_stage() << name << ", the corner on pixel (" << px << ", " << py << ") as corner "
                    << rotation << ": its uv is the corner's own " << c.uv[0] << ", seen " << got
                    << " (at a corner the weights are (1, 0, 0) in its order: are uv[k] and bary[k] paired?)";
                EXPECT_NEAR(got.y, c.uv[0].y, 2e-6f)
                    << broken_stage() << name << ", the corner on pixel (" << px << ", " << py << ") as corner "
                    << rotation << ": v is the corner's " << c.uv[0].y << ", seen " << got.y;
            }
        }
}

// ---- the affine error in closed form -------------------------------------------------

TEST(Mapping, AffineErrorOnAQuadMatchesItsClosedForm) {
    motor::test::points(4);
    // A 1 × 3.6 rectangle whose edges run along x (so they are horizontal on the screen):
    // near edge 1 unit from the eye, far edge 4 units, v from 0 (near) to V = 1 (far).
    //
    // Let s ∈ [0, 1] be the fraction of the way from the near edge's row to the far edge's.
    // Both triangles of the quad have v = 0 along the near edge and v = V along the far one
    // (or at its end), so affine v is linear in screen y alone: v_affine = V·s. 1/w is
    // affine on the screen too: 1/w = (1 − s)·q_n + s·q_f, and so is v/w = s·V·q_f. Hence
    //   v_perspective = V·s·r / (1 − s + s·r),  r = q_f / q_n = w_near / w_far,
    //   error(s) = v_affine − v_perspective = V·s(1 − s)(1 − r) / (1 + s(r − 1)),
    // largest at s* = 1 / (1 + √r), where it is V·(1 − √r) / (1 + √r). For r = ¼: V/3.
    const Mesh mesh = quad({glm::vec3(-0.5f, -0.45f, 1.0f), glm::vec3(0.5f, -0.45f, 1.0f),
                            glm::vec3(0.5f, 1.5f, -2.0f), glm::vec3(-0.5f, 1.5f, -2.0f)},
                           {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)});
    const double V = 1.0;
    // Rows of the two edges on the device, in double, from the same clip coordinates.
    const glm::mat4 m = world_to_clip();
    auto device_y = [&](const glm::vec3& p) {
        const glm::dvec4 c(m * glm::vec4(p, 1.0f));
        return (1.0 - c.y / c.w) * 0.5 * size;
    };
    const double y_near = device_y(mesh.positions[0]), y_far = device_y(mesh.positions[2]);
    const double r = 1.0 / 4.0;  // w_near / w_far
    const double bound = V * (1.0 - std::sqrt(r)) / (1.0 + std::sqrt(r));
    EXPECT_NEAR(bound, 1.0 / 3.0, 1e-15) << "the test's own closed form (not your code): " << bound;

    // Vertices unsnapped, so the device triangle is exactly the projected one.
    int twice = 0;
    const auto affine = render_uvs(mesh, Interpolation::affine, -1, &twice);
    EXPECT_EQ(twice, 0) << twice << " pixels were written by both triangles of the planar quad: the shared edge "
                           "belongs to one of them (chapter 04's fill rule)";
    const auto perspective = render_uvs(mesh, Interpolation::perspective, -1);
    double measured_max = 0.0, sampled_bound = 0.0, worst_formula = 0.0;
    int covered = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::vec2 a = affine[y * size + x], p = perspective[y * size + x];
            ASSERT_EQ(std::isnan(a.x), std::isnan(p.x))
                << "pixel (" << x << ", " << y << ") is covered in one interpolation mode only: the mode changes "
                << "the uv, never which pixels a triangle covers";
            if (std::isnan(a.x)) continue;
            ++covered;
            const double s = (y + 0.5 - y_near) / (y_far - y_near);
            const double error = V * s * (1 - s) * (1 - r) / (1 + s * (r - 1));
            worst_formula = std::max(worst_formula, std::abs(a.y - V * s));
            worst_formula = std::max(worst_formula, std::abs(p.y - V * s * r / (1 - s + s * r)));
            measured_max = std::max(measured_max, static_cast<double>(a.y - p.y));
            sampled_bound = std::max(sampled_bound, error);
        }
    ASSERT_GT(covered, 20000) << "the quad covers only " << covered << " pixels, expected more than 20000";
    // Every pixel: both v's are the closed forms above.
    EXPECT_LT(worst_formula, 1e-5)
        << broken_stage() << "some pixel's v is " << worst_formula << " off its closed form (affine: v = V·s; "
        << "perspective: V·s·r / (1 − s + s·r), r = ¼, s the fraction of the way from the near row to the far row); "
        << "expected under 1e-5";
    // The largest error: the closed form at the pixel rows, never above the continuous bound
    // and within a row's worth of curvature of it.
    EXPECT_NEAR(measured_max, sampled_bound, 1e-5)
        << broken_stage() << "the largest affine − perspective difference in v is " << measured_max
        << ", expected the closed form's " << sampled_bound << " at the pixel rows (at most V/3)";
    EXPECT_LE(sampled_bound, bound) << "the test's own closed form at the rows, " << sampled_bound
                                    << ", above its continuous bound " << bound << " (not your code)";
    EXPECT_GT(sampled_bound, bound - 1e-4) << "the test's own closed form at the rows, " << sampled_bound
                                           << ", far below its bound " << bound << " (not your code)";
    std::cout << "affine error: measured max " << measured_max << ", closed form at the rows "
              << sampled_bound << ", bound " << bound << "; worst pixel off its formula by "
              << worst_formula << "\n";
}

// ---- perspective-correct against a ray cast ------------------------------------------

/// A parallelogram o, o+e1, o+e1+e2, o+e2 in world space with uv = (a, 3b) at o + a·e1 + b·e2:
/// uv is affine in 3-D, so the exact uv at any point of it is known.
struct Parallelogram {
    glm::dvec3 o{-0.6, -0.5, 0.7}, e1{1.2, -0.15, -0.5}, e2{0.25, 1.4, -3.5};
    Mesh mesh() const {
        const glm::vec3 p0(o), p1(o + e1), p2(o + e1 + e2), p3(o + e2);
        return quad({p0, p1, p2, p3}, {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 3), glm::vec2(0, 3)});
    }
    /// The exact uv where the ray through pixel centre (x+½, y+½) meets the plane, in double:
    /// camera 1 puts the eye at (0,0,2) looking down −z; the ray is eye + t·d.
    glm::dvec2 uv_at(int x, int y) const {
        const double f = 1.0 / std::tan(30.0 * 3.14159265358979323846 / 180.0);
        const double ndc_x = (x + 0.5) / (0.5 * size) - 1.0, ndc_y = 1.0 - (y + 0.5) / (0.5 * size);
        const glm::dvec3 d(ndc_x / f, ndc_y / f, -1.0), eye(0, 0, 2);
        // o + a·e1 + b·e2 = eye + t·d  ⇔  [e1 e2 −d]·(a, b, t) = eye − o.
        const glm::dvec3 abt = glm::inverse(glm::dmat3(e1, e2, -d)) * (eye - o);
        return {abt.x, 3.0 * abt.y};
    }
};

/// Largest |uv − exact uv| over the covered pixels; counts them in `covered`.
double max_error_against_ray(const std::vector<glm::vec2>& uv, const Parallelogram& shape, int& covered) {
    double worst = 0.0;
    covered = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::vec2 got = uv[y * size + x];
            if (std::isnan(got.x)) continue;
            ++covered;
            const glm::dvec2 want = shape.uv_at(x, y);
            worst = std::max({worst, std::abs(got.x - want.x), std::abs(got.y - want.y)});
        }
    return worst;
}

TEST(Mapping, PerspectiveCorrectUvMatchesADoublePrecisionRayCast) {
    motor::test::points(5);
    const Parallelogram shape;
    const Mesh mesh = shape.mesh();
    int covered = 0;
    // Unsnapped vertices: the device triangle is the projected one, and so is the ray's.
    const double unsnapped = max_error_against_ray(render_uvs(mesh, Interpolation::perspective, -1), shape, covered);
    ASSERT_GT(covered, 20000) << "the parallelogram covers only " << covered << " pixels, expected more than 20000";
    EXPECT_LT(unsnapped, 1e-4)
        << broken_stage() << "perspective-correct uv, vertices unsnapped: the worst pixel is " << unsnapped
        << " (in uv) from the ray cast's exact uv, expected under 1e-4 (interpolate u/w, v/w and 1/w, divide per "
        << "pixel; the weights from chapter 04 already are the perspective ones)";
    // The default 1/256-pixel vertex snap moves each corner by at most 1/512 px; on this
    // quad that stays inside the same bound.
    const double snapped = max_error_against_ray(render_uvs(mesh, Interpolation::perspective, 8), shape, covered);
    EXPECT_LT(snapped, 1e-4) << broken_stage() << "perspective-correct uv, vertices snapped to 1/256 px: the worst "
                             << "pixel is " << snapped << " from the ray cast's uv, expected under 1e-4";
    // The ray cast can tell the two mappings apart: affine is far off on this quad.
    const double affine = max_error_against_ray(render_uvs(mesh, Interpolation::affine, -1), shape, covered);
    EXPECT_GT(affine, 0.1) << broken_stage() << "affine uv is only " << affine << " from the ray cast at worst, "
                           << "expected more than 0.1 on this slanted quad: does affine mode still divide by w?";
    std::cout << "max |uv - ray-cast uv|: perspective " << unsnapped << " (snapped " << snapped
              << "), affine " << affine << "\n";
}

// ---- orientation: v is up, nothing mirrored ------------------------------------------

TEST(Mapping, CubeFacesShowTheTextureUprightAndUnmirrored) {
    motor::test::points(4);
    // A 2 × 2 texture: red top-left, green top-right, blue bottom-left, white bottom-right.
    motor::Image quadrants(2, 2);
    quadrants.at(0, 0) = {255, 0, 0};
    quadrants.at(1, 0) = {0, 255, 0};
    quadrants.at(0, 1) = {0, 0, 255};
    quadrants.at(1, 1) = {255, 255, 255};
    const motor::Texture texture = motor::texture_from_image(quadrants);
    const Mesh cube = motor::load_obj(motor::test::asset("meshes/cube.obj"));
    const glm::mat4 projection = motor::projection_matrix(motor::perspective_fov(60.0f, 1.0f, 0.1f, 100.0f));
    // Camera 1 looks at the +z face, camera 3 (from behind) at the −z face: each must show
    // the texture as it is in the image, red at the top left.
    for (const int camera : {1, 3}) {
        motor::Framebuffer target(size, size);
        const auto clip = motor::transform_positions(cube, projection * motor::report_camera(camera));
        motor::draw_textured_mesh(cube, clip, motor::ProjectionKind::perspective, motor::RasterOptions{},
                                  texture, {motor::Filter::nearest, motor::Wrap::clamp}, glm::vec3(0.5f),
                                  target, nullptr, [](int, const Fragment&, glm::vec3 albedo) { return albedo; });
        const motor::Image image = target.to_image();
        // The face spans about pixels 85…315; sample well inside each quarter.
        const std::string face = camera == 1 ? "camera 1, the +z face" : "camera 3, the −z face";
        const std::string hint = "; red top-left, green top-right, blue bottom-left, white bottom-right as in the "
                                 "image: left-right swapped is u mirrored, top-bottom is v = 1 not at row 0";
        EXPECT_EQ(image.at(140, 140), (motor::Rgb8{255, 0, 0}))
            << broken_stage(true) << face << ", the top-left quarter (pixel (140, 140)): expected red" << hint;
        EXPECT_EQ(image.at(260, 140), (motor::Rgb8{0, 255, 0}))
            << broken_stage(true) << face << ", the top-right quarter (pixel (260, 140)): expected green" << hint;
        EXPECT_EQ(image.at(140, 260), (motor::Rgb8{0, 0, 255}))
            << broken_stage(true) << face << ", the bottom-left quarter (pixel (140, 260)): expected blue" << hint;
        EXPECT_EQ(image.at(260, 260), (motor::Rgb8{255, 255, 255}))
            << broken_stage(true) << face << ", the bottom-right quarter (pixel (260, 260)): expected white" << hint;
    }
}

}  // namespace
