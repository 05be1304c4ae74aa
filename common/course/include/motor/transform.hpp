#pragma once
/// \file transform.hpp
/// \brief The model matrix of report section 6.1: Euler rotations about x, y and z, then a
/// translation. (Normals go through shading.hpp's normal_matrix() of the whole model→camera
/// matrix.)
///
/// Conventions. Angles are in degrees. Each rotation is right-handed: a positive angle turns
/// counter-clockwise as seen from the positive end of its axis looking at the origin (so
/// +90° about z takes +x to +y). The Euler rotation of angles (x, y, z) is R = Rx·Ry·Rz on
/// column vectors: read about the object's own axes, it turns by x about its x axis, then by
/// y about its (turned) y axis, then by z about its z axis; read about the fixed world axes,
/// the same matrix turns by z first, then y, then x. It is glm::eulerAngleXYZ's order, so
/// [25, −35, 0] is chapter 07's cube: tilted 25° towards the eye after turning −35°.
/// The model matrix is M = T · Ry(turn) · R: the Euler rotation, then the report's
/// "R" key turn about the vertical world axis through the object's origin, then the
/// translation.

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace motor {

/// Rotation by `degrees` about the x axis (y towards z).
glm::mat4 rotation_x(float degrees);
/// Rotation by `degrees` about the y axis (z towards x).
glm::mat4 rotation_y(float degrees);
/// Rotation by `degrees` about the z axis (x towards y).
glm::mat4 rotation_z(float degrees);

/// Euler rotation R = Rx(x)·Ry(y)·Rz(z); angles in degrees.
glm::mat4 euler_rotation(const glm::vec3& degrees);

/// Object → world: M = T(translation) · Ry(turn_y_degrees) · Rx·Ry·Rz(rotation_degrees).
glm::mat4 model_matrix(const glm::vec3& rotation_degrees, const glm::vec3& translation,
                       float turn_y_degrees = 0.0f);

}  // namespace motor
