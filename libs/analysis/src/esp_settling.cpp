#include "tf/analysis/esp_settling.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tf::analysis {

std::optional<double> esp_settling_time_s(const esn::EspTrajectories& trajectories, const std::vector<double>& time_s,
                                          double relative) {
  double largest = 0.0;
  for (const Eigen::MatrixXd& d : trajectories.distance) {
    if (d.rows() != static_cast<Eigen::Index>(time_s.size())) {
      throw std::invalid_argument("esp_settling_time_s: expected " + std::to_string(d.rows()) + " times, got " +
                                  std::to_string(time_s.size()));
    }
    if (d.rows() > 0 && d.cols() > 0) largest = std::max(largest, d.row(0).maxCoeff());
  }
  const double bound = relative * largest;
  Eigen::Index last_above = -1;  // the last row with some distance above the bound
  for (const Eigen::MatrixXd& d : trajectories.distance) {
    for (Eigen::Index k = d.rows() - 1; k > last_above; --k) {
      if (d.cols() > 0 && d.row(k).maxCoeff() > bound) {
        last_above = k;
        break;
      }
    }
  }
  if (last_above + 1 >= static_cast<Eigen::Index>(time_s.size())) return std::nullopt;
  return time_s[static_cast<std::size_t>(last_above + 1)];
}

}  // namespace tf::analysis
