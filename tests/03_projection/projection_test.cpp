// Chapter 03: perspective and orthographic projection, the viewport, the depth key.

#include <cmath>
#include <random>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_projection.hpp>
#include <glm/trigonometric.hpp>

#include "motor/camera.hpp"
#include "motor/error.hpp"
#include "motor/projection.hpp"
#include "test_support.hpp"

namespace {

/// Entry by entry, |a − b| ≤ tolerance·max(1, |b|); `what` names the case, `whose` b.
void expect_matrix_near(const glm::mat4& a, const glm::mat4& b, float tolerance, const std::string& what,
                        const char* whose) {
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            EXPECT_NEAR(a[col][row], b[col][row], tolerance * std::max(1.0f, std::abs(b[col][row])))
                << what << ": row " << row + 1 << ", column " << col + 1 << " is " << a[col][row] << ", " << whose
                << " has " << b[col][row] << " (GLM indexes m[column][row])";
}

/// "fovy 60, aspect 1.00, near 0.1, far 100": a frustum for a message.
std::string frustum_text(float fovy, float aspect, float near, float far) {
    return "fovy " + motor::test::number_text(fovy) + ", aspect " + motor::test::fixed(aspect) + ", near " +
           motor::test::number_text(near) + ", far " + motor::test::number_text(far);
}

struct Frustum {
    float fovy, aspect, near, far;
};
const Frustum frustums[] = {
    {60, 1, 0.1f, 100}, {45, 16.0f / 9.0f, 0.5f, 50}, {90, 0.75f, 1, 10},
    {10, 2, 0.01f, 1000}, {170, 1, 0.1f, 100}, {1, 1, 3, 4},
};

glm::vec3 ndc(const glm::vec4& clip) { return glm::vec3(clip) / clip.w; }

}  // namespace

TEST(Perspective, MatrixEqualsGlmPerspective) {
    motor::test::points(5);
    for (const Frustum& f : frustums) {
        const glm::mat4 ours = motor::projection_matrix(motor::perspective_fov(f.fovy, f.aspect, f.near, f.far));
        expect_matrix_near(ours, glm::perspective(glm::radians(f.fovy), f.aspect, f.near, f.far), 1e-6f,
                           "perspective, " + frustum_text(f.fovy, f.aspect, f.near, f.far), "glm::perspective");
    }
}

TEST(Perspective, FocalLengthIsTheCotangentOfHalfTheFieldOfView) {
    motor::test::points(3);
    EXPECT_NEAR(motor::perspective_fov(60, 1, 0.1f, 100).focal, std::sqrt(3.0), 1e-6)
        << "a 60 degree field of view: focal " << motor::perspective_fov(60, 1, 0.1f, 100).focal
        << ", expected cot 30 = sqrt 3 = 1.732051 (is the angle in degrees halved before the tangent?)";
    EXPECT_NEAR(motor::perspective_fov(90, 1, 0.1f, 100).focal, 1.0, 1e-6)
        << "a 90 degree field of view: focal " << motor::perspective_fov(90, 1, 0.1f, 100).focal
        << ", expected cot 45 = 1";
    // A point on the edge of the field of view lands on the edge of NDC, at any depth.
    for (const Frustum& f : frustums) {
        const motor::Projection p = motor::perspective_fov(f.fovy, f.aspect, f.near, f.far);
        const glm::mat4 m = motor::projection_matrix(p);
        const double t = std::tan(glm::radians(f.fovy / 2.0));
        for (double d : {0.5 * (f.near + f.far), static_cast<double>(f.near), static_cast<double>(f.far)}) {
            const glm::vec3 top(0.0f, static_cast<float>(d * t), static_cast<float>(-d));
            const glm::vec3 side(static_cast<float>(d * t * f.aspect), 0.0f, static_cast<float>(-d));
            const std::string frustum = frustum_text(f.fovy, f.aspect, f.near, f.far);
            EXPECT_NEAR(ndc(m * glm::vec4(top, 1)).y, 1.0f, 1e-5f)
                << frustum << ": the top edge of the view at distance " << d << " lands at NDC y = "
                << ndc(m * glm::vec4(top, 1)).y << ", expected 1";
            EXPECT_NEAR(ndc(m * glm::vec4(side, 1)).x, 1.0f, 1e-5f)
                << frustum << ": the right edge of the view at distance " << d << " lands at NDC x = "
                << ndc(m * glm::vec4(side, 1)).x << ", expected 1 (x is divided by the aspect)";
        }
        // The near plane maps to NDC z = −1, the far plane to +1.
        EXPECT_NEAR(ndc(m * glm::vec4(0, 0, -f.near, 1)).z, -1.0f, 1e-5f)
            << frustum_text(f.fovy, f.aspect, f.near, f.far) << ": the near plane lands at NDC z = "
            << ndc(m * glm::vec4(0, 0, -f.near, 1)).z << ", expected -1";
        EXPECT_NEAR(ndc(m * glm::vec4(0, 0, -f.far, 1)).z, 1.0f, 1e-4f)
            << frustum_text(f.fovy, f.aspect, f.near, f.far) << ": the far plane lands at NDC z = "
            << ndc(m * glm::vec4(0, 0, -f.far, 1)).z << ", expected +1";
    }
}

TEST(Perspective, ProjectPointIsTheReportFormulaAndTheMatrixPath) {
    motor::test::points(5);
    const motor::Projection p = motor::perspective_fov(60, 1, 0.1f, 100);
    const glm::mat4 m = motor::projection_matrix(p);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> depth(0.2f, 50.0f), across(-1.5f, 1.5f);
    for (int n = 0; n < 5000; ++n) {
        const float d = depth(rng);
        const glm::vec3 c(across(rng) * d, across(rng) * d, -d);
        const glm::vec2 ours = motor::project_point(c, p.focal);
        // x' = x·f/−z in double.
        const double fx = double(c.x) * p.focal / -double(c.z), fy = double(c.y) * p.focal / -double(c.z);
        const std::string point = "camera point " + motor::test::fixed(c, 4) + ": project_point gives " +
                                  motor::test::fixed(ours, 6);
        EXPECT_NEAR(ours.x, fx, 1e-6 * std::max(1.0, std::abs(fx)))
            << point << ", the report's x' = x f / -z is " << fx << " (f = " << p.focal << ")";
        EXPECT_NEAR(ours.y, fy, 1e-6 * std::max(1.0, std::abs(fy)))
            << point << ", the report's y' = y f / -z is " << fy << " (f = " << p.focal << ")";
        const glm::vec3 through_matrix = ndc(m * glm::vec4(c, 1));
        EXPECT_NEAR(ours.x, through_matrix.x, 1e-6 * std::max(1.0, std::abs(fx)))
            << point << ", the projection matrix and the divide by w give x = " << through_matrix.x;
        EXPECT_NEAR(ours.y, through_matrix.y, 1e-6 * std::max(1.0, std::abs(fy)))
            << point << ", the projection matrix and the divide by w give y = " << through_matrix.y;
    }
}

TEST(Orthographic, MatrixEqualsGlmOrtho) {
    motor::test::points(3);
    for (const Frustum& f : frustums) {
        const float half = 0.01f * f.fovy + 0.2f;
        const glm::mat4 ours = motor::projection_matrix(motor::orthographic(half, f.aspect, f.near, f.far));
        expect_matrix_near(ours, glm::ortho(-half * f.aspect, half * f.aspect, -half, half, f.near, f.far), 1e-6f,
                           "orthographic, half height " + motor::test::number_text(half) + ", aspect " +
                               motor::test::fixed(f.aspect) + ", near " + motor::test::number_text(f.near) +
                               ", far " + motor::test::number_text(f.far),
                           "glm::ortho");
    }
}

TEST(Orthographic, SizeDoesNotChangeWithDepth) {
    motor::test::points(1);
    const glm::mat4 m = motor::projection_matrix(motor::orthographic(1.5f, 1, 0.1f, 100));
    for (float z : {-0.1f, -1.0f, -37.0f, -100.0f}) {
        const glm::vec4 c = m * glm::vec4(0.75f, -1.5f, z, 1);
        const std::string seen = "orthographic, half height 1.5: camera point (0.75, -1.5, " +
                                 motor::test::number_text(z) + ") goes to clip " + motor::test::fixed(c, 4);
        EXPECT_EQ(c.w, 1.0f) << seen << ", expected w = 1 (no divide: size does not change with depth)";
        EXPECT_FLOAT_EQ(c.x, 0.5f) << seen << ", expected x = 0.75 / 1.5 = 0.5 at every depth";
        EXPECT_FLOAT_EQ(c.y, -1.0f) << seen << ", expected y = -1.5 / 1.5 = -1 at every depth";
    }
}

TEST(Projection, BadParametersThrow) {
    motor::test::points(1);
    const char* refuse = " must throw motor::Error: the field of view is in (0, 180) degrees, the aspect > 0, "
                         "0 < near < far, all finite";
    EXPECT_THROW(motor::perspective_fov(0, 1, 0.1f, 100), motor::Error) << "perspective_fov(fovy 0)" << refuse;
    EXPECT_THROW(motor::perspective_fov(180, 1, 0.1f, 100), motor::Error) << "perspective_fov(fovy 180)" << refuse;
    EXPECT_THROW(motor::perspective_fov(NAN, 1, 0.1f, 100), motor::Error) << "perspective_fov(fovy NaN)" << refuse;
    EXPECT_THROW(motor::perspective_fov(60, 0, 0.1f, 100), motor::Error) << "perspective_fov(aspect 0)" << refuse;
    EXPECT_THROW(motor::perspective_fov(60, 1, 0, 100), motor::Error) << "perspective_fov(near 0)" << refuse;
    EXPECT_THROW(motor::perspective_fov(60, 1, -1, 100), motor::Error) << "perspective_fov(near -1)" << refuse;
    EXPECT_THROW(motor::perspective_fov(60, 1, 10, 10), motor::Error) << "perspective_fov(near = far = 10)" << refuse;
    EXPECT_THROW(motor::perspective_fov(60, 1, 0.1f, INFINITY), motor::Error)
        << "perspective_fov(far infinite)" << refuse;
    EXPECT_THROW(motor::orthographic(0, 1, 0.1f, 100), motor::Error) << "orthographic(half height 0)" << refuse;
    EXPECT_THROW(motor::orthographic(1, -1, 0.1f, 100), motor::Error) << "orthographic(aspect -1)" << refuse;
    EXPECT_THROW(motor::orthographic(1, 1, 5, 1), motor::Error) << "orthographic(near 5, far 1)" << refuse;
    EXPECT_NO_THROW(motor::perspective_fov(179, 1, 0.001f, 1e6f))
        << "perspective_fov(fovy 179, near 0.001, far 1e6) is extreme but valid and must not throw";
}

TEST(Viewport, NdcCornersLandExactlyOnTheDeviceCorners) {
    motor::test::points(4);
    const motor::Viewport v{400, 400}, wide{640, 480};
    const auto kind = motor::ProjectionKind::perspective;
    for (float w : {1.0f, 0.1f, 3.0f, 7.0f, 1e-3f, 123.456f, 1e6f}) {
        for (const motor::Viewport& vp : {v, wide}) {
            const float W = static_cast<float>(vp.width), H = static_cast<float>(vp.height);
            const motor::ScreenVertex tl = motor::to_screen({-w, w, 0, w}, vp, kind);
            const motor::ScreenVertex tr = motor::to_screen({w, w, 0, w}, vp, kind);
            const motor::ScreenVertex bl = motor::to_screen({-w, -w, 0, w}, vp, kind);
            const motor::ScreenVertex br = motor::to_screen({w, -w, 0, w}, vp, kind);
            const motor::ScreenVertex centre = motor::to_screen({0, 0, 0, w}, vp, kind);
            // NDC y = +1 is the top row: y is flipped.
            const auto corner = [&](const char* name, const char* ndc_corner, const motor::ScreenVertex& s,
                                    float x, float y) {
                return std::string(name) + " NDC corner " + ndc_corner + " (w = " + motor::test::number_text(w) +
                       ") on a " + std::to_string(vp.width) + " x " + std::to_string(vp.height) +
                       " device lands at (" + motor::test::number_text(s.x) + ", " + motor::test::number_text(s.y) +
                       "), expected exactly (" + motor::test::number_text(x) + ", " + motor::test::number_text(y) +
                       "): x_s = (x/w + 1) W / 2, y_s = (1 - y/w) H / 2 (y flipped: NDC y = +1 is the top row)";
            };
            EXPECT_EQ(tl.x, 0.0f) << corner("the top-left", "(-1, 1)", tl, 0, 0);
            EXPECT_EQ(tl.y, 0.0f) << corner("the top-left", "(-1, 1)", tl, 0, 0);
            EXPECT_EQ(tr.x, W) << corner("the top-right", "(1, 1)", tr, W, 0);
            EXPECT_EQ(tr.y, 0.0f) << corner("the top-right", "(1, 1)", tr, W, 0);
            EXPECT_EQ(bl.x, 0.0f) << corner("the bottom-left", "(-1, -1)", bl, 0, H);
            EXPECT_EQ(bl.y, H) << corner("the bottom-left", "(-1, -1)", bl, 0, H);
            EXPECT_EQ(br.x, W) << corner("the bottom-right", "(1, -1)", br, W, H);
            EXPECT_EQ(br.y, H) << corner("the bottom-right", "(1, -1)", br, W, H);
            EXPECT_EQ(centre.x, W / 2) << corner("the centre", "(0, 0)", centre, W / 2, H / 2);
            EXPECT_EQ(centre.y, H / 2) << corner("the centre", "(0, 0)", centre, W / 2, H / 2);
        }
    }
}

TEST(Viewport, UpInTheCameraIsUpOnTheDevice) {
    motor::test::points(1);
    const glm::mat4 m = motor::projection_matrix(motor::perspective_fov(60, 1, 0.1f, 100));
    const motor::Viewport v{400, 400};
    const auto above = motor::to_screen(m * glm::vec4(0, 0.5f, -2, 1), v, motor::ProjectionKind::perspective);
    const auto right = motor::to_screen(m * glm::vec4(0.5f, 0, -2, 1), v, motor::ProjectionKind::perspective);
    const std::string seen = "on 400 x 400, (0, 0.5, -2) lands at (" + motor::test::fixed(above.x) + ", " +
                             motor::test::fixed(above.y) + ") and (0.5, 0, -2) at (" + motor::test::fixed(right.x) +
                             ", " + motor::test::fixed(right.y) + ")";
    EXPECT_LT(above.y, 200.0f)  // above the axis: nearer the top row
        << seen << ": a point above the view axis must land above the centre row 200 (device y grows downward)";
    EXPECT_EQ(above.x, 200.0f) << seen << ": a point above the view axis stays on the centre column 200";
    EXPECT_GT(right.x, 200.0f) << seen << ": a point right of the view axis must land right of the centre column 200";
    EXPECT_EQ(right.y, 200.0f) << seen << ": a point right of the view axis stays on the centre row 200";
}

TEST(Viewport, AgreesWithGlmProject) {
    motor::test::points(4);
    // glm::project is OpenGL's gluProject: window y grows upward and depth is 0…1. The
    // device is the same with y flipped: y_device = height − y_window.
    const motor::Viewport v{400, 300};
    const glm::vec4 window(0, 0, 400, 300);
    const glm::mat4 view = motor::report_camera(2);
    const motor::Projection persp = motor::perspective_fov(60, 400.0f / 300.0f, 0.1f, 100);
    const motor::Projection ortho = motor::orthographic(1.2f, 400.0f / 300.0f, 0.1f, 100);
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> coord(-1.0f, 1.0f);
    for (const motor::Projection& p : {persp, ortho}) {
        const glm::mat4 proj = motor::projection_matrix(p);
        for (int n = 0; n < 2000; ++n) {
            const glm::vec3 world(coord(rng), coord(rng), coord(rng));
            const glm::vec3 theirs = glm::project(world, view, proj, window);
            const motor::ScreenVertex ours = motor::to_screen(proj * view * glm::vec4(world, 1), v, p.kind);
            const std::string seen = std::string(p.kind == motor::ProjectionKind::orthographic ? "orthographic" : "perspective") +
                                     ", camera 2, world point " + motor::test::fixed(world, 3) + ": to_screen gives (" +
                                     motor::test::fixed(ours.x, 3) + ", " + motor::test::fixed(ours.y, 3) +
                                     "), glm::project (y flipped: 300 - y) (" + motor::test::fixed(theirs.x, 3) +
                                     ", " + motor::test::fixed(300.0f - theirs.y, 3) + ")";
            EXPECT_NEAR(ours.x, theirs.x, 1e-3f) << seen;
            EXPECT_NEAR(ours.y, 300.0f - theirs.y, 1e-3f) << seen << ": device y grows downward";
            if (p.kind == motor::ProjectionKind::orthographic) {
                EXPECT_NEAR(ours.depth, 1.0f - 2.0f * theirs.z, 1e-5f)  // −z_ndc
                    << seen << ": the orthographic depth key is " << ours.depth << ", expected -z_ndc = "
                    << 1.0f - 2.0f * theirs.z;
            }
        }
    }
}

TEST(Depth, PerspectiveKeyIsOneOverTheDistance) {
    motor::test::points(2);
    const glm::mat4 m = motor::projection_matrix(motor::perspective_fov(60, 1, 0.1f, 100));
    const motor::Viewport v{400, 400};
    float previous = INFINITY;
    for (float d : {0.1f, 0.25f, 1.0f, 2.0f, 3.5f, 10.0f, 99.0f, 100.0f}) {
        const motor::ScreenVertex s =
            motor::to_screen(m * glm::vec4(0.03f * d, -0.02f * d, -d, 1), v, motor::ProjectionKind::perspective);
        EXPECT_NEAR(s.depth, 1.0 / d, 1e-6 / d)  // the report's 1/z, with z the distance
            << "a point at distance " << d << ": depth key " << s.depth << ", expected 1/distance = " << 1.0 / d
            << " (the perspective key is 1/w, w = -z)";
        EXPECT_EQ(s.inv_w, s.depth) << "a point at distance " << d << ": inv_w " << s.inv_w << " and depth "
                                    << s.depth << " differ; in perspective both are 1/w";
        EXPECT_LT(s.depth, previous)  // larger key = nearer
            << "a point at distance " << d << " has key " << s.depth << ", not less than the nearer point's "
            << previous << ": a larger key is nearer";
        previous = s.depth;
    }
    // Orthographic: −z_ndc, also larger when nearer; 1/w is 1.
    const glm::mat4 o = motor::projection_matrix(motor::orthographic(1, 1, 0.1f, 100));
    const auto near = motor::to_screen(o * glm::vec4(0, 0, -0.1f, 1), v, motor::ProjectionKind::orthographic);
    const auto far = motor::to_screen(o * glm::vec4(0, 0, -100, 1), v, motor::ProjectionKind::orthographic);
    EXPECT_NEAR(near.depth, 1.0f, 1e-6f) << "orthographic: the near plane's key is " << near.depth
                                         << ", expected -z_ndc = 1 (nearer is larger)";
    EXPECT_NEAR(far.depth, -1.0f, 1e-6f) << "orthographic: the far plane's key is " << far.depth
                                         << ", expected -z_ndc = -1";
    EXPECT_EQ(near.inv_w, 1.0f) << "orthographic: inv_w is " << near.inv_w << ", expected 1 (w = 1)";
}

TEST(Depth, OneOverZIsAffineOnTheScreenAndZIsNot) {
    motor::test::points(4);
    // Points evenly spaced along a 3-D segment going away from the eye. Along the screen,
    // the depth key 1/z changes by the same amount per pixel; z itself does not.
    const glm::mat4 m = motor::projection_matrix(motor::perspective_fov(60, 1, 0.1f, 100));
    const motor::Viewport v{400, 400};
    const glm::vec3 a(-1.0f, 0.2f, -1.0f), b(1.0f, -0.4f, -9.0f);
    double worst_inverse = 0, worst_z = 0;
    const motor::ScreenVertex sa = motor::to_screen(m * glm::vec4(a, 1), v, motor::ProjectionKind::perspective);
    const motor::ScreenVertex sb = motor::to_screen(m * glm::vec4(b, 1), v, motor::ProjectionKind::perspective);
    for (int k = 1; k < 16; ++k) {
        const glm::vec3 p = a + (b - a) * (static_cast<float>(k) / 16.0f);
        const motor::ScreenVertex s = motor::to_screen(m * glm::vec4(p, 1), v, motor::ProjectionKind::perspective);
        const double along = (double(s.x) - sa.x) / (double(sb.x) - sa.x);  // 0…1 on the screen
        const double key = sa.depth + along * (double(sb.depth) - sa.depth);
        const double z = -1.0 / sa.depth + along * (-1.0 / sb.depth + 1.0 / sa.depth);
        worst_inverse = std::max(worst_inverse, std::abs(key - s.depth) / s.depth);
        worst_z = std::max(worst_z, std::abs(z - p.z) / -p.z);
    }
    EXPECT_LT(worst_inverse, 1e-5)  // affine, up to float rounding
        << "along a segment from distance 1 to 9, the depth key interpolated linearly on the screen is off by up to "
        << worst_inverse << " (relative), expected under 1e-5: the key must be 1/w, which is affine on the screen";
    EXPECT_GT(worst_z, 0.5)  // interpolating z on the screen is off by more than half
        << "the test's z interpolated on the screen is off by only " << worst_z << ", expected over 0.5";
}
