// Settling time of the ESP distances: the first time after which all stay below the bound.
#include <gtest/gtest.h>

#include "tf/analysis/esp_settling.hpp"

namespace tf::analysis {
namespace {

TEST(EspSettling, FirstTimeAfterWhichEveryDistanceStaysBelowTheBound) {
  esn::EspTrajectories t;
  // Two layers, two runs, 6 rows; layer 2 run 1 has a late bump at row 3.
  t.distance.push_back((Eigen::MatrixXd(6, 2) << 1, 0.5, 0.1, 0.1, 1e-7, 1e-8, 0, 0, 0, 0, 0, 0).finished());
  t.distance.push_back((Eigen::MatrixXd(6, 2) << 0.8, 0.2, 0.01, 0, 1e-9, 0, 2e-6, 0, 0, 0, 0, 0).finished());
  const std::vector<double> time{0.0, 0.1, 0.2, 0.3, 0.4, 0.5};
  EXPECT_DOUBLE_EQ(*esp_settling_time_s(t, time, 1e-6), 0.4);  // row 3 (2e-6 > 1e-6 * 1) is the last above
  EXPECT_DOUBLE_EQ(*esp_settling_time_s(t, time, 1e-5), 0.2);
  t.distance[0](5, 1) = 1.0;  // never settles
  EXPECT_FALSE(esp_settling_time_s(t, time, 1e-6).has_value());
  EXPECT_THROW((void)esp_settling_time_s(t, {0.0}, 1e-6), std::invalid_argument);
}

}  // namespace
}  // namespace tf::analysis
