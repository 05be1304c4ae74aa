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

void expect_exactly(const glm::mat4& m, const Printed& p) {
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) EXPECT_EQ(m[col][row], static_cast<float>(p.r[row][col]));
        EXPECT_EQ(m[3][row], static_cast<float>(p.t[row]));
        EXPECT_EQ(m[row][3], 0.0f);
    }
    EXPECT_EQ(m[3][3], 1.0f);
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
            for (int col = 0; col < 3; ++col) EXPECT_EQ(m[col][row], static_cast<float>(axes[row][col]));
            EXPECT_NEAR(m[3][row], glm::dot(axes[row], o_w), 1e-6);
            EXPECT_EQ(m[row][3], 0.0f);
        }
        EXPECT_EQ(m[3][3], 1.0f);
        // The eye goes to the camera origin; one step along an axis goes to that unit axis.
        const glm::vec4 at_eye = m * glm::vec4(f.origin, 1.0f);
        EXPECT_NEAR(glm::length(glm::vec3(at_eye)), 0.0f, 1e-5f);
        const glm::vec4 ahead = m * glm::vec4(f.origin - f.back, 1.0f);
        EXPECT_NEAR(ahead.z, -1.0f, 1e-5f);
        EXPECT_NEAR(ahead.x, 0.0f, 1e-5f);
        EXPECT_NEAR(ahead.y, 0.0f, 1e-5f);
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
            << "eye " << eye.x << "," << eye.y << "," << eye.z << " target " << target.x << ","
            << target.y << "," << target.z;
        ASSERT_LE(max_abs_difference(motor::look_at(eye, target, up), theirs), 1e-6f);
    }
}

TEST(Frames, LookAtFramesAreOrthonormalAndRightHanded) {
    motor::test::points(5);
    RandomViews views;
    for (int n = 0; n < 1000; ++n) {
        glm::vec3 eye, target, up;
        views.next(eye, target, up);
        const CameraFrame f = motor::look_at_frame(eye, target, up);
        EXPECT_LE(motor::orthonormality_error(f), 1e-6f);
        EXPECT_NEAR(glm::dot(glm::cross(f.right, f.up), f.back), 1.0f, 1e-6f);  // x × y = z
        // The eye looks at the target, and the up vector given is tilted, never flipped.
        EXPECT_NEAR(glm::dot(-f.back, glm::normalize(target - eye)), 1.0f, 1e-6f);
        EXPECT_GT(glm::dot(f.up, up), 0.0f);
        EXPECT_NEAR(glm::dot(f.right, up), 0.0f, 1e-5f * glm::length(up));
    }
}

TEST(Frames, OrthonormalityErrorMeasuresTheDeviation) {
    motor::test::points(3);
    EXPECT_EQ(motor::orthonormality_error(CameraFrame{}), 0.0f);
    // The printed camera 2: rows (0.86, 0, 0.5) and (−0.5, 0, 0.86) have squared length
    // 0.86² + 0.5² = 0.9896, so the frame is off by 1 − 0.9896 = 0.0104.
    const CameraFrame printed = motor::frame_of(motor::report_camera(2, Camera2Reading::as_printed));
    EXPECT_NEAR(motor::orthonormality_error(printed), 1.0 - (0.86 * 0.86 + 0.5 * 0.5), 1e-6);
    for (int which = 1; which <= 3; ++which)
        EXPECT_LE(motor::orthonormality_error(motor::frame_of(motor::report_camera(which))), 1e-6f)
            << "camera " << which;
}

TEST(Frames, FrameOfInvertsWorldToCamera) {
    motor::test::points(6);
    RandomViews views;
    for (int n = 0; n < 1000; ++n) {
        glm::vec3 eye, target, up;
        views.next(eye, target, up);
        const CameraFrame f = motor::look_at_frame(eye, target, up);
        const CameraFrame g = motor::frame_of(motor::world_to_camera(f));
        EXPECT_LE(glm::length(g.right - f.right), 1e-6f);
        EXPECT_LE(glm::length(g.up - f.up), 1e-6f);
        EXPECT_LE(glm::length(g.back - f.back), 1e-6f);
        EXPECT_LE(glm::length(g.origin - f.origin), 1e-5f);
    }
    for (int which = 1; which <= 3; ++which) {
        const glm::mat4 m = motor::report_camera(which);
        EXPECT_LE(max_abs_difference(motor::world_to_camera(motor::frame_of(m)), m), 1e-6f)
            << "camera " << which;
    }
}

TEST(ReportCameras, CamerasOneAndThreeAreExactlyAsPrinted) {
    motor::test::points(4);
    expect_exactly(motor::report_camera(1), camera1_printed);
    expect_exactly(motor::report_camera(3), camera3_printed);
    // The reading of camera 2 changes nothing for the other two.
    expect_exactly(motor::report_camera(1, Camera2Reading::as_printed), camera1_printed);
    expect_exactly(motor::report_camera(3, Camera2Reading::as_printed), camera3_printed);
}

TEST(ReportCameras, CameraTwoAsPrintedIsDigitForDigit) {
    motor::test::points(2);
    expect_exactly(motor::report_camera(2, Camera2Reading::as_printed), camera2_printed);
}

TEST(ReportCameras, CameraTwoIntendedIsThirtyDegreesAboutYWithHalfAUnit) {
    motor::test::points(5);
    const glm::mat4 m = motor::report_camera(2);
    // The rotation is R_y(30°) (glm's right-handed rotation), to float precision ...
    const glm::mat4 r = glm::rotate(glm::mat4(1.0f), glm::radians(30.0f), glm::vec3(0, 1, 0));
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) EXPECT_NEAR(m[col][row], r[col][row], 1e-6f);
    // ... whose entries, cut to the report's two decimals, are the printed ones: 0.86 is
    // cos 30° = 0.8660 truncated (rounded it would be 0.87).
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) {
            const double printed = camera2_printed.r[row][col];
            EXPECT_EQ(std::trunc(static_cast<double>(m[col][row]) * 100.0) / 100.0, printed)
                << "row " << row << " col " << col;
        }
    EXPECT_NE(std::round(std::cos(glm::radians(30.0)) * 100.0) / 100.0, 0.86);
    // The translation is (0, 0.5, −2): "0,5" with a decimal comma.
    EXPECT_EQ(m[3][0], 0.0f);
    EXPECT_EQ(m[3][1], 0.5f);
    EXPECT_EQ(m[3][2], -2.0f);
    EXPECT_EQ(m[3][3], 1.0f);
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
    for (const Case& c : cases) {
        const glm::dvec3 eye = printed_eye(c.p), direction = printed_direction(c.p);
        EXPECT_LE(glm::length(eye - c.eye), 1e-12);
        EXPECT_LE(glm::length(direction - c.direction), 1e-12);
        EXPECT_LE(glm::length(glm::dvec3(motor::eye_position(c.m)) - eye), 1e-6);
        EXPECT_LE(glm::length(glm::dvec3(motor::view_direction(c.m)) - direction), 1e-6);
        EXPECT_LE(glm::length(glm::dvec3(motor::frame_of(c.m).origin) - eye), 1e-6);
    }
    // As printed, camera 2's eye is (−1.0105, −5, 1.7381): the true inverse of a block that
    // is not a rotation. The transpose (frame_of) is off by about 0.01.
    const glm::mat4 printed = motor::report_camera(2, Camera2Reading::as_printed);
    const glm::dvec3 eye = printed_eye(camera2_printed);
    // By hand: 0.86x + 0.5z = 0 and −0.5x + 0.86z = 2 give x = −1/0.9896, z = 1.72/0.9896.
    EXPECT_NEAR(eye.x, -1.0 / 0.9896, 1e-12);
    EXPECT_EQ(eye.y, -5.0);
    EXPECT_NEAR(eye.z, 1.72 / 0.9896, 1e-12);
    EXPECT_LE(glm::length(glm::dvec3(motor::eye_position(printed)) - eye), 1e-5);
    EXPECT_LE(glm::length(glm::dvec3(motor::view_direction(printed)) - printed_direction(camera2_printed)), 1e-6);
    // The transpose gives (−1, −5, 1.72): off by (1/0.9896 − 1, 0, 1.72/0.9896 − 1.72).
    EXPECT_NEAR(glm::length(glm::dvec3(motor::frame_of(printed).origin) - eye),
                std::hypot(1.0 / 0.9896 - 1.0, 1.72 / 0.9896 - 1.72), 1e-6);
}

TEST(ReportCameras, LookAtRebuildsTheThreeCameras) {
    motor::test::points(6);
    const glm::vec3 y(0, 1, 0);
    EXPECT_LE(max_abs_difference(motor::look_at({0, 0, 2}, {0, 0, 0}, y), motor::report_camera(1)), 1e-6f);
    EXPECT_LE(max_abs_difference(motor::look_at({0, 0, -2}, {0, 0, 0}, y), motor::report_camera(3)), 1e-6f);
    // Camera 2 looks horizontally at the y axis at its own height, y = −0.5: aimed at the
    // origin from above, but passing half a unit below it.
    const glm::vec3 eye(-1.0f, -0.5f, std::sqrt(3.0f));
    EXPECT_LE(max_abs_difference(motor::look_at(eye, {0, -0.5f, 0}, y), motor::report_camera(2)), 1e-6f);
    const glm::vec4 origin = motor::report_camera(2) * glm::vec4(0, 0, 0, 1);
    EXPECT_FLOAT_EQ(origin.y, 0.5f);  // the world origin is half a unit above the view axis
    EXPECT_NEAR(glm::degrees(std::atan2(origin.y, -origin.z)), 14.036, 1e-3);
}

TEST(ClassicMistakes, EachMovesTheBunnyOutOfView) {
    motor::test::points(3);
    const CameraFrame f = motor::frame_of(motor::report_camera(3));
    const glm::vec4 origin(0, 0, 0, 1);
    // Right: the world origin is 2 units in front of camera 3 (camera z = −2).
    EXPECT_FLOAT_EQ((motor::world_to_camera(f) * origin).z, -2.0f);
    // The translation not rotated, [M_cᵀ | o_w]: camera 3's o_w = (0, 0, 2) is used as it
    // is, and the bunny lands 2 units behind the eye.
    glm::mat4 unrotated = motor::world_to_camera(f);
    unrotated[3] = glm::vec4(-f.origin, 1.0f);
    EXPECT_FLOAT_EQ((unrotated * origin).z, 2.0f);
    // The eye taken for o_w, [M_cᵀ | M_cᵀ·e]: camera 1 would put the bunny behind itself.
    const CameraFrame one = motor::frame_of(motor::report_camera(1));
    glm::mat4 wrong_sign = motor::world_to_camera(one);
    wrong_sign[3] = glm::vec4(one.origin, 1.0f);  // M_cᵀ = I
    EXPECT_FLOAT_EQ((wrong_sign * origin).z, 2.0f);
    // M_c where M_cᵀ belongs (camera→world rotation): camera 2 turns the wrong way, and
    // the bunny leaves its 60° field of view.
    glm::mat4 untransposed = motor::report_camera(2);
    const CameraFrame two = motor::frame_of(untransposed);
    const glm::vec3 axes[3] = {two.right, two.up, two.back};
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) untransposed[col][row] = axes[col][row];
    untransposed[3] = glm::vec4(glm::mat3(untransposed) * -two.origin, 1.0f);
    const glm::vec4 seen = untransposed * origin;
    EXPECT_GT(std::abs(seen.x) / -seen.z, std::tan(glm::radians(30.0f)));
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
    EXPECT_GT(seen, 1839 * 9 / 10);
    EXPECT_LT(seen, 1839);
    EXPECT_EQ(vertices_in_view(motor::report_camera(2, Camera2Reading::as_printed)), 0);
    EXPECT_EQ(vertices_in_view(motor::report_camera(1)), 1839);
    EXPECT_EQ(vertices_in_view(motor::report_camera(3)), 1839);
}

TEST(BadInput, UnknownCameraAndDegenerateLookAtThrow) {
    motor::test::points(3);
    EXPECT_THROW(motor::report_camera(0), motor::Error);
    EXPECT_THROW(motor::report_camera(4), motor::Error);
    const glm::vec3 y(0, 1, 0);
    EXPECT_THROW(motor::look_at_frame({1, 2, 3}, {1, 2, 3}, y), motor::Error);       // eye = target
    EXPECT_THROW(motor::look_at_frame({0, 5, 0}, {0, 0, 0}, y), motor::Error);       // up ∥ view
    EXPECT_THROW(motor::look_at_frame({0, 0, 2}, {0, 0, 0}, {0, 0, 0}), motor::Error);  // no up
    EXPECT_THROW(motor::look_at_frame({NAN, 0, 2}, {0, 0, 0}, y), motor::Error);
    EXPECT_NO_THROW(motor::look_at_frame({0, 5, 0.01f}, {0, 0, 0}, y));  // steep but fine
}

TEST(ReportScene, HoldsTheReportsNumbers) {
    motor::test::points(2);
    const motor::ReportScene s = motor::report_scene();
    EXPECT_EQ(s.width, 400);
    EXPECT_EQ(s.height, 400);
    EXPECT_EQ(s.aspect(), 1.0f);
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_EQ(s.lights[0].name, "white");
    EXPECT_EQ(s.lights[0].color, glm::vec3(1, 1, 1));
    EXPECT_EQ(s.lights[0].position, glm::vec3(2, 2, 2));
    EXPECT_EQ(s.lights[1].name, "blue");
    EXPECT_EQ(s.lights[1].color, glm::vec3(0, 0, 1));
    EXPECT_EQ(s.lights[1].position, glm::vec3(-2, 0, 1));
    EXPECT_EQ(s.ambient, glm::vec3(1, 1, 1));
    EXPECT_EQ(s.camera_count, 3);
    EXPECT_TRUE(std::filesystem::exists(motor::test::asset(std::string(s.mesh))));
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
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err, "");
    for (const char* name : {"camera 1", "camera 2", "camera 2 as printed", "camera 3"})
        EXPECT_NE(run.out.find(name), std::string::npos) << name;
    // Camera 2 (intended) row 1 carries the 0.5; as printed it carries the 5.
    EXPECT_NE(run.out.find("0.8660"), std::string::npos);
    EXPECT_NE(run.out.find("0.8600"), std::string::npos);
    EXPECT_NE(run.out.find("(-1.0000, -0.5000, 1.7321)"), std::string::npos);  // camera 2's eye
    EXPECT_NE(run.out.find("(-1.0105, -5.0000, 1.7381)"), std::string::npos);  // as printed
    const std::filesystem::path svg = dir / "fig3_scene_layout.svg";
    ASSERT_TRUE(std::filesystem::exists(svg));
    const std::string text = slurp(svg);
    EXPECT_EQ(text.rfind("<svg", 0), 0u);
    EXPECT_NE(text.find("</svg>"), std::string::npos);
    EXPECT_NE(text.find("white light (2, 2, 2)"), std::string::npos);
    EXPECT_NE(text.find("blue light (-2, 0, 1)"), std::string::npos);
    EXPECT_NE(text.find("camera 1 (0.00, 0.00, 2.00)"), std::string::npos);
    EXPECT_NE(text.find("camera 3 (0.00, 0.00, -2.00)"), std::string::npos);
}

TEST(Program, RefusesBadOptions) {
    motor::test::points(2);
    const motor::test::ProgramRun unknown = motor::test::run_chapter("--no-such-option 1");
    EXPECT_EQ(unknown.exit_code, 1);
    EXPECT_EQ(unknown.err.rfind("chapter-02: error: ", 0), 0u) << unknown.err;
    const motor::test::ProgramRun missing = motor::test::run_chapter(
        "--out '" + motor::test::output_dir().string() + "' --mesh /no/such/mesh.obj");
    EXPECT_EQ(missing.exit_code, 1);
    EXPECT_NE(missing.err.find("chapter-02: error: "), std::string::npos);
}
