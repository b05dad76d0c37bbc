// Conversions between rotation matrices, ZYX Euler angles and Hamilton quaternions.
#include <cmath>

#include "tf/math/so3.hpp"

namespace tf::math {

Vec3 euler_zyx_from_rotation(const Mat3& R_ned_from_body) {
  const Mat3& R = R_ned_from_body;
  // R = Rz(psi) Ry(theta) Rx(phi):
  //   R(2,0) = -sin(theta), R(2,1) = cos(theta) sin(phi), R(2,2) = cos(theta) cos(phi),
  //   hypot(R(0,0), R(1,0)) = cos(theta).
  // atan2 for the pitch keeps full precision near +-pi/2 where asin does not.
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cos_pitch);
  // Near gimbal lock the roll from R(2,1), R(2,2) (both ~cos(theta)) carries a large
  // relative error, but only the combination yaw -+ roll matters there. Taking the
  // yaw from Rz(psi) = R (Ry(theta) Rx(phi))^T rather than from R(1,0), R(0,0) lets
  // the yaw absorb the roll error, so rotation_from_euler_zyx(result) reproduces R to
  // rounding error for every R. At lock (cos(theta) below 1e-15, i.e. at the rounding
  // level of the entries) roll is set to 0 and the whole in-plane rotation goes into
  // yaw; that choice changes the reconstructed R by at most cos(theta) |roll| < 4e-15.
  constexpr double kGimbalLockCos = 1e-15;
  const double roll = cos_pitch < kGimbalLockCos ? 0.0 : std::atan2(R(2, 1), R(2, 2));
  const Mat3 Rz = R * rotation_from_euler_zyx(Vec3(roll, pitch, 0.0)).transpose();
  return Vec3(roll, pitch, std::atan2(Rz(1, 0), Rz(0, 0)));
}

Mat3 rotation_from_euler_zyx(const Vec3& roll_pitch_yaw_rad) {
  const double cr = std::cos(roll_pitch_yaw_rad.x());
  const double sr = std::sin(roll_pitch_yaw_rad.x());
  const double cp = std::cos(roll_pitch_yaw_rad.y());
  const double sp = std::sin(roll_pitch_yaw_rad.y());
  const double cy = std::cos(roll_pitch_yaw_rad.z());
  const double sy = std::sin(roll_pitch_yaw_rad.z());
  Mat3 R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
       sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
       -sp, cp * sr, cp * cr;
  return R;
}

Eigen::Quaterniond quaternion_from_rotation(const Mat3& R) {
  // Eigen uses Shepperd's method (largest-pivot branch), stable for all rotations.
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) {
    q.coeffs() = -q.coeffs();
  }
  return q;
}

Mat3 rotation_from_quaternion(const Eigen::Quaterniond& q) {
  return q.normalized().toRotationMatrix();
}

}  // namespace tf::math
