#pragma once
// 3-sigma CCE plots (thesis Figs. 3.2 and 3.8) as PNG through gnuplot (Debian
// gnuplot-nox): per rotation axis, w_dot_i against the rotor combination tau_i(u), labels
// as dots, predictions as plus signs, both 3-sigma ellipses and their major axes dashed.
// Both axes in rad/s^2 (tau_i scaled by the vehicle, as in the dm metric, metrics.hpp).
#include <span>
#include <string>

#include "tf/dataset/feature_table.hpp"
#include "tf/dynamics/vehicle_params.hpp"

namespace tf::cli {

/// Writes <stem>.dat and <stem>.gp and runs gnuplot to make <stem>.png. `predictions`
/// may be empty (Fig. 3.2: labels only). Returns false (and keeps the .gp) when gnuplot
/// is missing or fails.
bool write_cce_plot(const std::string& stem, const std::string& title, const dataset::FeatureTable& table,
                    std::span<const double> predictions, const std::string& prediction_name,
                    const dynamics::VehicleParams& vehicle);

}  // namespace tf::cli
