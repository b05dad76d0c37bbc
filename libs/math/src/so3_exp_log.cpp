// Exponential and logarithm maps of SO(3), thesis (2.5)-(2.8).
#include <algorithm>
#include <cmath>

#include "so3_series.hpp"
#include "tf/math/so3.hpp"

namespace tf::math {

Mat3 so3_exp(const Vec3& phi_rad) {
  // Rodrigues (2.5) written in terms of phi^ instead of the unit axis a^, so that it
  // stays defined at phi = 0:  R = I + sinc(theta) phi^ + (1 - cos theta)/theta^2 phi^2.
  const double theta = phi_rad.norm();
  const Mat3 Phi = hat(phi_rad);
  return Mat3::Identity() + detail::sinc(theta) * Phi +
         detail::one_minus_cos_over_theta2(theta) * (Phi * Phi);
}

Vec3 so3_log(const Mat3& R) {
  // Write R = cos(theta) I + sin(theta) a^ + (1 - cos theta) a a^T. Then
  //   s := vee(R - R^T) / 2 = sin(theta) a        (skew part, 2.8)
  //   c := (tr R - 1) / 2   = cos(theta)          (2.7)
  // theta = atan2(|s|, c) is well conditioned over the whole range [0, pi], unlike
  // arccos(c) near 0 and pi. The axis from s alone loses all precision as theta -> pi
  // (|s| -> 0), so for obtuse angles we take it from the symmetric part instead:
  //   (R + R^T)/2 - c I = (1 - c) a a^T,
  // and use s only for the sign of a (the Remark after 2.8 on the sign ambiguity).
  const Vec3 s = vee(R);
  const double c = 0.5 * (R.trace() - 1.0);
  const double sin_theta = s.norm();
  const double theta = std::atan2(sin_theta, c);

  if (c > -0.5) {
    // theta < 2 pi / 3: sin(theta) > 0.86 theta / (2 pi / 3) stays well away from 0
    // (except at theta -> 0 where the series takes over).
    return detail::theta_over_sin(theta) * s;
  }

  const Mat3 B = 0.5 * (R + R.transpose()) - c * Mat3::Identity();  // (1 - c) a a^T
  // The column with the largest diagonal entry a_i^2 is the best conditioned one:
  // a_i^2 >= 1/3 there.
  Eigen::Index i = 0;
  B.diagonal().maxCoeff(&i);
  Vec3 axis = B.col(i);
  const double axis_norm = axis.norm();
  if (!(axis_norm > 0.0)) {
    return Vec3::Zero();  // only reachable for matrices far from SO(3)
  }
  axis /= axis_norm;
  if (axis.dot(s) < 0.0) {
    axis = -axis;
  }
  return theta * axis;
}

}  // namespace tf::math
