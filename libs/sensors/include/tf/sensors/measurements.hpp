#pragma once
// What the sensors hand the estimator. Time is the IMU tick (t = tick / f_imu): every
// sensor samples on a tick, so stamps compare exactly.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace tf::sensors {

struct ImuSample {
  std::uint64_t tick = 0;
  Eigen::Vector3d angular_velocity_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d specific_force_body_mps2 = Eigen::Vector3d::Zero();
};

enum class AidingKind : std::uint8_t {
  kPositionNed,  ///< value: p_ned (m), 3 rows
  kVelocityNed,  ///< value: v_ned (m/s), 3 rows
  kHeightUp,     ///< value(0): barometric height above start, m (biased), 1 row
  kYaw,          ///< value(0): ZYX yaw, rad, 1 row
};

/// One aiding measurement, stamped with the tick it was sampled at (it may arrive later).
struct AidingMeasurement {
  AidingKind kind = AidingKind::kPositionNed;
  std::uint64_t sample_tick = 0;
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  /// Per-row noise std the sensor model used; the filter's R is its square.
  Eigen::Vector3d noise_std = Eigen::Vector3d::Ones();

  int rows() const { return kind == AidingKind::kPositionNed || kind == AidingKind::kVelocityNed ? 3 : 1; }
};

/// An aiding measurement and the IMU tick at which it reached the estimator.
struct DeliveredAiding {
  std::uint64_t delivery_tick = 0;
  AidingMeasurement measurement;
};

/// What the sensors hand the estimator over one control period (the plant's step k):
/// the IMU samples of its ticks in order (step 0: tick 0 alone; step k: the ticks after
/// step k-1's up to k's) and the aiding measurements delivered at them, in delivery
/// order. With it travel the rotor speeds the ESCs report and the landing-gear contact at
/// the end of the period, which the estimator passes on beside its estimate.
struct SensorBatch {
  std::vector<ImuSample> imu;
  std::vector<DeliveredAiding> aiding;
  std::array<double, 4> rotor_speed_radps{};
  bool on_ground = false;

  void clear() {
    imu.clear();
    aiding.clear();
  }
};

}  // namespace tf::sensors
