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

/// Entry by entry, |a − b| ≤ tolerance·max(1, |b|).
void expect_matrix_near(const glm::mat4& a, const glm::mat4& b, float tolerance) {
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            EXPECT_NEAR(a[col][row], b[col][row], tolerance * std::max(1.0f, std::abs(b[col][row])))
                << "entry [" << col << "][" << row << "]";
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
        SCOPED_TRACE(f.fovy);
        const glm::mat4 ours = motor::projection_matrix(motor::perspective_fov(f.fovy, f.aspect, f.near, f.far));
        expect_matrix_near(ours, glm::perspective(glm::radians(f.fovy), f.aspect, f.near, f.far), 1e-6f);
    }
}

TEST(Perspective, FocalLengthIsTheCotangentOfHalfTheFieldOfView) {
    motor::test::points(3);
    EXPECT_NEAR(motor::perspective_fov(60, 1, 0.1f, 100).focal, std::sqrt(3.0), 1e-6);
    EXPECT_NEAR(motor::perspective_fov(90, 1, 0.1f, 100).focal, 1.0, 1e-6);
    // A point on the edge of the field of view lands on the edge of NDC, at any depth.
    for (const Frustum& f : frustums) {
        const motor::Projection p = motor::perspective_fov(f.fovy, f.aspect, f.near, f.far);
        const glm::mat4 m = motor::projection_matrix(p);
        const double t = std::tan(glm::radians(f.fovy / 2.0));
        for (double d : {0.5 * (f.near + f.far), static_cast<double>(f.near), static_cast<double>(f.far)}) {
            const glm::vec3 top(0.0f, static_cast<float>(d * t), static_cast<float>(-d));
            const glm::vec3 side(static_cast<float>(d * t * f.aspect), 0.0f, static_cast<float>(-d));
            EXPECT_NEAR(ndc(m * glm::vec4(top, 1)).y, 1.0f, 1e-5f) << f.fovy << " at " << d;
            EXPECT_NEAR(ndc(m * glm::vec4(side, 1)).x, 1.0f, 1e-5f) << f.fovy << " at " << d;
        }
        // The near plane maps to NDC z = −1, the far plane to +1.
        EXPECT_NEAR(ndc(m * glm::vec4(0, 0, -f.near, 1)).z, -1.0f, 1e-5f);
        EXPECT_NEAR(ndc(m * glm::vec4(0, 0, -f.far, 1)).z, 1.0f, 1e-4f);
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
        EXPECT_NEAR(ours.x, fx, 1e-6 * std::max(1.0, std::abs(fx)));
        EXPECT_NEAR(ours.y, fy, 1e-6 * std::max(1.0, std::abs(fy)));
        const glm::vec3 through_matrix = ndc(m * glm::vec4(c, 1));
        EXPECT_NEAR(ours.x, through_matrix.x, 1e-6 * std::max(1.0, std::abs(fx)));
        EXPECT_NEAR(ours.y, through_matrix.y, 1e-6 * std::max(1.0, std::abs(fy)));
    }
}

TEST(Orthographic, MatrixEqualsGlmOrtho) {
    motor::test::points(3);
    for (const Frustum& f : frustums) {
        const float half = 0.01f * f.fovy + 0.2f;
        const glm::mat4 ours = motor::projection_matrix(motor::orthographic(half, f.aspect, f.near, f.far));
        expect_matrix_near(ours, glm::ortho(-half * f.aspect, half * f.aspect, -half, half, f.near, f.far), 1e-6f);
    }
}

TEST(Orthographic, SizeDoesNotChangeWithDepth) {
    motor::test::points(1);
    const glm::mat4 m = motor::projection_matrix(motor::orthographic(1.5f, 1, 0.1f, 100));
    for (float z : {-0.1f, -1.0f, -37.0f, -100.0f}) {
        const glm::vec4 c = m * glm::vec4(0.75f, -1.5f, z, 1);
        EXPECT_EQ(c.w, 1.0f);
        EXPECT_FLOAT_EQ(c.x, 0.5f);
        EXPECT_FLOAT_EQ(c.y, -1.0f);
    }
}

TEST(Projection, BadParametersThrow) {
    motor::test::points(1);
    EXPECT_THROW(motor::perspective_fov(0, 1, 0.1f, 100), motor::Error);
    EXPECT_THROW(motor::perspective_fov(180, 1, 0.1f, 100), motor::Error);
    EXPECT_THROW(motor::perspective_fov(NAN, 1, 0.1f, 100), motor::Error);
    EXPECT_THROW(motor::perspective_fov(60, 0, 0.1f, 100), motor::Error);
    EXPECT_THROW(motor::perspective_fov(60, 1, 0, 100), motor::Error);
    EXPECT_THROW(motor::perspective_fov(60, 1, -1, 100), motor::Error);
    EXPECT_THROW(motor::perspective_fov(60, 1, 10, 10), motor::Error);
    EXPECT_THROW(motor::perspective_fov(60, 1, 0.1f, INFINITY), motor::Error);
    EXPECT_THROW(motor::orthographic(0, 1, 0.1f, 100), motor::Error);
    EXPECT_THROW(motor::orthographic(1, -1, 0.1f, 100), motor::Error);
    EXPECT_THROW(motor::orthographic(1, 1, 5, 1), motor::Error);
    EXPECT_NO_THROW(motor::perspective_fov(179, 1, 0.001f, 1e6f));
}

TEST(Viewport, NdcCornersLandExactlyOnTheDeviceCorners) {
    motor::test::points(4);
    const motor::Viewport v{400, 400}, wide{640, 480};
    const auto kind = motor::ProjectionKind::perspective;
    for (float w : {1.0f, 0.1f, 3.0f, 7.0f, 1e-3f, 123.456f, 1e6f}) {
        SCOPED_TRACE(w);
        for (const motor::Viewport& vp : {v, wide}) {
            const float W = static_cast<float>(vp.width), H = static_cast<float>(vp.height);
            const motor::ScreenVertex tl = motor::to_screen({-w, w, 0, w}, vp, kind);
            const motor::ScreenVertex tr = motor::to_screen({w, w, 0, w}, vp, kind);
            const motor::ScreenVertex bl = motor::to_screen({-w, -w, 0, w}, vp, kind);
            const motor::ScreenVertex br = motor::to_screen({w, -w, 0, w}, vp, kind);
            const motor::ScreenVertex centre = motor::to_screen({0, 0, 0, w}, vp, kind);
            // NDC y = +1 is the top row: y is flipped.
            EXPECT_EQ(tl.x, 0.0f);
            EXPECT_EQ(tl.y, 0.0f);
            EXPECT_EQ(tr.x, W);
            EXPECT_EQ(tr.y, 0.0f);
            EXPECT_EQ(bl.x, 0.0f);
            EXPECT_EQ(bl.y, H);
            EXPECT_EQ(br.x, W);
            EXPECT_EQ(br.y, H);
            EXPECT_EQ(centre.x, W / 2);
            EXPECT_EQ(centre.y, H / 2);
        }
    }
}

TEST(Viewport, UpInTheCameraIsUpOnTheDevice) {
    motor::test::points(1);
    const glm::mat4 m = motor::projection_matrix(motor::perspective_fov(60, 1, 0.1f, 100));
    const motor::Viewport v{400, 400};
    const auto above = motor::to_screen(m * glm::vec4(0, 0.5f, -2, 1), v, motor::ProjectionKind::perspective);
    const auto right = motor::to_screen(m * glm::vec4(0.5f, 0, -2, 1), v, motor::ProjectionKind::perspective);
    EXPECT_LT(above.y, 200.0f);  // above the axis: nearer the top row
    EXPECT_EQ(above.x, 200.0f);
    EXPECT_GT(right.x, 200.0f);
    EXPECT_EQ(right.y, 200.0f);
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
            EXPECT_NEAR(ours.x, theirs.x, 1e-3f);
            EXPECT_NEAR(ours.y, 300.0f - theirs.y, 1e-3f);
            if (p.kind == motor::ProjectionKind::orthographic) {
                EXPECT_NEAR(ours.depth, 1.0f - 2.0f * theirs.z, 1e-5f);  // −z_ndc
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
        EXPECT_NEAR(s.depth, 1.0 / d, 1e-6 / d);  // the report's 1/z, with z the distance
        EXPECT_EQ(s.inv_w, s.depth);
        EXPECT_LT(s.depth, previous);  // larger key = nearer
        previous = s.depth;
    }
    // Orthographic: −z_ndc, also larger when nearer; 1/w is 1.
    const glm::mat4 o = motor::projection_matrix(motor::orthographic(1, 1, 0.1f, 100));
    const auto near = motor::to_screen(o * glm::vec4(0, 0, -0.1f, 1), v, motor::ProjectionKind::orthographic);
    const auto far = motor::to_screen(o * glm::vec4(0, 0, -100, 1), v, motor::ProjectionKind::orthographic);
    EXPECT_NEAR(near.depth, 1.0f, 1e-6f);
    EXPECT_NEAR(far.depth, -1.0f, 1e-6f);
    EXPECT_EQ(near.inv_w, 1.0f);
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
    EXPECT_LT(worst_inverse, 1e-5);  // affine, up to float rounding
    EXPECT_GT(worst_z, 0.5);         // interpolating z on the screen is off by more than half
}
