// A fix that arrives late is fused at its sample tick: the estimate equals that of a
// filter that received every measurement on time, once both have seen the same set.
// Also: fixes older than the history are refused and counted, not fused at the wrong time.
#include <gtest/gtest.h>

#include "tf/estimation/onboard_estimator.hpp"
#include "truth_model.hpp"

namespace tf::estimation {
namespace {

TEST(EskfDelayedFusion, LateFixesGiveTheOnTimeEstimate) {
  sensors::SensorSuiteParams late = testing::test_suite();
  late.position.latency_s = 0.05;
  sensors::SensorSuiteParams on_time = late;
  on_time.position.latency_s = 0.0;
  const auto truth = testing::wander_truth(1000.0, 10000);
  OnboardEstimator a(on_time, testing::kGravity_mps2, truth[0].state, truth[0].specific_force_body_mps2, 3, 4);
  OnboardEstimator b(late, testing::kGravity_mps2, truth[0].state, truth[0].specific_force_body_mps2, 3, 4);
  int compared = 0;
  for (std::uint64_t k = 1; k < truth.size(); ++k) {
    a.tick(truth[k].state, truth[k].specific_force_body_mps2);
    b.tick(truth[k].state, truth[k].specific_force_body_mps2);
    // Fixes are sampled every 100 ticks and reach b 50 ticks later: from tick 100 j + 50
    // to 100 j + 99 both filters have fused the same measurements.
    if (k % 100 == 60) {
      const ErrorVector d = boxminus(a.filter().state(), b.filter().state());
      EXPECT_LT(d.cwiseAbs().maxCoeff(), 1e-12) << "tick " << k;
      EXPECT_LT((a.filter().covariance() - b.filter().covariance()).cwiseAbs().maxCoeff(), 1e-15) << "tick " << k;
      ++compared;
    }
    // In between, b has not seen the last fix yet and differs.
    if (k % 100 == 30 && k > 100) {
      EXPECT_GT(boxminus(a.filter().state(), b.filter().state()).segment<3>(kIdxP).norm(), 0.0) << "tick " << k;
    }
  }
  EXPECT_EQ(compared, 100);
  EXPECT_EQ(b.filter().counters().delayed_fused, 2u * 100u);  // position and velocity of each fix
  EXPECT_EQ(b.filter().counters().refused_too_old, 0u);
}

TEST(EskfDelayedFusion, FixesOlderThanTheHistoryAreRefusedAndCounted) {
  const sensors::SensorSuiteParams suite = testing::test_suite();
  EskfParams params = eskf_params_for(suite, testing::kGravity_mps2);
  params.history_ticks = 20;
  const ErrorMatrix P0 = initial_covariance(suite, {});
  ErrorStateKalmanFilter filter(params, NavState{}, P0, 0);
  sensors::ImuSample imu;
  imu.specific_force_body_mps2 = Eigen::Vector3d(0, 0, -testing::kGravity_mps2);
  for (std::uint64_t k = 0; k <= 100; ++k) {
    imu.tick = k;
    filter.add_imu(imu);
  }
  ASSERT_EQ(filter.tick(), 100u);
  sensors::AidingMeasurement z;
  z.kind = sensors::AidingKind::kPositionNed;
  z.noise_std = Eigen::Vector3d::Constant(0.01);
  z.sample_tick = 50;
  const NavState before = filter.state();
  EXPECT_EQ(filter.update(z), UpdateOutcome::kTooOld);
  EXPECT_EQ(boxminus(filter.state(), before).norm(), 0.0);
  z.sample_tick = 101;
  EXPECT_EQ(filter.update(z), UpdateOutcome::kInFuture);
  z.sample_tick = 85;
  EXPECT_EQ(filter.update(z), UpdateOutcome::kFused);
  EXPECT_EQ(filter.counters().refused_too_old, 1u);
  EXPECT_EQ(filter.counters().refused_in_future, 1u);
  EXPECT_EQ(filter.counters().delayed_fused, 1u);
}

}  // namespace
}  // namespace tf::estimation
