#include "motor/transform.hpp"

#include <cmath>

#include <glm/trigonometric.hpp>

#include "motor/error.hpp"

namespace motor {

namespace {
/// The cosine and sine of an angle in degrees.
struct CosSin {
    float c, s;
};

// [cos_sin_degrees]
/// cos and sin of an angle in degrees, exact at every multiple of 90°. radians(90°) and
/// radians(360°) are not exactly π/2 and 2π in float, so cos(radians(90°)) is −4.4e-8, not 0,
/// and sin(radians(360°)) is 1.7e-7: twelve presses of R would not quite come back. Degrees
/// are reduced first, exactly: fmod by 360, then the nearest quarter turn is taken out and
/// only the rest, within ±45°, goes through radians.
CosSin cos_sin(float degrees) {
    if (!std::isfinite(degrees)) return {std::nanf(""), std::nanf("")};  // NaN in, NaN out
    float d = std::fmod(degrees, 360.0f);                                // exact
    if (d < 0.0f) d += 360.0f;                                           // [0, 360]
    const int quarter = static_cast<int>(std::round(d / 90.0f));         // 0 … 4
    const float rest = d - 90.0f * static_cast<float>(quarter);          // exact, within ±45°
    const float c = std::cos(glm::radians(rest)), s = std::sin(glm::radians(rest));
    switch (quarter % 4) {
        case 1:
            return {-s, c};  // cos(90° + a) = −sin a, sin(90° + a) = cos a
        case 2:
            return {-c, -s};
        case 3:
            return {s, -c};
        default:
            return {c, s};
    }
}
// [cos_sin_degrees]

/// A rotation matrix written as its three rows (glm stores columns: m[column][row]).
glm::mat4 from_rows(const glm::vec3& r0, const glm::vec3& r1, const glm::vec3& r2) {
    glm::mat4 m(1.0f);
    const glm::vec3 rows[3] = {r0, r1, r2};
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) m[col][row] = rows[row][col];
    return m;
}
}  // namespace

glm::mat4 rotation_x(float degrees) {
    // BEGIN SOLUTION chapter-08
    const auto [c, s] = cos_sin(degrees);
    return from_rows({1, 0, 0}, {0, c, -s}, {0, s, c});
    // END SOLUTION
}

glm::mat4 rotation_y(float degrees) {
    // BEGIN SOLUTION chapter-08
    const auto [c, s] = cos_sin(degrees);
    return from_rows({c, 0, s}, {0, 1, 0}, {-s, 0, c});
    // END SOLUTION
}

glm::mat4 rotation_z(float degrees) {
    // BEGIN SOLUTION chapter-08
    const auto [c, s] = cos_sin(degrees);
    return from_rows({c, -s, 0}, {s, c, 0}, {0, 0, 1});
    // END SOLUTION
}

glm::mat4 euler_rotation(const glm::vec3& degrees) {
    // BEGIN SOLUTION chapter-08
    // The rightmost matrix acts first on a column vector: z, then y, then x about the world
    // axes, which is x, then y, then z about the object's own turning axes.
    return rotation_x(degrees.x) * rotation_y(degrees.y) * rotation_z(degrees.z);
    // END SOLUTION
}

glm::mat4 model_matrix(const glm::vec3& rotation_degrees, const glm::vec3& translation,
                       float turn_y_degrees) {
    // BEGIN SOLUTION chapter-08
    glm::mat4 m = rotation_y(turn_y_degrees) * euler_rotation(rotation_degrees);
    m[3] = glm::vec4(translation, 1.0f);  // T·X for an X with no translation sets column 3
    return m;
    // END SOLUTION
}

}  // namespace motor
