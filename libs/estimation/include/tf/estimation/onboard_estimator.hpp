#pragma once
// The sensors and the filter of one vehicle, driven once per IMU tick from the truth:
// what a flight computer computes, as one object the plant role (libs/sim) owns.
//
// The filter starts at the truth plus an error drawn from its own initial covariance
// (so the initial error is consistent with P0), and its tuning is the sensor suite's
// own noise figures: the filter is told the truth about its sensors.
#include <array>
#include <cstdint>

#include "tf/dynamics/types.hpp"
#include "tf/estimation/eskf.hpp"
#include "tf/params/fields.hpp"
#include "tf/sensors/sensor_suite.hpp"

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

class OnboardEstimator {
 public:
  /// suite_seed drives the sensors, filter_seed the initial estimation error.
  OnboardEstimator(const sensors::SensorSuiteParams& suite, double gravity_mps2, const dynamics::RigidBodyState& truth,
                   const Eigen::Vector3d& specific_force_body_mps2, std::uint64_t suite_seed, std::uint64_t filter_seed,
                   const InitialUncertainty& initial = {});

  /// One IMU tick (the next one): sample the sensors at the truth, propagate, fuse.
  void tick(const dynamics::RigidBodyState& truth, const Eigen::Vector3d& specific_force_body_mps2);

  /// The estimate as the controllers read it: p, v, R of the filter, gyro minus bias.
  dynamics::RigidBodyState estimate() const;
  const ErrorStateKalmanFilter& filter() const { return filter_; }
  const sensors::SensorSuite& sensors() const { return suite_; }
  const NisTally& nis() const { return nis_; }
  double imu_period_s() const { return suite_.imu_period_s(); }

 private:
  sensors::SensorSuite suite_;
  ErrorStateKalmanFilter filter_;
  void fuse_delivered();

  std::uint64_t tick_ = 0;
  NisTally nis_;
};

}  // namespace tf::estimation
