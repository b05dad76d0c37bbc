#pragma once
// What a (3.1) table contains, to compare with the thesis's description of its data
// (Sec. 3.4.2: agile flight up to 8 m/s; Fig. 3.2: PCC(p_dot, PWM) = 0.67) and to see how
// linear the feature -> label map is:
//   speeds, horizontal accelerations, tilt angles (percentiles),
//   saturated samples (a rotor command at 0 or 1), the spread of the rotor commands,
//   PCC of (w_dot_i, tau_i(u)) per axis, tau_i(u) the signed rotor combination of the
//   mixer (2.4) row of axis i (Fig. 3.2's quantity),
//   R^2 and mean |residual| of the best affine map from the (3.1) features (and altitude;
//   not the rotor speeds) to each label (least squares on the whole table): how much of
//   the labels a linear model of the thesis's inputs can explain.
#include <array>
#include <string>

#include "tf/dataset/feature_table.hpp"

namespace tf::dataset {

struct Percentiles {
  double p50 = 0.0, p95 = 0.0, max = 0.0;
};

struct DatasetStatistics {
  std::size_t rows = 0;
  Percentiles speed_mps;
  Percentiles horizontal_acceleration_mps2;
  Percentiles tilt_deg;  ///< angle between body z and the vertical
  double saturated_fraction = 0.0;
  /// Spread of the rotor commands u (all four rotors pooled): 5th / 50th / 95th percentile
  /// and standard deviation; and the mean |u(t + dt) - u(t)| between consecutive samples.
  double command_p05 = 0.0, command_p50 = 0.0, command_p95 = 0.0, command_sd = 0.0;
  double command_change_mean_abs = 0.0;
  std::array<double, 3> pcc_angular_acceleration_vs_command{};  ///< roll, pitch, yaw
  double affine_r2 = 0.0;               ///< mean over the four labels
  double affine_mean_abs_residual = 0.0;  ///< mean over rows and labels
};

DatasetStatistics dataset_statistics(const FeatureTable& table);

/// Multi-line "key value" text (for <name>.info.txt and the console).
std::string format_statistics(const DatasetStatistics& s);

}  // namespace tf::dataset
