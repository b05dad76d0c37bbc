#include "tf/pinn/cce.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace tf::pinn {

ConfidenceEllipse confidence_ellipse(std::span<const double> x, std::span<const double> y, double n_sigma) {
  if (x.size() != y.size() || x.size() < 2)
    throw std::invalid_argument("confidence_ellipse: expected two series of equal length >= 2, got " +
                                std::to_string(x.size()) + " and " + std::to_string(y.size()));
  if (!(n_sigma > 0.0)) throw std::invalid_argument("confidence_ellipse: n_sigma must be > 0");
  ConfidenceEllipse e;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i]))
      throw std::invalid_argument("confidence_ellipse: sample " + std::to_string(i) + " is not finite");
    e.mean_x += x[i] / n;
    e.mean_y += y[i] / n;
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - e.mean_x;
    const double dy = y[i] - e.mean_y;
    e.var_x += dx * dx / (n - 1.0);
    e.var_y += dy * dy / (n - 1.0);
    e.cov_xy += dx * dy / (n - 1.0);
  }
  // Eigen-decomposition of the symmetric 2x2 covariance in closed form.
  const double half_trace = 0.5 * (e.var_x + e.var_y);
  const double radius = std::hypot(0.5 * (e.var_x - e.var_y), e.cov_xy);
  const double l_major = half_trace + radius;
  const double l_minor = std::max(0.0, half_trace - radius);
  e.semi_major = n_sigma * std::sqrt(l_major);
  e.semi_minor = n_sigma * std::sqrt(l_minor);
  double angle = 0.5 * std::atan2(2.0 * e.cov_xy, e.var_x - e.var_y) * 180.0 / std::numbers::pi;
  if (angle <= -90.0) angle += 180.0;
  e.angle_deg = angle;
  const double denom = std::sqrt(e.var_x * e.var_y);
  e.pearson = denom > 0.0 ? e.cov_xy / denom : 0.0;
  return e;
}

double slope_difference_deg(const ConfidenceEllipse& a, const ConfidenceEllipse& b) {
  double d = std::fmod(std::abs(a.angle_deg - b.angle_deg), 180.0);
  return d > 90.0 ? 180.0 - d : d;
}

std::vector<std::array<double, 2>> ellipse_outline(const ConfidenceEllipse& e, int points) {
  std::vector<std::array<double, 2>> out;
  const double a = e.angle_deg * std::numbers::pi / 180.0;
  for (int i = 0; i <= points; ++i) {
    const double t = 2.0 * std::numbers::pi * i / points;
    const double u = e.semi_major * std::cos(t);
    const double v = e.semi_minor * std::sin(t);
    out.push_back({e.mean_x + u * std::cos(a) - v * std::sin(a), e.mean_y + u * std::sin(a) + v * std::cos(a)});
  }
  return out;
}

}  // namespace tf::pinn
