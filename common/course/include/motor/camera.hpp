#pragma once
/// \file camera.hpp
/// \brief The world→camera matrix of report eq. (1), look-at, and the report's three cameras.

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace motor {

/// A camera's frame in world coordinates: three orthonormal axes and an origin.
/// The camera looks down its −back axis (OpenGL's convention: camera space has x right,
/// y up and the eye looking towards −z).
struct CameraFrame {
    glm::vec3 right{1, 0, 0};  ///< camera x axis, in world coordinates
    glm::vec3 up{0, 1, 0};     ///< camera y axis, in world coordinates
    glm::vec3 back{0, 0, 1};   ///< camera z axis; the camera looks along −back
    glm::vec3 origin{0, 0, 0}; ///< the eye, in world coordinates
};

/// Report eq. (1): [[M_cᵀ, M_cᵀ·o_w], [0ᵀ, 1]], where the columns of M_c are the frame's
/// axes and o_w = −origin is the world origin seen from the eye.
glm::mat4 world_to_camera(const CameraFrame& frame);

/// The frame of an eye at `eye` looking at `target`, with `up` (not parallel to the view
/// direction) telling which way is up. Throws motor::Error when eye = target, when `up`
/// is zero or parallel to the view direction, or when an input is not finite.
CameraFrame look_at_frame(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up);

/// world_to_camera(look_at_frame(eye, target, up)): the same matrix as glm::lookAt.
glm::mat4 look_at(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up);

/// The frame a world→camera matrix describes: the inverse of world_to_camera(). The upper
/// 3×3 block must be a rotation (its transpose is taken as its inverse).
CameraFrame frame_of(const glm::mat4& world_to_camera);

/// Where the eye is in the world: the point the matrix sends to the camera-space origin,
/// −R⁻¹·t, with the true inverse of the 3×3 block R (so it also holds for a block that is
/// not quite a rotation, such as the report's printed camera 2).
glm::vec3 eye_position(const glm::mat4& world_to_camera);

/// The unit world direction the camera looks along: the world vector the matrix sends to
/// camera-space −z, R⁻¹·(0, 0, −1), normalised.
glm::vec3 view_direction(const glm::mat4& world_to_camera);

/// Largest deviation from orthonormality of a frame's axes: max |aᵢ·aⱼ − δᵢⱼ|.
float orthonormality_error(const CameraFrame& frame);

/// How to read the report's printed camera 2 (see chapter 02's text).
enum class Camera2Reading {
    as_printed,  ///< translation (0, 5, −2) and rotation entries 0.86/0.5, exactly as printed
    intended,    ///< translation (0, 0.5, −2) ("0,5", a decimal comma) and exact cos 30°, sin 30°
};

/// The world→camera matrix of the report's camera 1, 2 or 3 (section 3), as Motor uses it.
/// Camera 2 follows `reading`; cameras 1 and 3 are exact as printed. Throws motor::Error
/// for any other camera number.
glm::mat4 report_camera(int which, Camera2Reading reading = Camera2Reading::intended);

}  // namespace motor
