#include "motor/camera.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <glm/trigonometric.hpp>

#include "motor/error.hpp"
#include "motor/report.hpp"

namespace motor {

// [eq1]
glm::mat4 world_to_camera(const CameraFrame& frame) {
    // BEGIN SOLUTION chapter-02
    // glm stores columns: m[column][row]. Row i of the rotation block is the camera's
    // axis i, so M_cᵀ·p expresses p in the camera's axes.
    const glm::vec3 axes[3] = {frame.right, frame.up, frame.back};
    const glm::vec3 o_w = -frame.origin;
    glm::mat4 m(1.0f);
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) m[col][row] = axes[row][col];
        m[3][row] = glm::dot(axes[row], o_w);
    }
    return m;
    // END SOLUTION
}
// [eq1]

namespace {
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

CameraFrame look_at_frame(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
    if (!finite(eye) || !finite(target) || !finite(up))
        throw Error("", "look_at: eye, target and up must be finite");
    const glm::vec3 view = eye - target;
    if (!(glm::length(view) > 0.0f)) throw Error("", "look_at: eye and target are the same point");
    if (!(glm::length(up) > 0.0f)) throw Error("", "look_at: the up vector is zero");
    // Normalised first, so "parallel" means the same whatever the vectors' lengths.
    const glm::vec3 side = glm::cross(glm::normalize(up), glm::normalize(view));
    if (!(glm::length(side) > 1e-6f))
        throw Error("", "look_at: the up vector is parallel to the view direction");
    // [look_at]
    CameraFrame frame;
    // BEGIN SOLUTION chapter-02
    frame.back = glm::normalize(view);
    frame.right = glm::normalize(glm::cross(up, frame.back));
    frame.up = glm::cross(frame.back, frame.right);
    frame.origin = eye;
    // END SOLUTION
    // [look_at]
    return frame;
}

glm::mat4 look_at(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up) {
    return world_to_camera(look_at_frame(eye, target, up));
}

CameraFrame frame_of(const glm::mat4& m) {
    // BEGIN SOLUTION chapter-02
    CameraFrame frame;
    glm::vec3* axes[3] = {&frame.right, &frame.up, &frame.back};
    glm::vec3 t(m[3][0], m[3][1], m[3][2]);
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) (*axes[row])[col] = m[col][row];
    // t = M_cᵀ·(−origin), and M_c is orthonormal, so origin = −M_c·t.
    frame.origin = -(frame.right * t.x + frame.up * t.y + frame.back * t.z);
    return frame;
    // END SOLUTION
}

// [eye_position]
glm::vec3 eye_position(const glm::mat4& m) {
    // BEGIN SOLUTION chapter-02
    const glm::mat3 r_inverse = glm::inverse(glm::mat3(m));
    return -(r_inverse * glm::vec3(m[3]));
    // END SOLUTION
}

glm::vec3 view_direction(const glm::mat4& m) {
    // BEGIN SOLUTION chapter-02
    return glm::normalize(glm::inverse(glm::mat3(m)) * glm::vec3(0, 0, -1));
    // END SOLUTION
}
// [eye_position]

float orthonormality_error(const CameraFrame& frame) {
    // BEGIN SOLUTION chapter-02
    const glm::vec3 axes[3] = {frame.right, frame.up, frame.back};
    float worst = 0.0f;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            worst = std::max(worst, std::abs(glm::dot(axes[i], axes[j]) - (i == j ? 1.0f : 0.0f)));
    return worst;
    // END SOLUTION
}

namespace {
/// A world→camera matrix from its three printed rows [r | t].
glm::mat4 from_rows(const std::array<glm::vec3, 3>& rows, const glm::vec3& t) {
    glm::mat4 m(1.0f);
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) m[col][row] = rows[row][col];
        m[3][row] = t[row];
    }
    return m;
}
}  // namespace

// [report_cameras]
glm::mat4 report_camera(int which, Camera2Reading reading) {
    // The printed numbers live in report.hpp, with the rest of the report's scene.
    const ReportScene scene = report_scene();
    if (which < 1 || which > static_cast<int>(scene.cameras.size()))
        throw Error("", "the report has cameras 1, 2 and 3, not camera " + std::to_string(which));
    const ReportCamera& printed = scene.cameras[static_cast<std::size_t>(which - 1)];
    if (which != 2 || reading == Camera2Reading::as_printed) return from_rows(printed.rows, printed.translation);
    const float c = std::cos(glm::radians(scene.camera2_degrees)), s = std::sin(glm::radians(scene.camera2_degrees));
    return from_rows({glm::vec3(c, 0, s), glm::vec3(0, 1, 0), glm::vec3(-s, 0, c)}, scene.camera2_translation);
}
// [report_cameras]

}  // namespace motor
