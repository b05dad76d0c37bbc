#include "tf/analysis/wind_neighbours.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tf::analysis {

WindNeighbourScore wind_neighbour_score(const tsne::Embedding& embedding, const std::vector<double>& wind,
                                        const std::vector<double>& time_s, double exclusion_s) {
  const auto n = static_cast<std::size_t>(embedding.rows());
  if (wind.size() != n || time_s.size() != n) {
    throw std::invalid_argument("wind_neighbour_score: expected " + std::to_string(n) +
                                " wind and time values, got " + std::to_string(wind.size()) + " and " +
                                std::to_string(time_s.size()));
  }
  WindNeighbourScore s;
  double neighbour_sum = 0.0;
  double pair_sum = 0.0;
  double pairs = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    std::size_t nearest = n;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      if (j > i) {
        pair_sum += std::abs(wind[i] - wind[j]);
        pairs += 1.0;
      }
      if (std::abs(time_s[i] - time_s[j]) <= exclusion_s) continue;
      const double d = (embedding.row(static_cast<Eigen::Index>(i)) - embedding.row(static_cast<Eigen::Index>(j))).squaredNorm();
      if (d < best) {
        best = d;
        nearest = j;
      }
    }
    if (nearest < n) {
      neighbour_sum += std::abs(wind[i] - wind[nearest]);
      ++s.points_scored;
    }
  }
  s.mean_neighbour_difference = s.points_scored > 0 ? neighbour_sum / s.points_scored : 0.0;
  s.mean_pair_difference = pairs > 0.0 ? pair_sum / pairs : 0.0;
  s.ratio = s.mean_pair_difference > 0.0 ? s.mean_neighbour_difference / s.mean_pair_difference : 0.0;
  return s;
}

}  // namespace tf::analysis
