// The wind-neighbour ratio: ~0 when places in the embedding carry one wind whenever they
// are visited, ~1 when the wind is unrelated to the place.
#include <gtest/gtest.h>

#include <random>

#include "tf/analysis/wind_neighbours.hpp"

namespace tf::analysis {
namespace {

TEST(WindNeighbours, RevisitedPlacesWithTheSameWindScoreNearZero) {
  // Two passes along the same curve, 10 s apart, wind a function of the place.
  tsne::Embedding y(400, 2);
  std::vector<double> wind(400);
  std::vector<double> time(400);
  for (int i = 0; i < 400; ++i) {
    const double s = (i % 200) / 200.0;
    y(i, 0) = std::cos(6.0 * s) * (1.0 + s);
    y(i, 1) = std::sin(6.0 * s) * (1.0 + s);
    wind[static_cast<std::size_t>(i)] = 10.0 * s;
    time[static_cast<std::size_t>(i)] = 0.02 * (i % 200) + (i < 200 ? 0.0 : 10.0);
  }
  const WindNeighbourScore score = wind_neighbour_score(y, wind, time, 1.0);
  EXPECT_EQ(score.points_scored, 400);
  EXPECT_LT(score.ratio, 0.02);
  EXPECT_NEAR(score.mean_pair_difference, 10.0 / 3.0, 0.05);  // E|U - V| for U, V ~ U[0, 10]
}

TEST(WindNeighbours, WindUnrelatedToThePlaceScoresNearOne) {
  std::mt19937_64 rng(4);
  auto unit = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  tsne::Embedding y(600, 2);
  std::vector<double> wind(600);
  std::vector<double> time(600);
  for (int i = 0; i < 600; ++i) {
    y(i, 0) = unit();
    y(i, 1) = unit();
    wind[static_cast<std::size_t>(i)] = 5.0 * unit();
    time[static_cast<std::size_t>(i)] = 0.02 * i;
  }
  EXPECT_NEAR(wind_neighbour_score(y, wind, time, 0.5).ratio, 1.0, 0.15);
  EXPECT_THROW((void)wind_neighbour_score(y, std::vector<double>(3), time, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace tf::analysis
