#pragma once
// The controller's side of the learner (thesis (5.10)-(5.12)): the same reservoir as
// the learner (same configuration and seed, hence the same fingerprint), driven by the
// controller's own state stream, combined with readout weights received from the
// learner: y[k] = W_out features(u[0..k]). Only weights travel between the two; the
// reservoir state is recomputed locally from the same inputs.
//
// step(), offer() and load_weights() allocate nothing.
#include <cstdint>
#include <span>

#include <Eigen/Core>

#include "tf/esn/deep_reservoir.hpp"
#include "tf/esn/quadrotor_io.hpp"
#include "tf/esn/reservoir_config.hpp"
#include "tf/esn/snapshot_validation.hpp"
#include "tf/esn/types.hpp"

namespace tf::esn {

struct CompensatorOutput {
  std::uint64_t step = 0;
  /// False while no weights are loaded (the estimate is then zero) or when the sample
  /// was not finite (the reservoir was not updated; the estimate is the previous one).
  bool valid = false;
  /// f_a_hat, NED, N (thesis 5.10).
  Eigen::Vector3d force_ned_N = Eigen::Vector3d::Zero();
  /// tau_a_hat, body, N m (thesis 5.11).
  Eigen::Vector3d torque_body_Nm = Eigen::Vector3d::Zero();
  /// Version of the weights used; 0 = none.
  std::uint64_t version = 0;
};

class Compensator {
 public:
  /// Requires reservoir.input_count == kQuadrotorInputCount; validates the config.
  explicit Compensator(const ReservoirConfig& reservoir);

  /// Drives the reservoir with this sample's input u[k] and predicts with the held
  /// weights.
  const CompensatorOutput& step(const StateSample& state);

  /// validate_snapshot() against this reservoir and the applied version; on Accept the
  /// weights are loaded (they are used from the next step() on, or by predict()).
  SnapshotVerdict offer(const SnapshotView& snapshot, const SnapshotLimits& limits, const SnapshotAge& age);
  /// Loads weights without checks except the size (std::invalid_argument otherwise).
  void load_weights(std::span<const double> weights_rowmajor, std::uint64_t version,
                    std::uint64_t trained_through_step);
  /// Forget the weights (the estimate becomes zero); the applied version is kept so
  /// that older snapshots are still refused.
  void clear_weights();
  /// Reservoir state to zero (weights kept).
  void reset_reservoir();
  /// A new learner run (a learner restarted by its supervisor) numbers its snapshots
  /// from 1 again: from now on versions are only required to be newer than the new
  /// run's. The held weights stay (and go stale as usual).
  void accept_new_version_sequence() { version_floor_ = 0; }

  /// Fingerprint, dimensions and applied version, for validate_snapshot().
  LocalReadout local_readout() const;
  const DeepReservoir& reservoir() const { return reservoir_; }
  const ReadoutMatrix& weights() const { return weights_; }
  bool has_weights() const { return has_weights_; }
  std::uint64_t applied_version() const { return applied_version_; }
  std::uint64_t applied_trained_through_step() const { return applied_trained_through_step_; }
  /// [f_a_hat; tau_a_hat] from the latest reservoir state and the held weights.
  Wrench6 predict() const;
  const CompensatorOutput& last_output() const { return output_; }

 private:
  DeepReservoir reservoir_;
  Eigen::VectorXd input_;
  ReadoutMatrix weights_;
  bool has_weights_ = false;
  std::uint64_t applied_version_ = 0;
  std::uint64_t version_floor_ = 0;  ///< an offered version must be newer than this
  std::uint64_t applied_trained_through_step_ = 0;
  CompensatorOutput output_;
};

}  // namespace tf::esn
