#pragma once
// Value types shared by the ESN learner, the compensator and the snapshot checks.
// Frames and units follow docs/conventions.md: forces in NED (N), torques in the FRD
// body frame (N m).
#include <cstdint>

#include <Eigen/Core>

namespace tf::esn {

/// Network input size N_u for the quadrotor encoding u = [p_z, v, eta, w] (thesis 5.12b).
inline constexpr int kQuadrotorInputCount = 10;
/// Network output size N_y: y = [f_a_hat (NED, N), tau_a_hat (body, N m)] (thesis 5.12b).
inline constexpr int kQuadrotorOutputCount = 6;

/// [f_a (NED, N); tau_a (body, N m)]: a label (5.5) or a prediction (5.12).
using Wrench6 = Eigen::Matrix<double, 6, 1>;

/// Readout W_out, output_count x feature_count, stored row-major so that its data() is
/// exactly the `readout_weights_rowmajor` layout of the EsnWeightSnapshot message.
using ReadoutMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace tf::esn
