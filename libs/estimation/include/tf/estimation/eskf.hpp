#pragma once
// Error-state Kalman filter on SO(3) x R^3 (nav_state.hpp for the state and its error).
//
// add_imu(sample at tick k) propagates the estimate from tick k-1 to k with the sample
// of tick k-1 (the rate and specific force held over the interval, as the sensor
// model holds its noise) and then holds sample k. update(z) fuses an aiding measurement
// at its sample tick: when that is in the past (GNSS latency) the filter goes back to
// the prior it kept for that tick, fuses z together with whatever else was fused there,
// and re-propagates through the kept IMU samples, re-fusing every later measurement.
// The result equals fusing everything on time, in tick order; tests check it.
//
// Covariance updates use the Joseph form, and every injection of an attitude error is
// followed by the reset Jacobian G = blockdiag(I, I, I - hat(dtheta)/2, I, I, 1).
#include <cstdint>
#include <vector>

#include "tf/estimation/aiding_model.hpp"
#include "tf/estimation/nav_state.hpp"
#include "tf/sensors/measurements.hpp"

namespace tf::estimation {

struct EskfParams {
  double imu_period_s = 1e-3;
  double gravity_mps2 = 9.81;
  ProcessNoise noise;
  /// How far back (IMU ticks) a late measurement may reach; older ones are refused and
  /// counted.
  std::uint32_t history_ticks = 200;
  /// Innovation gate: a measurement whose NIS exceeds this is refused and counted
  /// (infinity: no gate).
  double nis_gate = 1e9;

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

enum class UpdateOutcome : std::uint8_t { kFused, kTooOld, kInFuture, kGated };

struct EskfCounters {
  std::uint64_t fused = 0;
  std::uint64_t delayed_fused = 0;
  std::uint64_t refused_too_old = 0;
  std::uint64_t refused_in_future = 0;
  std::uint64_t refused_gated = 0;
};

class ErrorStateKalmanFilter {
 public:
  /// The estimate x0 with covariance P0 at tick `tick` (validates params).
  ErrorStateKalmanFilter(const EskfParams& params, const NavState& x0, const ErrorMatrix& P0, std::uint64_t tick);

  void add_imu(const sensors::ImuSample& imu);
  UpdateOutcome update(const sensors::AidingMeasurement& z);

  std::uint64_t tick() const { return tick_; }
  const NavState& state() const { return state_; }
  const ErrorMatrix& covariance() const { return P_; }
  /// Last gyro sample minus the estimated bias, rad/s (body).
  Eigen::Vector3d angular_velocity_body_radps() const;
  /// Last accelerometer sample minus the estimated bias, rotated to NED, plus gravity.
  Eigen::Vector3d acceleration_ned_mps2() const;
  const EskfCounters& counters() const { return counters_; }
  /// Normalised innovation squared of the last fused measurement, and its dimension.
  double last_nis() const { return last_nis_; }
  int last_nis_dof() const { return last_nis_dof_; }

 private:
  static constexpr int kMaxPerTick = 8;
  struct Entry {
    std::uint64_t tick = 0;
    sensors::ImuSample imu_used{};  ///< the sample that propagated tick-1 -> tick
    NavState prior;
    ErrorMatrix P_prior;
    sensors::AidingMeasurement fused[kMaxPerTick];
    int fused_count = 0;
  };

  Entry& entry_at(std::uint64_t tick);
  void propagate(const sensors::ImuSample& imu);
  bool fuse(const sensors::AidingMeasurement& z, bool record_nis);

  EskfParams params_;
  NavState state_;
  ErrorMatrix P_;
  std::uint64_t tick_;
  sensors::ImuSample last_imu_{};
  bool has_imu_ = false;
  std::vector<Entry> history_;  ///< ring buffer indexed by tick % size
  std::uint64_t oldest_tick_;
  EskfCounters counters_;
  double last_nis_ = 0.0;
  int last_nis_dof_ = 0;
};

}  // namespace tf::estimation
