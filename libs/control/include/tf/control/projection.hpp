#pragma once
// Gamma-projection operator (Lavretsky & Wise [18]) used to keep adaptive estimates in a
// bounded convex set (thesis Prop. 4.4.1 for m_bar, Prop. 4.5.2 for the columns of
// J_bar).
//
// Convex function (thesis form, generalised with a centre c):
//   h(theta) = (|theta - c|^2 - r^2) / (2 eps r + eps^2)
// h <= 0 on the ball |theta - c| <= r, h = 1 on |theta - c| = r + eps. The thesis uses
// c = 0 (|m_bar| <= m0 + eps_m); a centre at the nominal value lets the set exclude
// theta = 0 (a zero or negative mass estimate would flip the thrust), with c = 0 it is
// exactly the thesis operator.
//
// Proj(theta, y) = gamma y                           if h <= 0 or y . grad h <= 0
//                = gamma (y - n n^T y h)             otherwise, n = grad h / |grad h|,
// i.e. the outward radial part of the update fades out linearly between the inner and
// the outer ball and is reversed outside it. In continuous time theta stays in
// {h <= 1}. After an explicit Euler step theta can overshoot by O(dt^2); step() then
// pulls it radially back onto the outer sphere so the bound holds exactly at every
// sample.
#include <Eigen/Core>

namespace tf::control {

struct BallProjectionParams {
  double radius = 1.0;   ///< r (thesis m0, j0(i)), > 0
  double epsilon = 0.1;  ///< eps (thesis eps_m, eps_J(i)), > 0: width of the fade-out band

  /// Throws std::invalid_argument("<name>.radius ..."). `name` prefixes the message.
  void validate(const char* name) const;
};

/// Result of one projected Euler step.
template <int N>
struct ProjectedStep {
  Eigen::Matrix<double, N, 1> value;  ///< theta after the step, inside {h <= 1}
  bool active = false;                ///< projection changed the update or clamped
};

/// h(theta) of the file comment.
template <int N>
double projection_h(const Eigen::Matrix<double, N, 1>& theta, const Eigen::Matrix<double, N, 1>& center,
                    const BallProjectionParams& p) {
  return ((theta - center).squaredNorm() - p.radius * p.radius) /
         (2.0 * p.epsilon * p.radius + p.epsilon * p.epsilon);
}

/// Proj(theta, y) times gamma (> 0): the projected rate of change of theta.
template <int N>
Eigen::Matrix<double, N, 1> projected_rate(const Eigen::Matrix<double, N, 1>& theta,
                                           const Eigen::Matrix<double, N, 1>& y,
                                           const Eigen::Matrix<double, N, 1>& center,
                                           const BallProjectionParams& p, double gamma,
                                           bool* active = nullptr) {
  const double h = projection_h(theta, center, p);
  const Eigen::Matrix<double, N, 1> radial = theta - center;  // grad h is parallel to it
  const double radial_norm = radial.norm();
  if (h <= 0.0 || radial_norm == 0.0 || y.dot(radial) <= 0.0) {
    if (active) *active = false;
    return gamma * y;
  }
  const Eigen::Matrix<double, N, 1> n = radial / radial_norm;
  if (active) *active = true;
  return gamma * (y - n * (n.dot(y) * h));
}

/// theta + dt * Proj(theta, y), then a radial clamp onto {h <= 1}.
template <int N>
ProjectedStep<N> projected_euler_step(const Eigen::Matrix<double, N, 1>& theta,
                                      const Eigen::Matrix<double, N, 1>& y,
                                      const Eigen::Matrix<double, N, 1>& center,
                                      const BallProjectionParams& p, double gamma, double dt_s) {
  ProjectedStep<N> out;
  out.value = theta + dt_s * projected_rate(theta, y, center, p, gamma, &out.active);
  const double outer = p.radius + p.epsilon;
  const Eigen::Matrix<double, N, 1> radial = out.value - center;
  const double radial_norm = radial.norm();
  if (radial_norm > outer) {
    out.value = center + radial * (outer / radial_norm);
    out.active = true;
  }
  return out;
}

}  // namespace tf::control
