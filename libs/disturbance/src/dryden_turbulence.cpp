#include "tf/disturbance/dryden_turbulence.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>  // cross()

#include "tf/disturbance/dryden_filters.hpp"
#include "validation.hpp"

namespace tf::disturbance {

namespace {
constexpr double kFeetPerMetre = 1.0 / 0.3048;
constexpr double kLowAltitudeCeiling_ft = 1000.0;
}  // namespace

DrydenScales dryden_low_altitude_scales(double altitude_m, double wind_speed_at_6m_mps) {
  const double h_ft = std::clamp(altitude_m * kFeetPerMetre, 0.0, kLowAltitudeCeiling_ft);
  if (!(h_ft > 0.0)) {
    throw std::invalid_argument("dryden_low_altitude_scales: altitude_m must be > 0");
  }
  const double k = 0.177 + 0.000823 * h_ft;
  const double L_uv_ft = h_ft / std::pow(k, 1.2);
  const double sigma_w = 0.1 * wind_speed_at_6m_mps;
  const double sigma_uv = sigma_w / std::pow(k, 0.4);
  DrydenScales s;
  s.sigma_uvw_mps = Eigen::Vector3d(sigma_uv, sigma_uv, sigma_w);
  s.length_uvw_m = Eigen::Vector3d(L_uv_ft, L_uv_ft, h_ft) / kFeetPerMetre;
  return s;
}

void DrydenParams::validate() const {
  if (mode != DrydenScaleMode::kLowAltitude && mode != DrydenScaleMode::kFixed) {
    detail::fail("DrydenParams.mode", "kLowAltitude (0) or kFixed (1)",
                 static_cast<double>(static_cast<int>(mode)));
  }
  params::check_fields<DrydenParams>(*this, kDrydenLowAltitudeFields, "DrydenParams.");
  params::check_fields<DrydenScales>(fixed_scales, kDrydenFixedScaleFields, "DrydenParams.fixed_scales.");
  params::check_fields<DrydenParams>(*this, kDrydenFields, "DrydenParams.");
}

DrydenTurbulence::DrydenTurbulence(const DrydenParams& params) : params_(params) {
  params_.validate();
  Eigen::Vector3d e_u(params_.mean_wind_ned_mps.x(), params_.mean_wind_ned_mps.y(), 0.0);
  e_u = e_u.norm() > 0.0 ? Eigen::Vector3d(e_u.normalized()) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d e_w = Eigen::Vector3d::UnitZ();  // down
  ned_from_uvw_.col(0) = e_u;
  ned_from_uvw_.col(1) = e_w.cross(e_u);  // right of the wind, horizontal
  ned_from_uvw_.col(2) = e_w;
  reseed(params_.seed);
}

void DrydenTurbulence::reseed(std::uint64_t seed) {
  rng_.seed(seed);
  normal_.reset();
  // Stationary start: the scaled states have identity covariance.
  // One draw per statement: the evaluation order of constructor arguments is
  // unspecified, and the draw order must be fixed for reproducibility.
  xi_u_ = normal_(rng_);
  xi_v_.x() = normal_(rng_);
  xi_v_.y() = normal_(rng_);
  xi_w_.x() = normal_(rng_);
  xi_w_.y() = normal_(rng_);
}

DrydenScales DrydenTurbulence::scales(const dynamics::RigidBodyState& state) const {
  if (params_.mode == DrydenScaleMode::kFixed) return params_.fixed_scales;
  const double altitude_m = std::max(-state.position_ned_m.z(), params_.min_altitude_m);
  return dryden_low_altitude_scales(altitude_m, params_.wind_speed_at_6m_mps);
}

double DrydenTurbulence::airspeed_mps(const dynamics::RigidBodyState& state) const {
  return std::max((state.velocity_ned_mps - params_.mean_wind_ned_mps).norm(),
                  params_.min_airspeed_mps);
}

Eigen::Vector3d DrydenTurbulence::turbulence_uvw_mps(const dynamics::RigidBodyState& state) const {
  const DrydenScales s = scales(state);
  const Eigen::Vector2d c = dryden_second_order_output();
  return Eigen::Vector3d(s.sigma_uvw_mps.x() * xi_u_, s.sigma_uvw_mps.y() * c.dot(xi_v_),
                         s.sigma_uvw_mps.z() * c.dot(xi_w_));
}

SourceOutput DrydenTurbulence::evaluate(double /*time_s*/,
                                        const dynamics::RigidBodyState& state) const {
  SourceOutput out;
  out.wind_velocity_ned_mps = params_.mean_wind_ned_mps + ned_from_uvw_ * turbulence_uvw_mps(state);
  return out;
}

void DrydenTurbulence::advance(double dt_s, const dynamics::RigidBodyState& state) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    detail::fail("DrydenTurbulence::advance dt_s", "finite and > 0", dt_s);
  }
  const DrydenScales s = scales(state);
  const double V = airspeed_mps(state);
  const auto step_u = dryden_first_order_step(V * dt_s / s.length_uvw_m.x());
  const auto step_v = dryden_second_order_step(V * dt_s / s.length_uvw_m.y());
  const auto step_w = dryden_second_order_step(V * dt_s / s.length_uvw_m.z());
  // Fixed draw order (u, v1, v2, w1, w2), one per statement, keeps runs reproducible.
  Eigen::Vector2d n_v;
  Eigen::Vector2d n_w;
  const double n_u = normal_(rng_);
  n_v.x() = normal_(rng_);
  n_v.y() = normal_(rng_);
  n_w.x() = normal_(rng_);
  n_w.y() = normal_(rng_);
  xi_u_ = step_u.a * xi_u_ + step_u.noise_gain * n_u;
  xi_v_ = step_v.Phi * xi_v_ + step_v.noise_cholesky * n_v;
  xi_w_ = step_w.Phi * xi_w_ + step_w.noise_cholesky * n_w;
}

}  // namespace tf::disturbance
