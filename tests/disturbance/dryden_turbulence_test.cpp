// Dryden turbulence: output statistics over long seeded runs, scales, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tf/disturbance/dryden_turbulence.hpp"

namespace tf::disturbance {
namespace {

struct Series {
  std::vector<double> u, v, w;
};

Series run(DrydenTurbulence& d, const dynamics::RigidBodyState& s, double dt_s, std::size_t n) {
  Series out;
  out.u.reserve(n);
  out.v.reserve(n);
  out.w.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d t = d.turbulence_uvw_mps(s);
    out.u.push_back(t.x());
    out.v.push_back(t.y());
    out.w.push_back(t.z());
    d.advance(dt_s, s);
  }
  return out;
}

double mean(const std::vector<double>& x) {
  double m = 0.0;
  for (double v : x) m += v;
  return m / static_cast<double>(x.size());
}

/// Sample autocovariance at integer lag (mean removed).
double autocovariance(const std::vector<double>& x, std::size_t lag) {
  const double m = mean(x);
  double acc = 0.0;
  const std::size_t n = x.size() - lag;
  for (std::size_t k = 0; k < n; ++k) acc += (x[k] - m) * (x[k + lag] - m);
  return acc / static_cast<double>(n);
}

DrydenParams fixed_params(std::uint64_t seed) {
  DrydenParams p;
  p.mode = DrydenScaleMode::kFixed;
  p.fixed_scales.sigma_uvw_mps = Eigen::Vector3d(1.5, 1.0, 0.7);
  p.fixed_scales.length_uvw_m = Eigen::Vector3d(20.0, 20.0, 10.0);
  p.seed = seed;
  return p;
}

dynamics::RigidBodyState flying_at(double speed_mps, double altitude_m) {
  dynamics::RigidBodyState s;
  s.velocity_ned_mps = Eigen::Vector3d(speed_mps, 0.0, 0.0);
  s.position_ned_m = Eigen::Vector3d(0.0, 0.0, -altitude_m);
  return s;
}

TEST(DrydenTurbulence, VarianceAndAutocorrelationMatchModel) {
  // V = 10 m/s: beta_u = beta_v = 0.5 1/s, beta_w = 1 1/s. dt = 0.1 s, 4e6 steps
  // (4e5 s, ~1e5 correlation times): the sampling error of the variance and of the
  // autocorrelations is ~0.3 %, against the 5 % tolerance.
  DrydenTurbulence d(fixed_params(42));
  const auto state = flying_at(10.0, 50.0);
  const double dt = 0.1;
  const Series x = run(d, state, dt, 4'000'000);
  const Eigen::Vector3d sigma(1.5, 1.0, 0.7);
  const Eigen::Vector3d beta(0.5, 0.5, 1.0);
  const std::vector<const std::vector<double>*> comp = {&x.u, &x.v, &x.w};
  for (int i = 0; i < 3; ++i) {
    const double var = autocovariance(*comp[i], 0);
    EXPECT_NEAR(var, sigma(i) * sigma(i), 0.05 * sigma(i) * sigma(i)) << "axis " << i;
    EXPECT_NEAR(mean(*comp[i]), 0.0, 0.05 * sigma(i)) << "axis " << i;
    // Lags with beta tau = 0.25, 0.5, 1: R_u / sigma^2 = e^{-beta tau},
    // R_v / sigma^2 = (1 - beta tau / 2) e^{-beta tau}.
    for (double bt_target : {0.25, 0.5, 1.0}) {
      const auto lag = static_cast<std::size_t>(std::lround(bt_target / (beta(i) * dt)));
      const double bt = static_cast<double>(lag) * beta(i) * dt;  // the lag actually used
      const double rho = autocovariance(*comp[i], lag) / var;
      const double model = i == 0 ? std::exp(-bt) : (1.0 - 0.5 * bt) * std::exp(-bt);
      EXPECT_NEAR(rho, model, 0.05 * model) << "axis " << i << " beta tau " << bt;
    }
  }
  // Correlation time of the longitudinal component: R_u falls to 1/e at L/V = 2 s.
  const double var_u = autocovariance(x.u, 0);
  double tau_e = 0.0;
  double prev = 1.0;
  for (std::size_t lag = 1; lag < 100; ++lag) {
    const double rho = autocovariance(x.u, lag) / var_u;
    if (rho < std::exp(-1.0)) {
      const double frac = (prev - std::exp(-1.0)) / (prev - rho);
      tau_e = (static_cast<double>(lag - 1) + frac) * dt;
      break;
    }
    prev = rho;
  }
  EXPECT_NEAR(tau_e, 2.0, 0.05 * 2.0);
}

TEST(DrydenTurbulence, StationaryForAnyStep) {
  // Exact discretisation: large steps (u = V dt / L from 0.1 to 10) keep the variance.
  // (Small u is covered exactly in dryden_filters_test.)
  for (double dt : {0.2, 2.0, 10.0}) {
    DrydenTurbulence d(fixed_params(7));
    const Series x = run(d, flying_at(10.0, 50.0), dt, 400'000);
    EXPECT_NEAR(autocovariance(x.u, 0), 2.25, 0.05 * 2.25) << "dt " << dt;
    EXPECT_NEAR(autocovariance(x.w, 0), 0.49, 0.05 * 0.49) << "dt " << dt;
  }
}

TEST(DrydenTurbulence, LowAltitudeScales) {
  // At h = 1000 ft the MIL-F-8785C low-altitude formulas give L = 1000 ft for all
  // axes and sigma_u = sigma_v = sigma_w = 0.1 W_20.
  const DrydenScales top = dryden_low_altitude_scales(304.8, 15.0);
  EXPECT_LT((top.length_uvw_m - Eigen::Vector3d::Constant(304.8)).norm(), 1e-9);
  EXPECT_LT((top.sigma_uvw_mps - Eigen::Vector3d::Constant(1.5)).norm(), 1e-12);
  // Above 1000 ft it is clamped (no medium/high-altitude blending).
  const DrydenScales high = dryden_low_altitude_scales(1000.0, 15.0);
  EXPECT_LT((high.length_uvw_m - top.length_uvw_m).norm(), 1e-9);
  // h = 100 ft: 0.177 + 0.0823 = 0.2593; L_u = 100 / 0.2593^1.2 ft; sigma ratio 0.2593^-0.4.
  const DrydenScales s = dryden_low_altitude_scales(30.48, 10.0);
  const double k = 0.2593;
  EXPECT_NEAR(s.length_uvw_m.z(), 30.48, 1e-12);
  EXPECT_NEAR(s.length_uvw_m.x(), 100.0 * std::exp(-1.2 * std::log(k)) * 0.3048, 1e-9);
  EXPECT_NEAR(s.length_uvw_m.y(), s.length_uvw_m.x(), 0.0);
  EXPECT_NEAR(s.sigma_uvw_mps.z(), 1.0, 1e-15);
  EXPECT_NEAR(s.sigma_uvw_mps.x(), std::exp(-0.4 * std::log(k)), 1e-12);
}

TEST(DrydenTurbulence, LowAltitudeModeFollowsVehicleAltitude) {
  DrydenParams p;
  p.mode = DrydenScaleMode::kLowAltitude;
  p.wind_speed_at_6m_mps = 15.0;
  p.min_altitude_m = 3.048;
  const DrydenTurbulence d(p);
  const DrydenScales at_30 = d.scales(flying_at(5.0, 30.48));
  EXPECT_NEAR(at_30.length_uvw_m.z(), 30.48, 1e-12);
  // On the ground the altitude is clamped to min_altitude_m.
  const DrydenScales ground = d.scales(flying_at(5.0, 0.0));
  EXPECT_NEAR(ground.length_uvw_m.z(), 3.048, 1e-12);
  // Hover: the airspeed is floored.
  EXPECT_EQ(d.airspeed_mps(flying_at(0.0, 10.0)), p.min_airspeed_mps);
}

TEST(DrydenTurbulence, MeanWindAxesAndOutput) {
  DrydenParams p = fixed_params(3);
  p.mean_wind_ned_mps = Eigen::Vector3d(3.0, 4.0, 0.0);
  const DrydenTurbulence d(p);
  const Eigen::Matrix3d& A = d.ned_from_turbulence_axes();
  EXPECT_LT((A.col(0) - Eigen::Vector3d(0.6, 0.8, 0.0)).norm(), 1e-15);
  EXPECT_LT((A.col(1) - Eigen::Vector3d(-0.8, 0.6, 0.0)).norm(), 1e-15);
  EXPECT_LT((A.col(2) - Eigen::Vector3d::UnitZ()).norm(), 0.0 + 1e-15);
  const auto s = flying_at(0.0, 20.0);
  const Eigen::Vector3d w = d.evaluate(0.0, s).wind_velocity_ned_mps;
  EXPECT_LT((w - (p.mean_wind_ned_mps + A * d.turbulence_uvw_mps(s))).norm(), 1e-15);
  // Airspeed relative to the mean wind: hovering in 5 m/s wind is 5 m/s airspeed.
  EXPECT_NEAR(d.airspeed_mps(s), 5.0, 1e-15);
}

TEST(DrydenTurbulence, SameSeedSameOutputDifferentSeedDiffers) {
  const auto s = flying_at(8.0, 15.0);
  DrydenTurbulence a(fixed_params(11));
  DrydenTurbulence b(fixed_params(11));
  DrydenTurbulence c(fixed_params(12));
  const Series xa = run(a, s, 0.02, 5000);
  const Series xb = run(b, s, 0.02, 5000);
  const Series xc = run(c, s, 0.02, 5000);
  EXPECT_EQ(xa.u, xb.u);
  EXPECT_EQ(xa.v, xb.v);
  EXPECT_EQ(xa.w, xb.w);
  EXPECT_NE(xa.u, xc.u);
  EXPECT_NE(xa.w, xc.w);
  // reseed restarts the same stream.
  a.reseed(11);
  const Series xa2 = run(a, s, 0.02, 5000);
  EXPECT_EQ(xa.u, xa2.u);
  EXPECT_EQ(xa.v, xa2.v);
}

TEST(DrydenTurbulence, ValidateAndAdvanceRejectBadInput) {
  DrydenParams p = fixed_params(1);
  p.fixed_scales.length_uvw_m.y() = 0.0;
  EXPECT_THROW(DrydenTurbulence{p}, std::invalid_argument);
  p = fixed_params(1);
  p.min_airspeed_mps = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  DrydenTurbulence d(fixed_params(1));
  EXPECT_THROW(d.advance(0.0, dynamics::RigidBodyState{}), std::invalid_argument);
  EXPECT_THROW(d.advance(-0.1, dynamics::RigidBodyState{}), std::invalid_argument);
}

}  // namespace
}  // namespace tf::disturbance
