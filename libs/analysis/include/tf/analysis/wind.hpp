#pragma once
// The wind magnitude that colours the t-SNE plots (thesis Fig. 5.7, legend in m/s).
// A log carries two candidates per step (trustfly::DisturbanceWrench):
//   - wind_velocity_ned_mps: the air velocity that drives the plant's drag (m/s), the
//     quantity of the thesis legend; used whenever it is non-zero somewhere in the log;
//   - otherwise a force: the components whose source name contains "wind" if any (a
//     lumped "wind force" as in 5.6.4, N), else the whole lumped f_a (N).
// kAuto makes that choice; the other values force one.
#include <cstdint>
#include <string>
#include <vector>

#include "tf/analysis/flight_log.hpp"

namespace tf::analysis {

enum class WindMeasure { kAuto, kVelocity, kWindComponentForce, kTotalForce };

/// "auto", "velocity", "wind-force", "force"; throws std::invalid_argument listing them.
WindMeasure parse_wind_measure(const std::string& text);

struct WindSeries {
  WindMeasure measure = WindMeasure::kVelocity;  ///< the one used (never kAuto)
  std::string column;  ///< CSV column name, with unit: wind_speed_mps, wind_force_N, disturbance_force_N
  std::string label;   ///< for plots, e.g. "|wind velocity| (m/s)"
  std::string components;  ///< kWindComponentForce: the component names summed
  /// Magnitude for measured.step = first_step + i (the newest disturbance sample at or
  /// before that step).
  std::uint64_t first_step = 0;
  std::vector<double> magnitude;

  double at(std::uint64_t step) const;
};

/// Throws std::runtime_error naming the source when the log has no disturbance sample
/// at or before the first measured step, or when the requested measure is absent.
WindSeries wind_series(const FlightLog& log, WindMeasure requested);

}  // namespace tf::analysis
