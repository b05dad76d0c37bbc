// Left and right Jacobians of SO(3) and their inverses, thesis (2.9)-(2.11).
#include "so3_series.hpp"
#include "tf/math/so3.hpp"

namespace tf::math {

Mat3 so3_left_jacobian(const Vec3& phi_rad) {
  // (2.10) with a a^T = I + a^ a^ and phi^ = theta a^:
  //   J_l = I + (1 - cos theta)/theta^2 phi^ + (theta - sin theta)/theta^3 phi^2.
  // Near 0 this reduces to the Remark's I + phi^/2 (the series keep higher orders).
  const double theta = phi_rad.norm();
  const Mat3 Phi = hat(phi_rad);
  return Mat3::Identity() + detail::one_minus_cos_over_theta2(theta) * Phi +
         detail::theta_minus_sin_over_theta3(theta) * (Phi * Phi);
}

Mat3 so3_left_jacobian_inverse(const Vec3& phi_rad) {
  // (2.11) rewritten the same way:
  //   J_l^-1 = I - phi^/2 + (1 - (theta/2) cot(theta/2))/theta^2 phi^2.
  const double theta = phi_rad.norm();
  const Mat3 Phi = hat(phi_rad);
  return Mat3::Identity() - 0.5 * Phi +
         detail::inverse_jacobian_coefficient(theta) * (Phi * Phi);
}

Mat3 so3_right_jacobian(const Vec3& phi_rad) { return so3_left_jacobian(-phi_rad); }

Mat3 so3_right_jacobian_inverse(const Vec3& phi_rad) {
  return so3_left_jacobian_inverse(-phi_rad);
}

}  // namespace tf::math
