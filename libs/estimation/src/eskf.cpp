#include "tf/estimation/eskf.hpp"

#include <Eigen/Cholesky>
#include <string>

#include "tf/math/so3.hpp"
#include "tf/params/checks.hpp"

namespace tf::estimation {

void EskfParams::validate() const {
  params::require_open_closed("estimator.imu_period_s", imu_period_s, 0.0, 0.1);
  params::require_closed("estimator.gravity_mps2", gravity_mps2, 0.0, 30.0);
  params::require_non_negative("estimator.noise.gyro_noise_density_radps_per_sqrt_hz",
                               noise.gyro_noise_density_radps_per_sqrt_hz);
  params::require_non_negative("estimator.noise.accel_noise_density_mps2_per_sqrt_hz",
                               noise.accel_noise_density_mps2_per_sqrt_hz);
  params::require_non_negative("estimator.noise.gyro_bias_random_walk_radps_per_sqrt_s",
                               noise.gyro_bias_random_walk_radps_per_sqrt_s);
  params::require_non_negative("estimator.noise.accel_bias_random_walk_mps2_per_sqrt_s",
                               noise.accel_bias_random_walk_mps2_per_sqrt_s);
  params::require_non_negative("estimator.noise.barometer_bias_random_walk_m_per_sqrt_s",
                               noise.barometer_bias_random_walk_m_per_sqrt_s);
  params::require_int("estimator.history_ticks", history_ticks, 1, 100000);
  params::require_positive("estimator.nis_gate", nis_gate);
}

ErrorStateKalmanFilter::ErrorStateKalmanFilter(const EskfParams& params, const NavState& x0, const ErrorMatrix& P0,
                                               std::uint64_t tick)
    : params_(params::validated(params)), state_(x0), P_(P0), tick_(tick),
      history_(params.history_ticks + 1), oldest_tick_(tick) {
  Entry& e = entry_at(tick);
  e.tick = tick;
  e.prior = x0;
  e.P_prior = P0;
  e.fused_count = 0;
}

ErrorStateKalmanFilter::Entry& ErrorStateKalmanFilter::entry_at(std::uint64_t tick) {
  return history_[tick % history_.size()];
}

Eigen::Vector3d ErrorStateKalmanFilter::angular_velocity_body_radps() const {
  return last_imu_.angular_velocity_body_radps - state_.gyro_bias_radps;
}

Eigen::Vector3d ErrorStateKalmanFilter::acceleration_ned_mps2() const {
  return state_.R_ned_from_body * (last_imu_.specific_force_body_mps2 - state_.accel_bias_mps2) +
         Eigen::Vector3d(0, 0, params_.gravity_mps2);
}

void ErrorStateKalmanFilter::propagate(const sensors::ImuSample& imu) {
  const double dt = params_.imu_period_s;
  const ErrorMatrix F = transition_matrix(state_, imu, dt);
  state_ = propagate_nominal(state_, imu, dt, params_.gravity_mps2);
  P_ = F * P_ * F.transpose() + discrete_process_noise(params_.noise, dt);
  P_ = 0.5 * (P_ + P_.transpose());
}

void ErrorStateKalmanFilter::add_imu(const sensors::ImuSample& imu) {
  if (has_imu_) {
    propagate(last_imu_);
    ++tick_;
    Entry& e = entry_at(tick_);
    e.tick = tick_;
    e.imu_used = last_imu_;
    e.prior = state_;
    e.P_prior = P_;
    e.fused_count = 0;
    if (tick_ - oldest_tick_ >= history_.size()) oldest_tick_ = tick_ - history_.size() + 1;
  }
  last_imu_ = imu;
  has_imu_ = true;
}

bool ErrorStateKalmanFilter::fuse(const sensors::AidingMeasurement& z, bool record_nis) {
  const LinearisedAiding lin = linearise(state_, z);
  const int rows = z.rows();
  const Eigen::Matrix<double, kErrorDim, Eigen::Dynamic, 0, kErrorDim, 3> PHt = P_ * lin.H.transpose();
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3> S = lin.H * PHt;
  S.diagonal() += lin.noise_variance;
  const Eigen::LLT<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>> llt(S);
  const double nis = lin.innovation.dot(llt.solve(lin.innovation));
  if (!(nis <= params_.nis_gate)) return false;
  if (record_nis) {
    last_nis_ = nis;
    last_nis_dof_ = rows;
  }
  const Eigen::Matrix<double, kErrorDim, Eigen::Dynamic, 0, kErrorDim, 3> K = llt.solve(PHt.transpose()).transpose();
  const ErrorVector delta = K * lin.innovation;
  const ErrorMatrix IKH = ErrorMatrix::Identity() - K * lin.H;
  Eigen::Matrix<double, kErrorDim, kErrorDim> KRKt = K * lin.noise_variance.asDiagonal() * K.transpose();
  P_ = IKH * P_ * IKH.transpose() + KRKt;
  state_ = boxplus(state_, delta);
  ErrorMatrix G = ErrorMatrix::Identity();
  G.block<3, 3>(kIdxTheta, kIdxTheta) -= 0.5 * math::hat(delta.segment<3>(kIdxTheta));
  P_ = G * P_ * G.transpose();
  P_ = 0.5 * (P_ + P_.transpose());
  return true;
}

UpdateOutcome ErrorStateKalmanFilter::update(const sensors::AidingMeasurement& z) {
  if (z.sample_tick > tick_) {
    ++counters_.refused_in_future;
    return UpdateOutcome::kInFuture;
  }
  if (z.sample_tick < oldest_tick_) {
    ++counters_.refused_too_old;
    return UpdateOutcome::kTooOld;
  }
  Entry& at = entry_at(z.sample_tick);
  if (at.fused_count >= kMaxPerTick) {
    ++counters_.refused_too_old;  // more than one tick can hold; never with the suite's sensors
    return UpdateOutcome::kTooOld;
  }
  if (z.sample_tick == tick_) {
    if (!fuse(z, true)) {
      ++counters_.refused_gated;
      return UpdateOutcome::kGated;
    }
    at.fused[at.fused_count++] = z;
    ++counters_.fused;
    return UpdateOutcome::kFused;
  }
  // Back to the prior of the sample tick, fuse there with what was fused there before,
  // then replay the later ticks.
  const NavState saved_state = state_;
  const ErrorMatrix saved_P = P_;
  state_ = at.prior;
  P_ = at.P_prior;
  for (int i = 0; i < at.fused_count; ++i) fuse(at.fused[i], false);
  if (!fuse(z, true)) {
    state_ = saved_state;
    P_ = saved_P;
    ++counters_.refused_gated;
    return UpdateOutcome::kGated;
  }
  at.fused[at.fused_count++] = z;
  for (std::uint64_t t = z.sample_tick + 1; t <= tick_; ++t) {
    Entry& e = entry_at(t);
    propagate(e.imu_used);
    e.prior = state_;
    e.P_prior = P_;
    for (int i = 0; i < e.fused_count; ++i) fuse(e.fused[i], false);
  }
  ++counters_.fused;
  ++counters_.delayed_fused;
  return UpdateOutcome::kFused;
}

}  // namespace tf::estimation
