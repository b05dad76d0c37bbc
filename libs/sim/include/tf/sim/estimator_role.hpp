#pragma once
// The fourth lockstep role, with `state_source: estimated`: the flight computer's
// error-state Kalman filter. Per step k it takes the sensor batch the plant sampled over
// the control period that ends at t_k (PlantRole::sensor_batch) and gives the estimate
// the controllers fly on at t_k:
//
//   PlantRole      truth_k, sensor batch_k
//   EstimatorRole  estimate_k = filter(batch_0 .. batch_k)
//   ControllerRole command_k  = g(t_k, estimate_k, reference(t_k))
//
// The embedded runner keeps it inside the plant role; the distributed stack runs it in
// trustfly-estimator (batch over trustfly/sensors/samples, estimate over
// trustfly/state/estimated). Same batches, same order, same bits.
#include <cstdint>
#include <string>

#include "tf/sim/step_values.hpp"
#include "tf/estimation/state_estimator.hpp"
#include "tf/sensors/measurements.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::sim {

/// IMU ticks per control period (the scenario's control period over the IMU's); throws
/// std::invalid_argument naming both unless it is a whole number >= 1.
std::uint64_t imu_ticks_per_control_period(const ScenarioSpec& spec);

/// Where the plant puts the vehicle at t = 0 (the scenario's initial state, resting on
/// the ground if it starts there): the surveyed start pose the filter is initialised at.
dynamics::RigidBodyState start_pose(const ScenarioSpec& spec);

/// The topic id (libs/dds topic table) of the state the controllers and the learner fly
/// on: "state_estimated" (from trustfly-estimator) with state_source: estimated, else
/// "state_measured" (from the plant).
inline const char* flown_state_topic_id(StateSource source) {
  return source == StateSource::kEstimated ? "state_estimated" : "state_measured";
}

class EstimatorRole {
 public:
  /// Throws std::invalid_argument unless the scenario has a sensor_suite.
  EstimatorRole(const ScenarioSpec& spec, std::uint64_t run_seed);

  /// Empty if `batch` is the next step's (its IMU ticks follow the last one consumed,
  /// one tick at step 0 and imu_ticks_per_step() after; every aiding measurement is
  /// delivered at one of them, in order, sampled no later, of a known kind, every value
  /// finite); else what is wrong with it, for a refusal from the wire.
  std::string batch_problem(const sensors::SensorBatch& batch) const;
  /// Fuses the next step's batch (throws std::invalid_argument with batch_problem's text
  /// if it is not).
  void consume(const sensors::SensorBatch& batch);

  /// Real time: the batches of steps steps() .. step - 1 were lost on the wire (a
  /// best-effort reader overwritten while this process was descheduled). Empty if `batch`
  /// is step `step`'s (as batch_problem checks it, its ticks starting where step `step`'s
  /// start) and step is ahead by at most max_lost_steps(); else what is wrong.
  std::string batch_problem_after_loss(const sensors::SensorBatch& batch, std::uint64_t step) const;
  /// Propagates the filter over the lost steps' IMU ticks holding the last IMU sample
  /// consumed (the vehicle's last known rates and specific force; no aiding: the lost
  /// fixes are gone, and the covariance grows by the process noise of every tick), then
  /// fuses `batch` as step `step`. Throws std::invalid_argument with
  /// batch_problem_after_loss's text unless it is empty. Returns the steps bridged.
  std::uint64_t consume_after_loss(const sensors::SensorBatch& batch, std::uint64_t step);
  /// The longest run of lost batches that is bridged: the ticks of one second. A batch
  /// further ahead is refused (a forged step number must not make the filter coast
  /// for minutes).
  std::uint64_t max_lost_steps() const;

  /// Steps consumed so far (the estimate is that of step steps() - 1).
  std::uint64_t steps() const { return steps_; }
  const dynamics::RigidBodyState& estimate() const { return estimate_; }
  /// acceleration_ned_mps2: the mean over the last control period of the bias-corrected
  /// accelerometer rotated to NED plus gravity (what specific-force labels use); mass:
  /// the nominal mass (what the vehicle believes); rotor speeds and ground contact as the
  /// batch reported them.
  const VehicleStateExtras& extras() const { return extras_; }
  const estimation::StateEstimator& estimator() const { return estimator_; }
  std::uint64_t imu_ticks_per_step() const { return imu_ticks_per_step_; }

 private:
  std::uint64_t first_tick_of(std::uint64_t step) const {
    return step == 0 ? 0 : 1 + (step - 1) * imu_ticks_per_step_;
  }
  std::string problem_at(const sensors::SensorBatch& batch, std::uint64_t step) const;

  std::uint64_t imu_ticks_per_step_;
  double imu_rate_hz_;
  estimation::StateEstimator estimator_;
  std::uint64_t steps_ = 0;
  std::uint64_t next_tick_ = 0;
  dynamics::RigidBodyState estimate_;
  sensors::ImuSample last_imu_;
  VehicleStateExtras extras_;
};

}  // namespace tf::sim
