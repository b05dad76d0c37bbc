// The wind measure that colours Fig. 5.7: velocity when the log has one, else the "wind"
// components' force, else the lumped force; held between disturbance samples.
#include <gtest/gtest.h>

#include "tf/analysis/wind.hpp"

namespace tf::analysis {
namespace {

FlightLog log_with(int steps, bool velocity, bool wind_component) {
  FlightLog log;
  log.source = "test.mcap";
  for (int k = 0; k < steps; ++k) {
    esn::StateSample s;
    s.step = static_cast<std::uint64_t>(10 + k);
    log.measured.push_back(s);
    log.measured_time_s.push_back(0.02 * k);
    LoggedDisturbance d;
    d.step = s.step;
    d.force_ned_N = Eigen::Vector3d(3.0, 4.0, 0.0) * k;
    if (velocity) d.wind_velocity_ned_mps = Eigen::Vector3d(0.0, 0.0, 2.0 * k);
    d.components.push_back({"gust_wind", Eigen::Vector3d(k, 0, 0)});
    if (!wind_component) d.components.back().source = "payload";
    d.components.push_back({"torque", Eigen::Vector3d(0, 0, 100)});
    if (k % 2 == 0) log.disturbances.push_back(d);  // every other step: held in between
  }
  return log;
}

TEST(Wind, AutoPrefersVelocityThenWindComponentsThenTheLumpedForce) {
  const WindSeries v = wind_series(log_with(6, true, true), WindMeasure::kAuto);
  EXPECT_EQ(v.column, "wind_speed_mps");
  EXPECT_DOUBLE_EQ(v.at(14), 8.0);
  EXPECT_DOUBLE_EQ(v.at(15), 8.0);  // held from step 14
  const WindSeries c = wind_series(log_with(6, false, true), WindMeasure::kAuto);
  EXPECT_EQ(c.column, "wind_force_N");
  EXPECT_EQ(c.components, "gust_wind");
  EXPECT_DOUBLE_EQ(c.at(14), 4.0);
  const WindSeries f = wind_series(log_with(6, false, false), WindMeasure::kAuto);
  EXPECT_EQ(f.column, "disturbance_force_N");
  EXPECT_DOUBLE_EQ(f.at(12), 10.0);
}

TEST(Wind, ForcedMeasuresAndMissingData) {
  EXPECT_EQ(wind_series(log_with(4, true, true), WindMeasure::kTotalForce).column, "disturbance_force_N");
  EXPECT_THROW((void)wind_series(log_with(4, false, false), WindMeasure::kWindComponentForce), std::runtime_error);
  FlightLog empty = log_with(4, false, false);
  empty.disturbances.clear();
  try {
    (void)wind_series(empty, WindMeasure::kAuto);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("test.mcap: trustfly/disturbance/wrench"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)parse_wind_measure("speed"), std::invalid_argument);
}

}  // namespace
}  // namespace tf::analysis
