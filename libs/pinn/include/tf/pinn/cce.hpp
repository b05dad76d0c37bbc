#pragma once
// Covariance confidence ellipses (CCE, thesis Sec. 3.3.4 and [68]): the n-sigma ellipse of
// the sample covariance of two series. For a bivariate normal the 3-sigma ellipse holds
// 1 - exp(-9/2) = 98.9 % of the data, the share the thesis quotes for Fig. 3.2. Its
// rotation angle (the "slope") is the direction of the major axis,
//   angle = 1/2 atan2(2 s_xy, s_xx - s_yy),
// and the thesis's Delta m is the absolute difference of two such angles (degrees).
#include <array>
#include <span>
#include <vector>

namespace tf::pinn {

struct ConfidenceEllipse {
  double mean_x = 0.0;
  double mean_y = 0.0;
  double var_x = 0.0;
  double var_y = 0.0;
  double cov_xy = 0.0;
  double angle_deg = 0.0;    ///< major axis w.r.t. the x axis, in (-90, 90]
  double semi_major = 0.0;   ///< n_sigma * sqrt(larger eigenvalue)
  double semi_minor = 0.0;   ///< n_sigma * sqrt(smaller eigenvalue)
  double pearson = 0.0;      ///< PCC of the two series
};

/// Sample covariance (1/(n-1)) ellipse of (x, y); throws std::invalid_argument if the
/// sizes differ, n < 2 or a value is not finite.
ConfidenceEllipse confidence_ellipse(std::span<const double> x, std::span<const double> y, double n_sigma = 3.0);

/// |a - b| of two ellipse angles, modulo 180 deg, in [0, 90].
double slope_difference_deg(const ConfidenceEllipse& a, const ConfidenceEllipse& b);

/// Points on the ellipse outline (closed: the first point repeats at the end).
std::vector<std::array<double, 2>> ellipse_outline(const ConfidenceEllipse& e, int points = 96);

}  // namespace tf::pinn
