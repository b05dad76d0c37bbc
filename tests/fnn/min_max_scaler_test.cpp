#include <gtest/gtest.h>

#include "tf/fnn/min_max_scaler.hpp"

namespace tf::fnn {
namespace {

TEST(MinMaxScaler, MapsTheRangeToMinusOneOneAndBack) {
  Eigen::MatrixXd s(3, 4);
  s << 1, 2, 3, 5,     //
      -10, 10, 0, 5,   //
      7, 7, 7, 7;      // constant channel
  const auto scaler = MinMaxScaler::fit(s);
  Eigen::VectorXd y(3), x(3);
  scaler.apply(Eigen::Vector3d(1, -10, 7), y);
  EXPECT_DOUBLE_EQ(y[0], -1.0);
  EXPECT_DOUBLE_EQ(y[1], -1.0);
  EXPECT_DOUBLE_EQ(y[2], 0.0);  // passed through, shifted to 0
  scaler.apply(Eigen::Vector3d(5, 10, 8), y);
  EXPECT_DOUBLE_EQ(y[0], 1.0);
  EXPECT_DOUBLE_EQ(y[1], 1.0);
  EXPECT_DOUBLE_EQ(y[2], 1.0);
  scaler.apply(Eigen::Vector3d(3, 0, 6.5), y);
  EXPECT_DOUBLE_EQ(y[0], 0.0);
  EXPECT_DOUBLE_EQ(y[1], 0.0);
  scaler.invert(y, x);
  EXPECT_NEAR(x[0], 3, 1e-15);
  EXPECT_NEAR(x[1], 0, 1e-15);
  EXPECT_NEAR(x[2], 6.5, 1e-15);
}

TEST(MinMaxScaler, RefusesInvertedBounds) {
  EXPECT_THROW(MinMaxScaler(Eigen::Vector2d(0, 2), Eigen::Vector2d(1, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace tf::fnn
