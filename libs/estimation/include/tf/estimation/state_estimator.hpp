#pragma once
// The filter side of a flight computer: the error-state Kalman filter started at the
// vehicle's start pose, fed IMU samples and aiding measurements as the sensors deliver
// them. The sensors themselves (libs/sensors) may run in the same process
// (OnboardEstimator) or in another one (the plant service, over trustfly/sensors/samples,
// to the trustfly-estimator service): fed the same samples in the same order, both give
// the same bits.
//
// The filter starts at the start pose plus an error drawn from its own initial
// covariance (so the initial error is consistent with P0), and its tuning is the sensor
// suite's own noise figures: the filter is told the truth about its sensors.
#include <array>
#include <cstdint>

#include "tf/dynamics/types.hpp"
#include "tf/estimation/eskf.hpp"
#include "tf/params/fields.hpp"
#include "tf/sensors/measurements.hpp"
#include "tf/sensors/sensor_params.hpp"

namespace tf::estimation {

/// Initial uncertainty of the filter, 1-sigma per axis.
struct InitialUncertainty {
  double position_m = 0.02;
  double velocity_mps = 0.02;
  double tilt_rad = 0.01;
  double yaw_rad = 0.02;

  /// Throws std::invalid_argument naming the key.
  void validate() const;
};

/// The scenario's `estimator: {...}`. The lower bounds keep the initial covariance
/// positive definite.
inline constexpr params::Field<InitialUncertainty> kInitialUncertaintyFields[] = {
    {"initial_position_std_m", "m", &InitialUncertainty::position_m, params::closed(1e-6, 100.0),
     "initial position uncertainty (and error), 1 sigma per axis"},
    {"initial_velocity_std_mps", "m/s", &InitialUncertainty::velocity_mps, params::closed(1e-6, 100.0),
     "initial velocity uncertainty, 1 sigma per axis"},
    {"initial_tilt_std_rad", "rad", &InitialUncertainty::tilt_rad, params::closed(1e-6, 0.5),
     "initial roll and pitch uncertainty, 1 sigma"},
    {"initial_yaw_std_rad", "rad", &InitialUncertainty::yaw_rad, params::closed(1e-6, 3.0),
     "initial yaw uncertainty, 1 sigma"},
};

EskfParams eskf_params_for(const sensors::SensorSuiteParams& suite, double gravity_mps2);
ErrorMatrix initial_covariance(const sensors::SensorSuiteParams& suite, const InitialUncertainty& initial);

/// Sum of the NIS of the fused measurements per kind (index: sensors::AidingKind); a
/// consistent filter has sum / dof near 1.
struct NisTally {
  std::array<double, 4> nis_sum{};
  std::array<double, 4> dof_sum{};
  std::array<std::uint64_t, 4> count{};
};

class StateEstimator {
 public:
  /// start_pose: where the vehicle stands at tick 0 (the filter's initial estimate is
  /// drawn around it); filter_seed drives the initial estimation error.
  StateEstimator(const sensors::SensorSuiteParams& suite, double gravity_mps2, const dynamics::RigidBodyState& start_pose,
                 std::uint64_t filter_seed, const InitialUncertainty& initial = {});

  /// The IMU sample of the next tick (the first call: tick 0).
  void on_imu(const sensors::ImuSample& imu) { filter_.add_imu(imu); }
  /// An aiding measurement delivered at the last IMU tick; fused at its sample tick.
  void on_aiding(const sensors::AidingMeasurement& z);

  /// The estimate as the controllers read it: p, v, R of the filter, gyro minus bias.
  dynamics::RigidBodyState estimate() const;
  const ErrorStateKalmanFilter& filter() const { return filter_; }
  const NisTally& nis() const { return nis_; }

 private:
  ErrorStateKalmanFilter filter_;
  NisTally nis_;
};

}  // namespace tf::estimation
