#pragma once
// The per-axis envelope both learning controllers (LearningController, the ESN one, and
// ResidualModelController, the offline-model one) clip their compensation to before
// handing it to the base law (5.10-5.11). Internal.
#include <algorithm>

#include <Eigen/Core>

namespace tf::sim::detail {

/// Clamps each component to [-limit, limit]; true if anything changed.
inline bool clip_box(Eigen::Vector3d& v, const Eigen::Vector3d& limit) {
  bool changed = false;
  for (int i = 0; i < 3; ++i) {
    const double c = std::clamp(v[i], -limit[i], limit[i]);
    changed = changed || c != v[i];
    v[i] = c;
  }
  return changed;
}

}  // namespace tf::sim::detail
