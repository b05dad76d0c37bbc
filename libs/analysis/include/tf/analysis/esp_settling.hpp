#pragma once
// When the reservoir has forgotten its initial state (Fig. 5.3): the first time after
// which every distance |x_0 - x_j| of every layer stays below `relative` times the largest
// distance at the first step. The Fig. 5.3 plot zooms on the transient with it.
#include <optional>
#include <vector>

#include "tf/esn/esp_trajectories.hpp"

namespace tf::analysis {

/// time_s: the time of each trajectory row. nullopt if some distance is still above the
/// bound at the last row. Throws std::invalid_argument on a size mismatch.
std::optional<double> esp_settling_time_s(const esn::EspTrajectories& trajectories, const std::vector<double>& time_s,
                                          double relative);

}  // namespace tf::analysis
