// Chapter 03's classic mistakes, one named test each. Each test holds the projection to a
// hand-computed answer. The mistakes themselves are tests/mutants/chapter-03.toml: `make
// mutants` makes each in the solution and checks that these tests fail.

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "motor/projection.hpp"
#include "test_support.hpp"

namespace {

/// The check of where a camera-space point lands: (x', y') = (x·f/−z, y·f/−z).
::testing::AssertionResult lands_at(glm::vec2 got, glm::vec3 c, float f) {
    const double want_x = double(c.x) * f / -double(c.z), want_y = double(c.y) * f / -double(c.z);
    if (std::abs(got.x - want_x) < 1e-5 && std::abs(got.y - want_y) < 1e-5) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "camera point (" << c.x << ", " << c.y << ", " << c.z << "), f " << f
                                         << ": projected to (" << got.x << ", " << got.y << "), expected ("
                                         << want_x << ", " << want_y << ")";
}

/// The check of a device position: NDC (x, y) maps to ((x+1)/2·W, (1−y)/2·H), y down.
::testing::AssertionResult on_the_device(const motor::ScreenVertex& v, glm::vec2 ndc, motor::Viewport vp) {
    const double want_x = (ndc.x + 1.0) / 2.0 * vp.width, want_y = (1.0 - ndc.y) / 2.0 * vp.height;
    if (std::abs(v.x - want_x) < 1e-3 && std::abs(v.y - want_y) < 1e-3) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "NDC (" << ndc.x << ", " << ndc.y << ") on " << vp.width << "x"
                                         << vp.height << ": device (" << v.x << ", " << v.y << "), expected ("
                                         << want_x << ", " << want_y << ")";
}

}  // namespace

// The camera looks down −z: a point in front has z < 0, and the divide is by −z (w = −z).
// Dividing by z mirrors the picture through its centre (x and y change sign).
TEST(ClassicMistakes, DividingByZInsteadOfMinusZ) {
    motor::test::points(5);
    const float f = motor::perspective_fov(60.0f, 1.0f, 0.1f, 100.0f).focal;
    const glm::vec3 c(0.6f, 0.3f, -2.0f);
    EXPECT_TRUE(lands_at(motor::project_point(c, f), c, f));
    // The matrix path: its w must be −z, positive in front of the eye.
    const glm::mat4 m = motor::projection_matrix(motor::perspective_fov(60.0f, 1.0f, 0.1f, 100.0f));
    const glm::vec4 clip = m * glm::vec4(c, 1.0f);
    EXPECT_FLOAT_EQ(clip.w, 2.0f) << "camera point (0.6, 0.3, -2): the projection matrix gives w = " << clip.w
                                  << ", expected -z = 2 (positive in front of the eye: the last row is (0, 0, -1, 0))";
    EXPECT_TRUE(lands_at({clip.x / clip.w, clip.y / clip.w}, c, f));
}

// NDC y points up, device rows count down: y_device = (1 − y_ndc)/2·H. Without the flip
// the bunny stands on its head.
TEST(ClassicMistakes, YNotFlippedToTheDevice) {
    motor::test::points(5);
    const motor::Viewport vp{400, 300};
    const glm::vec2 ndc(0.5f, 0.5f);  // right of and above the centre
    const motor::ScreenVertex v =
        motor::to_screen(glm::vec4(ndc.x * 2.0f, ndc.y * 2.0f, 0.0f, 2.0f), vp, motor::ProjectionKind::perspective);
    EXPECT_TRUE(on_the_device(v, ndc, vp));
    EXPECT_LT(v.y, vp.height / 2.0f) << "a point above the centre must be in the upper half (smaller y)";
    // The corners: NDC (−1, 1), the top left, is device (0, 0).
    const motor::ScreenVertex corner =
        motor::to_screen(glm::vec4(-1.0f, 1.0f, 0.0f, 1.0f), vp, motor::ProjectionKind::orthographic);
    EXPECT_EQ(corner.x, 0.0f) << "NDC (-1, 1), the top left, lands at (" << corner.x << ", " << corner.y
                              << "), expected device (0, 0)";
    EXPECT_EQ(corner.y, 0.0f) << "NDC (-1, 1), the top left, lands at (" << corner.x << ", " << corner.y
                              << "), expected device (0, 0): y_device = (1 - y_ndc) / 2 H";
}

// The perspective depth key is 1/z (1/w), which is affine on the screen; −z itself is not,
// and a key that is not affine cannot be interpolated across a triangle.
TEST(ClassicMistakes, DepthKeyIsOneOverZNotZ) {
    motor::test::points(3);
    const glm::mat4 m = motor::projection_matrix(motor::perspective_fov(60.0f, 1.0f, 0.1f, 100.0f));
    const motor::Viewport vp{400, 400};
    for (const float z : {-0.5f, -2.0f, -7.0f}) {
        const motor::ScreenVertex v = motor::to_screen(m * glm::vec4(0.1f, 0.2f, z, 1.0f), vp, motor::ProjectionKind::perspective);
        EXPECT_NEAR(v.depth, 1.0f / -z, 1e-6f) << "camera z " << z;
    }
    // Larger = nearer: the nearer of two points has the larger key.
    const auto key = [&](float z) {
        return motor::to_screen(m * glm::vec4(0, 0, z, 1), vp, motor::ProjectionKind::perspective).depth;
    };
    EXPECT_GT(key(-1.0f), key(-3.0f)) << "the key at distance 1 is " << key(-1.0f) << ", at distance 3 "
                                      << key(-3.0f) << ": the nearer point must have the larger key (1/z)";
}

// A corner made by cutting an edge must lie exactly on the plane that cut it: z = −w on the
// near plane, z = w on the far one. The interpolation z_in + t·(z_out − z_in) rounds, and a
// corner far off (more than 4096 near distances away, which clip_triangle(clip, projection)
// measures from w) gives a t for which z + w is not 0 at all: left as it is, the corner sits
// outside the volume it was just clipped to. Random triangles through both planes, ordinary
// ones and ground-plane-sized ones: every new corner must be exactly on one of them.
TEST(ClassicMistakes, ClippedCornerNotSnappedOntoThePlane) {
    motor::test::points(2);
    std::mt19937 random(2022);
    const motor::Projection projection = motor::perspective_fov(60.0f, 1.0f, 0.1f, 100.0f);
    const glm::mat4 m = motor::projection_matrix(projection);
    int cut_corners = 0;
    // Ordinary triangles, and ground-plane-sized ones: a corner by the eye (behind the near
    // plane or just in front of it), the other two up to a million units away.
    std::uniform_real_distribution<float> xy(-3.0f, 3.0f), z(-120.0f, 2.0f), near_z(-0.5f, 1.0f);
    std::uniform_real_distribution<float> far_xy(-1e6f, 1e6f), far_z(-1e6f, -1e3f);
    for (const bool huge : {false, true}) {
        for (int n = 0; n < 2000; ++n) {
            std::array<glm::vec4, 3> clip;
            for (int k = 0; k < 3; ++k) {
                const glm::vec3 c = !huge ? glm::vec3(xy(random), xy(random), z(random))
                                  : k == 0 ? glm::vec3(xy(random), xy(random), near_z(random))
                                           : glm::vec3(far_xy(random), far_xy(random), far_z(random));
                clip[k] = m * glm::vec4(c, 1.0f);
            }
            const motor::ClippedPolygon polygon = motor::clip_triangle(clip, projection);
            for (int k = 0; k < polygon.count; ++k) {
                const motor::ClipVertex& v = polygon.corners[k];
                const bool original =
                    v.bary == glm::vec3(1, 0, 0) || v.bary == glm::vec3(0, 1, 0) || v.bary == glm::vec3(0, 0, 1);
                if (original) continue;
                ++cut_corners;
                ASSERT_TRUE(v.clip.z == -v.clip.w || v.clip.z == v.clip.w)
                    << (huge ? "huge " : "") << "triangle " << n << ", corner " << k << " (made by a cut, weights "
                    << v.bary.x << ", " << v.bary.y << ", " << v.bary.z << "): z = " << v.clip.z << ", w = " << v.clip.w
                    << ", so z + w = " << v.clip.z + v.clip.w << " and z - w = " << v.clip.z - v.clip.w
                    << "; a cut corner must be put exactly on its plane (z = -w on the near plane, z = w on the far one)";
            }
        }
    }
    EXPECT_GT(cut_corners, 1000) << "the random triangles should cross the planes often";
}
