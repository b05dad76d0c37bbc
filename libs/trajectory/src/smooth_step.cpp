// C^4 smooth step, see smooth_step.hpp.
#include "tf/trajectory/smooth_step.hpp"

namespace tf::trajectory {

std::array<double, 5> smooth_step_c4(double s) {
  if (s <= 0.0) {
    return {0.0, 0.0, 0.0, 0.0, 0.0};
  }
  if (s >= 1.0) {
    return {1.0, 0.0, 0.0, 0.0, 0.0};
  }
  // sigma = s^5 (126 - 420 s + 540 s^2 - 315 s^3 + 70 s^4); its derivative is
  // 630 s^4 (1 - s)^4, which makes the vanishing derivatives at both ends explicit.
  const double s2 = s * s;
  const double s3 = s2 * s;
  const double s4 = s3 * s;
  const double s5 = s4 * s;
  const double u = 1.0 - s;
  const double u2 = u * u;
  const double u3 = u2 * u;
  const double u4 = u3 * u;
  const double sigma = s5 * (126.0 + s * (-420.0 + s * (540.0 + s * (-315.0 + 70.0 * s))));
  const double d1 = 630.0 * s4 * u4;
  // d/ds [s^4 u^4] = 4 s^3 u^3 (u - s)
  const double d2 = 630.0 * 4.0 * s3 * u3 * (1.0 - 2.0 * s);
  // d/ds [s^3 u^3 (1 - 2s)] = 3 s^2 u^2 (u - s)(1 - 2 s) - 2 s^3 u^3
  //                        = s^2 u^2 (3 (1 - 2s)^2 - 2 s u)
  const double d3 = 2520.0 * s2 * u2 * (3.0 * (1.0 - 2.0 * s) * (1.0 - 2.0 * s) - 2.0 * s * u);
  // g(s) = s^2 u^2 h(s), h = 3 (1 - 2s)^2 - 2 s u = 14 s^2 - 14 s + 3,
  // g' = 2 s u (u - s) h + s^2 u^2 (28 s - 14)
  const double h = 14.0 * s2 - 14.0 * s + 3.0;
  const double d4 = 2520.0 * (2.0 * s * u * (1.0 - 2.0 * s) * h + s2 * u2 * (28.0 * s - 14.0));
  return {sigma, d1, d2, d3, d4};
}

std::array<double, 5> smooth_step_c4_in_time(double t_s, double t0_s, double duration_s) {
  std::array<double, 5> d = smooth_step_c4((t_s - t0_s) / duration_s);
  const double inv_T = 1.0 / duration_s;
  double scale = 1.0;
  for (double& v : d) {
    v *= scale;
    scale *= inv_T;
  }
  return d;
}

}  // namespace tf::trajectory
