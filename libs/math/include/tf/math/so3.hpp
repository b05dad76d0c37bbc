#pragma once
// SO(3) tools used by the plant, the controllers and the learner.
//
// Conventions (docs/conventions.md): rotation matrices map body (FRD) vectors into
// the NED frame, R_ned_from_body. Rotation vectors phi are in radians. Equation
// numbers refer to the thesis (Ch. 2): exp (2.5) Rodrigues, log (2.6)-(2.8),
// left Jacobian (2.9)-(2.10) and its inverse (2.11).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tf::math {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Skew-symmetric matrix with hat(a) * b == a.cross(b).
Mat3 hat(const Vec3& a);
/// Inverse of hat: the vector of the skew-symmetric part of M (no check that M is skew).
Vec3 vee(const Mat3& M);

/// exp: so(3) -> SO(3) (Rodrigues, Taylor series near 0).
Mat3 so3_exp(const Vec3& phi_rad);
/// log: SO(3) -> so(3), |result| in [0, pi]; robust near 0 and near pi.
Vec3 so3_log(const Mat3& R);

/// Left Jacobian J_l(phi): d/dt exp(phi) = hat(J_l(phi) phi') exp(phi).
Mat3 so3_left_jacobian(const Vec3& phi_rad);
/// Inverse of the left Jacobian (singular at |phi| = 2 pi k, k != 0).
Mat3 so3_left_jacobian_inverse(const Vec3& phi_rad);
/// Right Jacobian J_r(phi) = J_l(-phi).
Mat3 so3_right_jacobian(const Vec3& phi_rad);
Mat3 so3_right_jacobian_inverse(const Vec3& phi_rad);

/// Nearest rotation (polar decomposition); used to remove integration drift.
Mat3 project_to_so3(const Mat3& M);

/// ZYX ("3-2-1") Euler angles [roll phi, pitch theta, yaw psi] in radians:
/// R = Rz(psi) Ry(theta) Rx(phi).
Vec3 euler_zyx_from_rotation(const Mat3& R_ned_from_body);
Mat3 rotation_from_euler_zyx(const Vec3& roll_pitch_yaw_rad);

/// Hamilton quaternions (w, x, y, z); the result of quaternion_from_rotation has w >= 0.
Eigen::Quaterniond quaternion_from_rotation(const Mat3& R);
/// Normalises q before converting.
Mat3 rotation_from_quaternion(const Eigen::Quaterniond& q);

/// Geodesic angle between two rotations, |log(R_a^T R_b)| in radians.
double rotation_angle_between(const Mat3& R_a, const Mat3& R_b);

}  // namespace tf::math
