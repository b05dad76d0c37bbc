// NEES and NIS of the filter over seeds against chi-square bounds, bias convergence, and
// a 5 s position dropout. The truth comes from the filter's own discrete model
// (truth_model.hpp), the measurements from tf::sensors with the ICM-42688 / RTK GNSS /
// BMP388 / magnetometer presets, and the filter's tuning is the same presets.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Cholesky>

#include "tf/estimation/onboard_estimator.hpp"
#include "truth_model.hpp"

namespace tf::estimation {
namespace {

using testing::TruthTick;

/// Wilson-Hilferty approximation of the chi-square quantile (accurate to < 1 % for the
/// hundreds of degrees of freedom used here).
double chi2_quantile(double dof, double z) {
  const double a = 2.0 / (9.0 * dof);
  return dof * std::pow(1.0 - a + z * std::sqrt(a), 3);
}
constexpr double kZ999 = 3.29;  // two-sided 99.9 %

NavState true_nav(const TruthTick& t, const sensors::SensorSuite& suite) {
  NavState x;
  x.position_ned_m = t.state.position_ned_m;
  x.velocity_ned_mps = t.state.velocity_ned_mps;
  x.R_ned_from_body = t.state.R_ned_from_body;
  x.gyro_bias_radps = suite.gyro_bias_radps();
  x.accel_bias_mps2 = suite.accel_bias_mps2();
  x.barometer_bias_m = suite.barometer_bias_m();
  return x;
}

struct Checkpoint {
  double nees_sum = 0.0;       ///< full 16-state NEES summed over runs
  double nees_pos_sum = 0.0;   ///< position block
  double pos_sigma_sum_m = 0.0;
  double pos_error_sum_m = 0.0;
};

struct Campaign {
  std::vector<Checkpoint> checkpoints;  ///< one per second
  std::array<double, 4> nis_sum{};      ///< per AidingKind
  std::array<double, 4> nis_dof{};
  std::array<int, 4> nis_count{};
  std::vector<ErrorVector> final_errors;
  std::vector<ErrorVector> final_sigmas;
  ErrorVector initial_sigma;
};

Campaign fly(int runs, double duration_s, const sensors::SensorSuiteParams& suite_params) {
  const double rate = suite_params.imu.sample_rate_hz;
  const auto ticks = static_cast<std::uint64_t>(duration_s * rate);
  const auto truth = testing::wander_truth(rate, ticks);
  Campaign c;
  c.checkpoints.resize(static_cast<std::size_t>(duration_s) + 1);
  c.initial_sigma = initial_covariance(suite_params, {}).diagonal().cwiseSqrt();
  for (int r = 0; r < runs; ++r) {
    OnboardEstimator est(suite_params, testing::kGravity_mps2, truth[0].state, truth[0].specific_force_body_mps2,
                         500 + static_cast<std::uint64_t>(r), 900 + static_cast<std::uint64_t>(r));
    auto record = [&](std::uint64_t k) {
      if (k % static_cast<std::uint64_t>(rate) != 0) return;
      const ErrorVector e = boxminus(true_nav(truth[k], est.sensors()), est.filter().state());
      const ErrorMatrix& P = est.filter().covariance();
      Checkpoint& cp = c.checkpoints[k / static_cast<std::uint64_t>(rate)];
      cp.nees_sum += e.dot(P.ldlt().solve(e));
      const Eigen::Vector3d ep = e.segment<3>(kIdxP);
      cp.nees_pos_sum += ep.dot(P.block<3, 3>(kIdxP, kIdxP).ldlt().solve(ep));
      cp.pos_sigma_sum_m += std::sqrt(P.block<3, 3>(kIdxP, kIdxP).trace());
      cp.pos_error_sum_m += ep.norm();
      if (k == ticks) {
        c.final_errors.push_back(e);
        c.final_sigmas.push_back(P.diagonal().cwiseSqrt());
      }
    };
    record(0);
    for (std::uint64_t k = 1; k <= ticks; ++k) {
      est.tick(truth[k].state, truth[k].specific_force_body_mps2);
      record(k);
    }
    for (std::size_t i = 0; i < 4; ++i) {
      c.nis_sum[i] += est.nis().nis_sum[i];
      c.nis_dof[i] += est.nis().dof_sum[i];
      c.nis_count[i] += static_cast<int>(est.nis().count[i]);
    }
  }
  return c;
}

TEST(EskfConsistency, NeesAndNisStayInsideChiSquareBoundsOverSeeds) {
  const int runs = 20;
  const Campaign c = fly(runs, 30.0, testing::test_suite());
  int outside = 0;
  for (std::size_t s = 0; s < c.checkpoints.size(); ++s) {
    const double dof = runs * kErrorDim;
    const double lo = chi2_quantile(dof, -kZ999), hi = chi2_quantile(dof, kZ999);
    const double nees = c.checkpoints[s].nees_sum;
    if (nees < lo || nees > hi) ++outside;
    EXPECT_LT(nees, 1.5 * hi) << "t = " << s << " s: mean NEES " << nees / runs;
  }
  // 31 checkpoints at 99.9 %: a consistent filter has essentially none outside; the
  // checkpoints are correlated in time, so allow two.
  EXPECT_LE(outside, 2);
  for (std::size_t i = 0; i < 4; ++i) {
    ASSERT_GT(c.nis_count[i], 0) << "kind " << i;
    const double lo = chi2_quantile(c.nis_dof[i], -kZ999), hi = chi2_quantile(c.nis_dof[i], kZ999);
    EXPECT_GT(c.nis_sum[i], lo) << "kind " << i << " mean NIS " << c.nis_sum[i] / c.nis_count[i];
    EXPECT_LT(c.nis_sum[i], hi) << "kind " << i << " mean NIS " << c.nis_sum[i] / c.nis_count[i];
  }
}

TEST(EskfConsistency, BiasesConvergeWhileTheVehicleManoeuvres) {
  const int runs = 10;
  const Campaign c = fly(runs, 30.0, testing::test_suite());
  for (int r = 0; r < runs; ++r) {
    const ErrorVector& e = c.final_errors[static_cast<std::size_t>(r)];
    const ErrorVector& sigma = c.final_sigmas[static_cast<std::size_t>(r)];
    for (int i = kIdxBg; i < kIdxBa + 3; ++i) {
      EXPECT_LT(std::abs(e(i)), 4.0 * sigma(i)) << "run " << r << " state " << i;
      // Learned: the uncertainty is a fraction of the turn-on spread.
      EXPECT_LT(sigma(i), 0.5 * c.initial_sigma(i)) << "run " << r << " state " << i;
    }
    EXPECT_LT(std::abs(e(kIdxBaro)), 4.0 * sigma(kIdxBaro));
    EXPECT_LT(sigma(kIdxBaro), 0.2 * c.initial_sigma(kIdxBaro));
  }
}

TEST(EskfConsistency, PositionDropoutGrowsTheCovarianceAndRecovers) {
  sensors::SensorSuiteParams suite = testing::test_suite();
  suite.position.dropouts = {{10.0, 15.0}};
  const int runs = 20;
  const Campaign c = fly(runs, 20.0, suite);
  const auto& cp = c.checkpoints;
  // The position uncertainty grows through the dropout and collapses after it.
  for (std::size_t s = 11; s <= 15; ++s) EXPECT_GT(cp[s].pos_sigma_sum_m, cp[s - 1].pos_sigma_sum_m) << s;
  EXPECT_GT(cp[15].pos_sigma_sum_m, 3.0 * cp[9].pos_sigma_sum_m);
  EXPECT_LT(cp[17].pos_sigma_sum_m, 1.5 * cp[9].pos_sigma_sum_m);
  EXPECT_LT(cp[17].pos_error_sum_m / runs, 0.03);
  // Throughout, the position error stays consistent with the covariance (3 dof per run).
  const double hi = chi2_quantile(3.0 * runs, kZ999);
  for (std::size_t s = 9; s <= 17; ++s) EXPECT_LT(cp[s].nees_pos_sum, hi) << "t = " << s << " s";
}

}  // namespace
}  // namespace tf::estimation
