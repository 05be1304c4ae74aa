// Chapter 02's classic mistakes, one named test each. Each test holds eq. (1) to a
// hand-computed answer (in double, from the frame's axes). The mistakes themselves are
// tests/mutants/chapter-02.toml: `make mutants` makes each in the solution and checks that
// these tests fail.

#include <cmath>
#include <sstream>
#include <string>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "motor/camera.hpp"
#include "test_support.hpp"

namespace {

using motor::CameraFrame;

/// A turned camera away from the origin: 30° about y, then 20° about its own x, eye at
/// (1, 2, 3). Not symmetric, not on an axis: every mistake below changes its matrix.
CameraFrame turned_frame() {
    const double a = glm::radians(30.0), b = glm::radians(20.0);
    const glm::dvec3 right(std::cos(a), 0, -std::sin(a));
    const glm::dvec3 back0(std::sin(a), 0, std::cos(a));
    const glm::dvec3 up = std::cos(b) * glm::dvec3(0, 1, 0) + std::sin(b) * back0;
    const glm::dvec3 back = glm::cross(right, up);
    CameraFrame f;
    f.right = glm::vec3(right);
    f.up = glm::vec3(up);
    f.back = glm::vec3(back);
    f.origin = glm::vec3(1, 2, 3);
    return f;
}

/// p in the camera's axes, in double: ((p − e)·right, (p − e)·up, (p − e)·back).
glm::dvec3 in_camera(const CameraFrame& f, const glm::dvec3& p) {
    const glm::dvec3 d = p - glm::dvec3(f.origin);
    return {glm::dot(d, glm::dvec3(f.right)), glm::dot(d, glm::dvec3(f.up)), glm::dot(d, glm::dvec3(f.back))};
}

/// The matrix maps a few world points where the frame says.
::testing::AssertionResult maps_like_the_frame(const glm::mat4& m, const CameraFrame& f) {
    const glm::dvec3 points[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-2, 0.5, 4}};
    for (const glm::dvec3& p : points) {
        const glm::dvec3 want = in_camera(f, p);
        const glm::vec4 got = m * glm::vec4(glm::vec3(p), 1.0f);
        if (glm::length(glm::dvec3(got) - want) > 1e-5 || got.w != 1.0f) {
            return ::testing::AssertionFailure()
                   << "world point (" << p.x << ", " << p.y << ", " << p.z << "): camera point ("
                   << got.x << ", " << got.y << ", " << got.z << ", w " << got.w << "), expected ("
                   << want.x << ", " << want.y << ", " << want.z << ", w 1)";
        }
    }
    return ::testing::AssertionSuccess();
}

}  // namespace

// Eq. (1) puts the camera's axes in the ROWS of the rotation block (M_cᵀ). Writing them
// into GLM's columns (m[i] = axis i) gives M_c, the camera→world rotation, and the camera
// turns the opposite way.
TEST(ClassicMistakes, CameraMatrixTransposed) {
    motor::test::points(7);
    const CameraFrame f = turned_frame();
    const glm::mat4 m = motor::world_to_camera(f);
    const glm::vec3 axes[3] = {f.right, f.up, f.back};
    const char* names[3] = {"right", "up", "back"};
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col)
            EXPECT_NEAR(m[col][row], axes[row][col], 1e-6f)
                << "row " << row << " of the rotation block must be the camera's " << names[row]
                << " axis; m[" << col << "][" << row << "] (GLM is m[column][row]) holds " << m[col][row]
                << ", the axis says " << axes[row][col] << (std::abs(m[col][row] - axes[col][row]) < 1e-6f
                                                                 ? ": the axes went into the columns" : "");
    EXPECT_TRUE(maps_like_the_frame(m, f));
    // Camera 2's frame, as frame_of() reads it from the printed matrix, maps the same way.
    const CameraFrame two = motor::frame_of(motor::report_camera(2));
    EXPECT_TRUE(maps_like_the_frame(motor::world_to_camera(two), two));
}

// The translation column is M_cᵀ·(−e), the eye's position rotated into the camera's axes,
// not −e itself. A camera that is not turned (camera 1) hides the mistake; this one is turned.
TEST(ClassicMistakes, TranslationNotRotated) {
    motor::test::points(7);
    const CameraFrame f = turned_frame();
    const glm::mat4 m = motor::world_to_camera(f);
    const glm::vec3 axes[3] = {f.right, f.up, f.back};
    for (int row = 0; row < 3; ++row) {
        const float want = -glm::dot(axes[row], f.origin);
        EXPECT_NEAR(m[3][row], want, 1e-5f)
            << "translation row " << row << ": expected -(axis " << row << " . eye) = " << want << ", got "
            << m[3][row] << (std::abs(m[3][row] + f.origin[row]) < 1e-5f ? " = -eye[" + std::to_string(row) +
                                                                             "]: the eye was not rotated" : "");
    }
    EXPECT_TRUE(maps_like_the_frame(m, f));
}

// The eye's position with the wrong sign, M_cᵀ·e instead of M_cᵀ·(−e): the world moves
// away from the camera by twice the distance, behind it.
TEST(ClassicMistakes, EyeTakenWithTheWrongSign) {
    motor::test::points(4);
    const CameraFrame f = turned_frame();
    const glm::mat4 m = motor::world_to_camera(f);
    EXPECT_TRUE(maps_like_the_frame(m, f));
    // The eye itself must land on the camera's origin.
    const glm::vec4 eye = m * glm::vec4(f.origin, 1.0f);
    EXPECT_LT(glm::length(glm::vec3(eye)), 1e-5f) << "the eye lands at (" << eye.x << ", " << eye.y << ", " << eye.z << ")";
}

// GLM indexes m[column][row]: the translation written as m[row][3] lands in the bottom
// row, where it makes w depend on the position (a "perspective" that is not one).
TEST(ClassicMistakes, TranslationInTheBottomRow) {
    motor::test::points(4);
    const CameraFrame f = turned_frame();
    const glm::mat4 m = motor::world_to_camera(f);
    EXPECT_TRUE(maps_like_the_frame(m, f));
    for (int row = 0; row < 3; ++row) EXPECT_EQ(m[row][3], 0.0f) << "bottom row, column " << row;
    EXPECT_EQ(m[3][3], 1.0f) << "row 4, column 4 is " << m[3][3] << ", expected 1: the bottom row is (0, 0, 0, 1)";
}

// right = up × back, not back × up: the other order gives a left-handed frame, a mirror
// image of the world (determinant −1), with x flipped on the screen.
TEST(ClassicMistakes, LookAtFrameLeftHanded) {
    motor::test::points(4);
    const glm::vec3 eye(1, 2, 3), target(0, 0.5f, 0), up(0, 1, 0);
    const CameraFrame f = motor::look_at_frame(eye, target, up);
    const double det = glm::dot(glm::dvec3(glm::cross(f.right, f.up)), glm::dvec3(f.back));
    EXPECT_NEAR(det, 1.0, 1e-6) << "right × up must be back (right-handed)";
    // The eye looks at the target: the target is straight ahead, on the camera's −z axis.
    const glm::vec4 t = motor::world_to_camera(f) * glm::vec4(target, 1.0f);
    const std::string ahead = "the target (0, 0.5, 0) lands at " + motor::test::fixed(glm::vec3(t), 5) +
                              " in camera space, expected on the -z axis (x = y = 0): back points from the target "
                              "to the eye";
    EXPECT_NEAR(t.x, 0.0f, 1e-5f) << ahead;
    EXPECT_NEAR(t.y, 0.0f, 1e-5f) << ahead;
    EXPECT_LT(t.z, 0.0f) << "the target is behind the camera";
    // And the camera is not upside down: its up axis leans the way of the up it was given.
    // (right = back × up flips right, and then up = back × right flips up: still a
    // right-handed frame, but rolled half a turn.)
    EXPECT_GT(glm::dot(f.up, up), 0.0f) << "the camera's up axis (" << f.up.x << ", " << f.up.y << ", " << f.up.z
                                        << ") points away from the given up (0, 1, 0): right must be up x back";
    EXPECT_GT(f.right.x, 0.0f) << "seen from (1, 2, 3) looking at the origin, the camera's right axis points towards +x";
}
