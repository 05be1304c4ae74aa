// Chapter 02: eq. (1), look-at, frames, and the report's three cameras.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include "motor/camera.hpp"
#include "motor/error.hpp"
#include "motor/mesh.hpp"
#include "motor/obj.hpp"
#include "motor/report.hpp"
#include "test_support.hpp"

namespace {

using motor::Camera2Reading;
using motor::CameraFrame;

/// Random look-at inputs from a fixed seed: eye and target in a box, up anywhere.
struct RandomViews {
    std::mt19937 rng{20220421};
    std::uniform_real_distribution<float> coord{-4.0f, 4.0f};
    glm::vec3 point() { return {coord(rng), coord(rng), coord(rng)}; }
    /// An (eye, target, up) triple that is far from degenerate.
    void next(glm::vec3& eye, glm::vec3& target, glm::vec3& up) {
        for (;;) {
            eye = point();
            target = point();
            up = point();
            const glm::vec3 view = eye - target;
            if (glm::length(view) < 0.5f || glm::length(up) < 0.5f) continue;
            if (glm::length(glm::cross(glm::normalize(view), glm::normalize(up))) < 0.1f) continue;
            return;
        }
    }
};

float max_abs_difference(const glm::mat4& a, const glm::mat4& b) {
    float worst = 0.0f;
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) worst = std::max(worst, std::abs(a[col][row] - b[col][row]));
    return worst;
}

/// The 3×4 top of a world→camera matrix, as printed in the report (rows).
struct Printed {
    double r[3][3];
    double t[3];
};

/// "eye (1.00, 2.00, 3.00), target (...), up (...)": a look-at case for a message.
std::string view_text(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
    return "eye " + motor::test::fixed(eye, 3) + ", target " + motor::test::fixed(target, 3) + ", up " +
           motor::test::fixed(up, 3);
}

/// Holds `m`, the matrix of `camera`, to the report's printed rows, entry by entry.
void expect_exactly(const glm::mat4& m, const Printed& p, const std::string& camera) {
    const auto entry = [&](int row, int col, float expected) {
        return camera + ": row " + std::to_string(row + 1) + ", column " + std::to_string(col + 1) + " is " +
               motor::test::number_text(m[col][row]) + ", the report prints " + motor::test::number_text(expected);
    };
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col)
            EXPECT_EQ(m[col][row], static_cast<float>(p.r[row][col]))
                << entry(row, col, static_cast<float>(p.r[row][col])) << " (the rotation block)";
        EXPECT_EQ(m[3][row], static_cast<float>(p.t[row]))
            << entry(row, 3, static_cast<float>(p.t[row])) << " (the translation column)";
        EXPECT_EQ(m[row][3], 0.0f) << entry(3, row, 0.0f) << ": the last row of eq. (1) is (0, 0, 0, 1)";
    }
    EXPECT_EQ(m[3][3], 1.0f) << entry(3, 3, 1.0f) << ": the last row of eq. (1) is (0, 0, 0, 1)";
}

/// Solves A·x = b for a 3×3 system in double precision by Gaussian elimination with
/// partial pivoting: an evaluation independent of glm and of camera.cpp.
glm::dvec3 solve(double a[3][3], glm::dvec3 b) {
    for (int k = 0; k < 3; ++k) {
        int pivot = k;
        for (int i = k + 1; i < 3; ++i)
            if (std::abs(a[i][k]) > std::abs(a[pivot][k])) pivot = i;
        std::swap(a[k], a[pivot]);
        std::swap(b[k], b[pivot]);
        for (int i = k + 1; i < 3; ++i) {
            const double f = a[i][k] / a[k][k];
            for (int j = k; j < 3; ++j) a[i][j] -= f * a[k][j];
            b[i] -= f * b[k];
        }
    }
    glm::dvec3 x;
    for (int k = 2; k >= 0; --k) {
        double s = b[k];
        for (int j = k + 1; j < 3; ++j) s -= a[k][j] * x[j];
        x[k] = s / a[k][k];
    }
    return x;
}

/// The eye of a printed camera, R·e + t = 0, solved in double.
glm::dvec3 printed_eye(const Printed& p) {
    double a[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = p.r[i][j];
    return solve(a, {-p.t[0], -p.t[1], -p.t[2]});
}

/// The world direction the printed camera looks along, R·d = (0, 0, −1), solved in double.
glm::dvec3 printed_direction(const Printed& p) {
    double a[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a[i][j] = p.r[i][j];
    return glm::normalize(solve(a, {0, 0, -1}));
}

// The report's section 3, digit for digit (its decimal commas as points).
const Printed camera1_printed{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {0, 0, -2}};
const Printed camera2_printed{{{0.86, 0, 0.5}, {0, 1, 0}, {-0.5, 0, 0.86}}, {0, 5, -2}};
const Printed camera3_printed{{{-1, 0, 0}, {0, 1, 0}, {0, 0, -1}}, {0, 0, -2}};

}  // namespace

TEST(Equation1, IsTheBlockMatrixOfTheFrame) {
    motor::test::points(8);
    // Eq. (1) built a second way: the 3×3 block is M_cᵀ (rows are the axes) and the last
    // column is M_cᵀ·o_w with o_w = −origin, computed here in double.
    RandomViews views;
    for (int n = 0; n < 200; ++n) {
        glm::vec3 eye, target, up;
        views.next(eye, target, up);
        const CameraFrame f = motor::look_at_frame(eye, target, up);
        const glm::mat4 m = motor::world_to_camera(f);
        const glm::dvec3 axes[3] = {f.right, f.up, f.back};
        const glm::dvec3 o_w = -glm::dvec3(f.origin);
        for (int row = 0; row < 3; ++row) {
            static const char* const axis_names[3] = {"right", "up", "back"};
            for (int col = 0; col < 3; ++col)
                EXPECT_EQ(m[col][row], static_cast<float>(axes[row][col]))
                    << view_text(eye, target, up) << ": row " << row + 1 << ", column " << col + 1 << " is "
                    << m[col][row] << ", expected " << axes[row][col] << ", the " << axis_names[row]
                    << " axis's component: the rows of the 3 x 3 block are the camera's axes (M_c transposed)";
            EXPECT_NEAR(m[3][row], glm::dot(axes[row], o_w), 1e-6)
                << view_text(eye, target, up) << ": row " << row + 1 << " of the translation column is " << m[3][row]
                << ", expected " << glm::dot(axes[row], o_w) << " = " << axis_names[row]
                << " . (-origin): the last column is M_c transposed times -origin";
            EXPECT_EQ(m[row][3], 0.0f) << view_text(eye, target, up) << ": row 4, column " << row + 1 << " is "
                                       << m[row][3] << ", expected 0: the last row of eq. (1) is (0, 0, 0, 1)";
        }
        EXPECT_EQ(m[3][3], 1.0f) << view_text(eye, target, up) << ": row 4, column 4 is " << m[3][3]
                                 << ", expected 1";
        // The eye goes to the camera origin; one step along an axis goes to that unit axis.
        const glm::vec4 at_eye = m * glm::vec4(f.origin, 1.0f);
        EXPECT_NEAR(glm::length(glm::vec3(at_eye)), 0.0f, 1e-5f)
            << view_text(eye, target, up) << ": the eye goes to " << motor::test::fixed(glm::vec3(at_eye), 5)
            << " in camera space, expected the origin (0, 0, 0)";
        const glm::vec4 ahead = m * glm::vec4(f.origin - f.back, 1.0f);
        const std::string one_ahead = view_text(eye, target, up) + ": one unit ahead of the eye goes to " +
                                      motor::test::fixed(glm::vec3(ahead), 5) + ", expected (0, 0, -1)";
        EXPECT_NEAR(ahead.z, -1.0f, 1e-5f) << one_ahead << ": the camera looks down its -z axis";
        EXPECT_NEAR(ahead.x, 0.0f, 1e-5f) << one_ahead;
        EXPECT_NEAR(ahead.y, 0.0f, 1e-5f) << one_ahead;
    }
}

TEST(Equation1, EqualsGlmLookAtForRandomFrames) {
    motor::test::points(10);
    RandomViews views;
    for (int n = 0; n < 2000; ++n) {
        glm::vec3 eye, target, up;
        views.next(eye, target, up);
        const glm::mat4 ours = motor::world_to_camera(motor::look_at_frame(eye, target, up));
        const glm::mat4 theirs = glm::lookAt(eye, target, up);
        ASSERT_LE(max_abs_difference(ours, theirs), 1e-6f)
            << view_text(eye, target, up) << ": world_to_camera(look_at_frame(...)) differs from glm::lookAt by up to "
            << max_abs_difference(ours, theirs) << " in an entry, expected within 1e-6:\n  ours   " << ours
            << "\n  glm's  " << theirs;
        ASSERT_LE(max_abs_difference(motor::look_at(eye, target, up), theirs), 1e-6f)
            << view_text(eye, target, up) << ": look_at() differs from glm::lookAt by up to "
            << max_abs_difference(motor::look_at(eye, target, up), theirs)
            << ", expected within 1e-6 (world_to_camera(look_at_frame()) agrees): look_at() is those two composed";
    }
}

TEST(Frames, LookAtFramesAreOrthonormalAndRightHanded) {
    motor::test::points(5);
    RandomViews views;
    for (int n = 0; n < 1000; ++n) {
        glm::vec3 eye, target, up;
        views.next(eye, target, up);
        const CameraFrame f = motor::look_at_frame(eye, target, up);
        const std::string frame = view_text(eye, target, up) + ": right " + motor::test::fixed(f.right, 4) +
                                  ", up " + motor::test::fixed(f.up, 4) + ", back " + motor::test::fixed(f.back, 4);
        EXPECT_LE(motor::orthonormality_error(f), 1e-6f)
            << frame << ": off orthonormal by " << motor::orthonormality_error(f)
            << ", expected within 1e-6: normalise each axis after the cross products";
        EXPECT_NEAR(glm::dot(glm::cross(f.right, f.up), f.back), 1.0f, 1e-6f)  // x × y = z
            << frame << ": (right x up) . back is " << glm::dot(glm::cross(f.right, f.up), f.back)
            << ", expected 1 (a right-handed frame; -1 is a mirrored one: is right = up x back?)";
        // The eye looks at the target, and the up vector given is tilted, never flipped.
        EXPECT_NEAR(glm::dot(-f.back, glm::normalize(target - eye)), 1.0f, 1e-6f)
            << frame << ": -back . (target - eye) normalised is " << glm::dot(-f.back, glm::normalize(target - eye))
            << ", expected 1: back points from the target to the eye";
        EXPECT_GT(glm::dot(f.up, up), 0.0f) << frame << ": the frame's up . the given up is " << glm::dot(f.up, up)
                                            << ", expected > 0: up is tilted towards the given one, never flipped";
        EXPECT_NEAR(glm::dot(f.right, up), 0.0f, 1e-5f * glm::length(up))
            << frame << ": right . the given up is " << glm::dot(f.right, up)
            << ", expected 0: right is perpendicular to both up and back";
    }
}

TEST(Frames, OrthonormalityErrorMeasuresTheDeviation) {
    motor::test::points(3);
    EXPECT_EQ(motor::orthonormality_error(CameraFrame{}), 0.0f)
        << "the world's own frame (the identity) is off orthonormal by "
        << motor::orthonormality_error(CameraFrame{}) << ", expected exactly 0";
    // The printed camera 2: rows (0.86, 0, 0.5) and (−0.5, 0, 0.86) have squared length
    // 0.86² + 0.5² = 0.9896, so the frame is off by 1 − 0.9896 = 0.0104.
    const CameraFrame printed = motor::frame_of(motor::report_camera(2, Camera2Reading::as_printed));
    EXPECT_NEAR(motor::orthonormality_error(printed), 1.0 - (0.86 * 0.86 + 0.5 * 0.5), 1e-6)
        << "camera 2 as printed is off orthonormal by " << motor::orthonormality_error(printed)
        << ", expected 1 - (0.86^2 + 0.5^2) = 0.0104 (the largest deviation of a dot product from 0 or 1)";
    for (int which = 1; which <= 3; ++which)
        EXPECT_LE(motor::orthonormality_error(motor::frame_of(motor::report_camera(which))), 1e-6f)
            << "report camera " << which << " is off orthonormal by "
            << motor::orthonormality_error(motor::frame_of(motor::report_camera(which))) << ", expected within 1e-6";
}

TEST(Frames, FrameOfInvertsWorldToCamera) {
    motor::test::points(6);
    RandomViews views;
    for (int n = 0; n < 1000; ++n) {
        glm::vec3 eye, target, up;
        views.next(eye, target, up);
        const CameraFrame f = motor::look_at_frame(eye, target, up);
        const CameraFrame g = motor::frame_of(motor::world_to_camera(f));
        const auto back_again = [&](const char* what, const glm::vec3& got, const glm::vec3& want) {
            return view_text(eye, target, up) + ": frame_of(world_to_camera(frame)) gives " + what + " " +
                   motor::test::fixed(got, 5) + ", the frame has " + motor::test::fixed(want, 5);
        };
        EXPECT_LE(glm::length(g.right - f.right), 1e-6f) << back_again("right", g.right, f.right)
                                                         << ": right is row 1 of the block";
        EXPECT_LE(glm::length(g.up - f.up), 1e-6f) << back_again("up", g.up, f.up) << ": up is row 2 of the block";
        EXPECT_LE(glm::length(g.back - f.back), 1e-6f) << back_again("back", g.back, f.back)
                                                       << ": back is row 3 of the block";
        EXPECT_LE(glm::length(g.origin - f.origin), 1e-5f)
            << back_again("origin", g.origin, f.origin) << ": the origin is -(block transposed) times the last column";
    }
    for (int which = 1; which <= 3; ++which) {
        const glm::mat4 m = motor::report_camera(which);
        EXPECT_LE(max_abs_difference(motor::world_to_camera(motor::frame_of(m)), m), 1e-6f)
            << "report camera " << which << ": world_to_camera(frame_of(m)) differs from m by up to "
            << max_abs_difference(motor::world_to_camera(motor::frame_of(m)), m) << ", expected within 1e-6";
    }
}

TEST(ReportCameras, CamerasOneAndThreeAreExactlyAsPrinted) {
    motor::test::points(4);
    expect_exactly(motor::report_camera(1), camera1_printed, "report camera 1");
    expect_exactly(motor::report_camera(3), camera3_printed, "report camera 3");
    // The reading of camera 2 changes nothing for the other two.
    expect_exactly(motor::report_camera(1, Camera2Reading::as_printed), camera1_printed,
                   "report camera 1 (camera 2 read as printed)");
    expect_exactly(motor::report_camera(3, Camera2Reading::as_printed), camera3_printed,
                   "report camera 3 (camera 2 read as printed)");
}

TEST(ReportCameras, CameraTwoAsPrintedIsDigitForDigit) {
    motor::test::points(2);
    expect_exactly(motor::report_camera(2, Camera2Reading::as_printed), camera2_printed,
                   "report camera 2 as printed");
}

TEST(ReportCameras, CameraTwoIntendedIsThirtyDegreesAboutYWithHalfAUnit) {
    motor::test::points(5);
    const glm::mat4 m = motor::report_camera(2);
    // The rotation is R_y(30°) (glm's right-handed rotation), to float precision ...
    const glm::mat4 r = glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(0, 1, 0));
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row)
            EXPECT_NEAR(m[col][row], r[col][row], 1e-6f)
                << "camera 2: row " << row + 1 << ", column " << col + 1 << " is " << m[col][row] << ", R_y(30 degrees) has "
                << r[col][row] << " (cos 30 = 0.8660, sin 30 = 0.5): the intended reading is the exact rotation";
    // ... whose entries, cut to the report's two decimals, are the printed ones: 0.86 is
    // cos 30° = 0.8660 truncated (rounded it would be 0.87).
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) {
            const double printed = camera2_printed.r[row][col];
            EXPECT_EQ(std::trunc(static_cast<double>(m[col][row]) * 100.0) / 100.0, printed)
                << "camera 2: row " << row + 1 << ", column " << col + 1 << " is " << m[col][row]
                << ", which cut to two decimals is not the printed " << printed;
        }
    EXPECT_NE(std::round(std::cos(glm::radians(30.0)) * 100.0) / 100.0, 0.86)
        << "cos 30 degrees rounded to two decimals should be 0.87, not the printed 0.86 (which is it truncated)";
    // The translation is (0, 0.5, −2): "0,5" with a decimal comma.
    const std::string translation = "camera 2's translation column is " +
                                    motor::test::fixed(glm::vec4(m[3]), 3) +
                                    ", expected (0, 0.5, -2, 1): the report's \"0,5\" is a decimal comma";
    EXPECT_EQ(m[3][0], 0.0f) << translation;
    EXPECT_EQ(m[3][1], 0.5f) << translation;
    EXPECT_EQ(m[3][2], -2.0f) << translation;
    EXPECT_EQ(m[3][3], 1.0f) << translation;
}

TEST(ReportCameras, EyesAndViewDirectionsMatchAnIndependentSolve) {
    motor::test::points(7);
    // Each eye solves R·e + t = 0 and each view direction R·d = (0, 0, −1), in double, from
    // the printed digits; then the analytic values where the reading is exact.
    const double root3 = std::sqrt(3.0);
    const Printed camera2_intended{{{root3 / 2, 0, 0.5}, {0, 1, 0}, {-0.5, 0, root3 / 2}}, {0, 0.5, -2}};
    struct Case {
        glm::mat4 m;
        Printed p;
        glm::dvec3 eye, direction;  // analytic
    };
    const Case cases[] = {
        {motor::report_camera(1), camera1_printed, {0, 0, 2}, {0, 0, -1}},
        {motor::report_camera(2), camera2_intended, {-1, -0.5, root3}, {0.5, 0, -root3 / 2}},
        {motor::report_camera(3), camera3_printed, {0, 0, -2}, {0, 0, 1}},
    };
    for (int which = 1; which <= 3; ++which) {
        const Case& c = cases[which - 1];
        const glm::dvec3 eye = printed_eye(c.p), direction = printed_direction(c.p);
        const std::string camera = "report camera " + std::to_string(which) + ": ";
        EXPECT_LE(glm::length(eye - c.eye), 1e-12)
            << camera << "the test's solve of R e + t = 0 gives " << motor::test::fixed(eye, 6) << ", by hand "
            << motor::test::fixed(c.eye, 6);
        EXPECT_LE(glm::length(direction - c.direction), 1e-12)
            << camera << "the test's solve of R d = (0, 0, -1) gives " << motor::test::fixed(direction, 6)
            << ", by hand " << motor::test::fixed(c.direction, 6);
        EXPECT_LE(glm::length(glm::dvec3(motor::eye_position(c.m)) - eye), 1e-6)
            << camera << "eye_position() is " << motor::test::fixed(motor::eye_position(c.m), 5) << ", expected "
            << motor::test::fixed(eye, 5) << " (R e + t = 0)";
        EXPECT_LE(glm::length(glm::dvec3(motor::view_direction(c.m)) - direction), 1e-6)
            << camera << "view_direction() is " << motor::test::fixed(motor::view_direction(c.m), 5) << ", expected "
            << motor::test::fixed(direction, 5) << " (the world direction R maps to (0, 0, -1))";
        EXPECT_LE(glm::length(glm::dvec3(motor::frame_of(c.m).origin) - eye), 1e-6)
            << camera << "frame_of().origin is " << motor::test::fixed(motor::frame_of(c.m).origin, 5)
            << ", expected the eye " << motor::test::fixed(eye, 5);
    }
    // As printed, camera 2's eye is (−1.0105, −5, 1.7381): the true inverse of a block that
    // is not a rotation. The transpose (frame_of) is off by about 0.01.
    const glm::mat4 printed = motor::report_camera(2, Camera2Reading::as_printed);
    const glm::dvec3 eye = printed_eye(camera2_printed);
    // By hand: 0.86x + 0.5z = 0 and −0.5x + 0.86z = 2 give x = −1/0.9896, z = 1.72/0.9896.
    const std::string solved = "the test's solve of camera 2 as printed gives the eye " +
                               motor::test::fixed(eye, 6) + ", by hand (-1.010509, -5, 1.738076)";
    EXPECT_NEAR(eye.x, -1.0 / 0.9896, 1e-12) << solved;
    EXPECT_EQ(eye.y, -5.0) << solved;
    EXPECT_NEAR(eye.z, 1.72 / 0.9896, 1e-12) << solved;
    EXPECT_LE(glm::length(glm::dvec3(motor::eye_position(printed)) - eye), 1e-5)
        << "camera 2 as printed: eye_position() is " << motor::test::fixed(motor::eye_position(printed), 5)
        << ", expected " << motor::test::fixed(eye, 5)
        << ": the printed block is not a rotation, so the eye needs its true inverse, not its transpose";
    EXPECT_LE(glm::length(glm::dvec3(motor::view_direction(printed)) - printed_direction(camera2_printed)), 1e-6)
        << "camera 2 as printed: view_direction() is " << motor::test::fixed(motor::view_direction(printed), 5)
        << ", expected " << motor::test::fixed(printed_direction(camera2_printed), 5)
        << " (the direction the printed block maps to (0, 0, -1), normalised)";
    // The transpose gives (−1, −5, 1.72): off by (1/0.9896 − 1, 0, 1.72/0.9896 − 1.72).
    EXPECT_NEAR(glm::length(glm::dvec3(motor::frame_of(printed).origin) - eye),
                std::hypot(1.0 / 0.9896 - 1.0, 1.72 / 0.9896 - 1.72), 1e-6)
        << "camera 2 as printed: frame_of().origin is " << motor::test::fixed(motor::frame_of(printed).origin, 5)
        << ", expected (-1, -5, 1.72): frame_of() reads the block as a rotation and uses its transpose";
}

TEST(ReportCameras, LookAtRebuildsTheThreeCameras) {
    motor::test::points(6);
    const glm::vec3 y(0, 1, 0);
    EXPECT_LE(max_abs_difference(motor::look_at({0, 0, 2}, {0, 0, 0}, y), motor::report_camera(1)), 1e-6f)
        << "look_at(eye (0, 0, 2), target origin, up y) is " << motor::look_at({0, 0, 2}, {0, 0, 0}, y)
        << ", report camera 1 " << motor::report_camera(1);
    EXPECT_LE(max_abs_difference(motor::look_at({0, 0, -2}, {0, 0, 0}, y), motor::report_camera(3)), 1e-6f)
        << "look_at(eye (0, 0, -2), target origin, up y) is " << motor::look_at({0, 0, -2}, {0, 0, 0}, y)
        << ", report camera 3 " << motor::report_camera(3);
    // Camera 2 looks horizontally at the y axis at its own height, y = −0.5: aimed at the
    // origin from above, but passing half a unit below it.
    const glm::vec3 eye(-1.0f, -0.5f, std::sqrt(3.0f));
    EXPECT_LE(max_abs_difference(motor::look_at(eye, {0, -0.5f, 0}, y), motor::report_camera(2)), 1e-6f)
        << "look_at(eye (-1, -0.5, 1.732), target (0, -0.5, 0), up y) is " << motor::look_at(eye, {0, -0.5f, 0}, y)
        << ", report camera 2 " << motor::report_camera(2);
    const glm::vec4 origin = motor::report_camera(2) * glm::vec4(0, 0, 0, 1);
    EXPECT_FLOAT_EQ(origin.y, 0.5f)  // the world origin is half a unit above the view axis
        << "camera 2 puts the world origin at " << motor::test::fixed(glm::vec3(origin), 4)
        << ", expected y = 0.5: half a unit above its view axis";
    EXPECT_NEAR(glm::degrees(std::atan2(origin.y, -origin.z)), 14.036, 1e-3)
        << "camera 2 sees the world origin " << glm::degrees(std::atan2(origin.y, -origin.z))
        << " degrees above its view axis, expected atan(0.5 / 2) = 14.036";
}

TEST(ClassicMistakes, EachMovesTheBunnyOutOfView) {
    motor::test::points(3);
    const CameraFrame f = motor::frame_of(motor::report_camera(3));
    const glm::vec4 origin(0, 0, 0, 1);
    // Right: the world origin is 2 units in front of camera 3 (camera z = −2).
    EXPECT_FLOAT_EQ((motor::world_to_camera(f) * origin).z, -2.0f)
        << "camera 3 puts the world origin at camera z = " << (motor::world_to_camera(f) * origin).z
        << ", expected -2 (2 units in front of the eye)";
    // The translation not rotated, [M_cᵀ | o_w]: camera 3's o_w = (0, 0, 2) is used as it
    // is, and the bunny lands 2 units behind the eye.
    glm::mat4 unrotated = motor::world_to_camera(f);
    unrotated[3] = glm::vec4(-f.origin, 1.0f);
    EXPECT_FLOAT_EQ((unrotated * origin).z, 2.0f)
        << "with the translation not rotated, camera 3 should put the origin 2 units behind the eye (z = 2), it "
           "gives z = "
        << (unrotated * origin).z;
    // The eye taken for o_w, [M_cᵀ | M_cᵀ·e]: camera 1 would put the bunny behind itself.
    const CameraFrame one = motor::frame_of(motor::report_camera(1));
    glm::mat4 wrong_sign = motor::world_to_camera(one);
    wrong_sign[3] = glm::vec4(one.origin, 1.0f);  // M_cᵀ = I
    EXPECT_FLOAT_EQ((wrong_sign * origin).z, 2.0f)
        << "with the eye taken for o_w, camera 1 should put the origin behind itself (z = 2), it gives z = "
        << (wrong_sign * origin).z;
    // M_c where M_cᵀ belongs (camera→world rotation): camera 2 turns the wrong way, and
    // the bunny leaves its 60° field of view.
    glm::mat4 untransposed = motor::report_camera(2);
    const CameraFrame two = motor::frame_of(untransposed);
    const glm::vec3 axes[3] = {two.right, two.up, two.back};
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) untransposed[col][row] = axes[col][row];
    untransposed[3] = glm::vec4(glm::mat3(untransposed) * -two.origin, 1.0f);
    const glm::vec4 seen = untransposed * origin;
    EXPECT_GT(std::abs(seen.x) / -seen.z, std::tan(glm::radians(30.0f)))
        << "with M_c where its transpose belongs, camera 2 should turn the wrong way and lose the origin from its "
           "60 degree view (|x| / -z > tan 30 = 0.577); it gives "
        << std::abs(seen.x) / -seen.z;
}

namespace {
/// How many vertices of the normalised bunny a camera sees inside its 60° square field of
/// view, tested by angle in camera space (no projection code involved).
int vertices_in_view(const glm::mat4& camera) {
    motor::Mesh bunny = motor::load_obj(motor::test::asset("meshes/bunny.obj"));
    motor::normalize_to_unit_radius(bunny, 1.0f);
    const motor::ReportScene scene = motor::report_scene();
    const double t = std::tan(glm::radians(scene.fovy_degrees / 2.0));
    int seen = 0;
    for (const glm::vec3& p : bunny.positions) {
        const glm::dvec4 c = glm::dmat4(camera) * glm::dvec4(glm::dvec3(p), 1.0);
        if (-c.z > scene.near && std::abs(c.x) <= -c.z * t && std::abs(c.y) <= -c.z * t) ++seen;
    }
    return seen;
}
}  // namespace

TEST(ReportCameras, OnlyTheIntendedCameraTwoSeesTheBunny) {
    motor::test::points(4);
    // The reading decides the picture: with translation (0, 0.5, −2) camera 2 sees more
    // than nine vertices in ten (the bunny sits 14° above its view axis, so the top of the
    // ears leaves the frame); with (0, 5, −2) as printed, it sees none.
    const int seen = vertices_in_view(motor::report_camera(2));
    EXPECT_GT(seen, 1839 * 9 / 10) << "camera 2 sees " << seen
                                   << " of the bunny's 1839 vertices, expected over 1655 (nine in ten)";
    EXPECT_LT(seen, 1839) << "camera 2 sees all " << seen
                          << " of the bunny's vertices, expected the top of the ears out of its frame";
    const int as_printed = vertices_in_view(motor::report_camera(2, Camera2Reading::as_printed));
    EXPECT_EQ(as_printed, 0) << "camera 2 as printed, translation (0, 5, -2), sees " << as_printed
                             << " of the bunny's vertices, expected none";
    EXPECT_EQ(vertices_in_view(motor::report_camera(1)), 1839)
        << "camera 1 sees " << vertices_in_view(motor::report_camera(1)) << " of the bunny's 1839 vertices, expected all";
    EXPECT_EQ(vertices_in_view(motor::report_camera(3)), 1839)
        << "camera 3 sees " << vertices_in_view(motor::report_camera(3)) << " of the bunny's 1839 vertices, expected all";
}

TEST(BadInput, UnknownCameraAndDegenerateLookAtThrow) {
    motor::test::points(3);
    EXPECT_THROW(motor::report_camera(0), motor::Error) << "report_camera(0): the report has cameras 1 to 3 only";
    EXPECT_THROW(motor::report_camera(4), motor::Error) << "report_camera(4): the report has cameras 1 to 3 only";
    const glm::vec3 y(0, 1, 0);
    EXPECT_THROW(motor::look_at_frame({1, 2, 3}, {1, 2, 3}, y), motor::Error)  // eye = target
        << "look_at_frame with the eye on the target (1, 2, 3) has no view direction and must throw motor::Error";
    EXPECT_THROW(motor::look_at_frame({0, 5, 0}, {0, 0, 0}, y), motor::Error)  // up ∥ view
        << "look_at_frame looking straight down with up = y (up parallel to the view) has no right axis and must "
           "throw motor::Error";
    EXPECT_THROW(motor::look_at_frame({0, 0, 2}, {0, 0, 0}, {0, 0, 0}), motor::Error)  // no up
        << "look_at_frame with up = (0, 0, 0) must throw motor::Error";
    EXPECT_THROW(motor::look_at_frame({NAN, 0, 2}, {0, 0, 0}, y), motor::Error)
        << "look_at_frame with a NaN in the eye must throw motor::Error";
    EXPECT_NO_THROW(motor::look_at_frame({0, 5, 0.01f}, {0, 0, 0}, y))  // steep but fine
        << "look_at_frame from (0, 5, 0.01), steep but not degenerate, must not throw";
}

TEST(ReportScene, HoldsTheReportsNumbers) {
    motor::test::points(2);
    const motor::ReportScene s = motor::report_scene();
    const char* report = ", as the report's section 3 gives it";
    EXPECT_EQ(s.width, 400) << "report_scene().width is " << s.width << ", expected 400" << report;
    EXPECT_EQ(s.height, 400) << "report_scene().height is " << s.height << ", expected 400" << report;
    EXPECT_EQ(s.aspect(), 1.0f) << "report_scene().aspect() is " << s.aspect() << ", expected 400 / 400 = 1";
    ASSERT_EQ(s.lights.size(), 2u) << "report_scene() has " << s.lights.size() << " lights, expected 2" << report;
    EXPECT_EQ(s.lights[0].name, "white") << "light 0 is called " << s.lights[0].name << ", expected white";
    EXPECT_EQ(s.lights[0].color, glm::vec3(1, 1, 1)) << "the white light's colour is " << s.lights[0].color
                                                     << ", expected (1, 1, 1)";
    EXPECT_EQ(s.lights[0].position, glm::vec3(2, 2, 2)) << "the white light is at " << s.lights[0].position
                                                        << ", expected (2, 2, 2)" << report;
    EXPECT_EQ(s.lights[1].name, "blue") << "light 1 is called " << s.lights[1].name << ", expected blue";
    EXPECT_EQ(s.lights[1].color, glm::vec3(0, 0, 1)) << "the blue light's colour is " << s.lights[1].color
                                                     << ", expected (0, 0, 1)";
    EXPECT_EQ(s.lights[1].position, glm::vec3(-2, 0, 1)) << "the blue light is at " << s.lights[1].position
                                                         << ", expected (-2, 0, 1)" << report;
    EXPECT_EQ(s.ambient, glm::vec3(1, 1, 1)) << "the ambient light is " << s.ambient << ", expected (1, 1, 1)";
    EXPECT_EQ(s.camera_count, 3) << "report_scene() has " << s.camera_count << " cameras, expected 3";
    EXPECT_TRUE(std::filesystem::exists(motor::test::asset(std::string(s.mesh))))
        << "the report scene's mesh " << s.mesh << " is not in assets/";
}

namespace {
std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
}  // namespace

TEST(Program, PrintsTheMatricesAndWritesFigureThree) {
    motor::test::points(4);
    const std::filesystem::path dir = motor::test::output_dir();
    const motor::test::ProgramRun run = motor::test::run_chapter("--out '" + dir.string() + "'");
    ASSERT_EQ(run.exit_code, 0) << "chapter-02 exits with " << run.exit_code << ", expected 0: " << run.err;
    EXPECT_EQ(run.err, "") << "chapter-02 wrote to stderr on a good run: " << run.err;
    for (const char* name : {"camera 1", "camera 2", "camera 2 as printed", "camera 3"})
        EXPECT_NE(run.out.find(name), std::string::npos) << "chapter-02 prints no \"" << name << "\" in:\n" << run.out;
    // Camera 2 (intended) row 1 carries the 0.5; as printed it carries the 5.
    for (const char* shown : {"0.8660", "0.8600", "(-1.0000, -0.5000, 1.7321)", "(-1.0105, -5.0000, 1.7381)"})
        EXPECT_NE(run.out.find(shown), std::string::npos)
            << "chapter-02 prints no " << shown
            << " (camera 2's cos 30 = 0.8660, as printed 0.8600; its eye, and the eye as printed)";
    const std::filesystem::path svg = dir / "fig3_scene_layout.svg";
    ASSERT_TRUE(std::filesystem::exists(svg)) << "chapter-02 did not write " << svg;
    const std::string text = slurp(svg);
    EXPECT_EQ(text.rfind("<svg", 0), 0u) << "fig3_scene_layout.svg does not start with <svg";
    EXPECT_NE(text.find("</svg>"), std::string::npos) << "fig3_scene_layout.svg has no closing </svg>";
    for (const char* label : {"white light (2, 2, 2)", "blue light (-2, 0, 1)", "camera 1 (0.00, 0.00, 2.00)",
                              "camera 3 (0.00, 0.00, -2.00)"})
        EXPECT_NE(text.find(label), std::string::npos) << "fig3_scene_layout.svg has no label \"" << label << "\"";
}

TEST(Program, RefusesBadOptions) {
    motor::test::points(2);
    const motor::test::ProgramRun unknown = motor::test::run_chapter("--no-such-option 1");
    EXPECT_EQ(unknown.exit_code, 1) << "chapter-02 --no-such-option 1 exits with " << unknown.exit_code
                                    << ", expected 1";
    EXPECT_EQ(unknown.err.rfind("chapter-02: error: ", 0), 0u)
        << "chapter-02 --no-such-option 1 should say \"chapter-02: error: ...\", it says: " << unknown.err;
    const motor::test::ProgramRun missing = motor::test::run_chapter(
        "--out '" + motor::test::output_dir().string() + "' --mesh /no/such/mesh.obj");
    EXPECT_EQ(missing.exit_code, 1) << "chapter-02 --mesh /no/such/mesh.obj exits with " << missing.exit_code
                                    << ", expected 1";
    EXPECT_NE(missing.err.find("chapter-02: error: "), std::string::npos)
        << "chapter-02 --mesh /no/such/mesh.obj should say \"chapter-02: error: ...\", it says: " << missing.err;
}
