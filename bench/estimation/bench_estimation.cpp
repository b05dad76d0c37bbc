// Cost of the onboard estimator (libs/estimation), per IMU tick and per control period.
//   BM_EskfPropagate      one IMU propagation (16-state covariance), no aiding
//   BM_OnboardTick        one tick of OnboardEstimator: sensors sampled, propagation, and
//                         the aiding of that tick; RTK fixes arrive 50 ms late and are
//                         fused by going back and re-propagating, so the mean includes
//                         that replay
// The counter cpu_share is the mean tick cost times the IMU rate: the fraction of one core
// the estimator takes, which is also its share of every control period (a period of T_s
// holds T_s f_imu ticks), whatever T_s. Google Benchmark prints an inverted rate in its
// time format: "5.9ms" reads 0.0059, i.e. 0.59 %.
// Run: bench_estimation --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "tf/estimation/onboard_estimator.hpp"

namespace {

using namespace tf;

sensors::SensorSuiteParams suite() {
  return sensors::outdoor_rtk_suite();
}

/// A slow circle at 5 m, level, for the sensors to sample.
dynamics::RigidBodyState truth_at(double t, Eigen::Vector3d& specific_force) {
  dynamics::RigidBodyState s;
  s.position_ned_m = Eigen::Vector3d(std::cos(0.5 * t), std::sin(0.5 * t), -5.0);
  s.velocity_ned_mps = Eigen::Vector3d(-0.5 * std::sin(0.5 * t), 0.5 * std::cos(0.5 * t), 0.0);
  const Eigen::Vector3d a(-0.25 * std::cos(0.5 * t), -0.25 * std::sin(0.5 * t), 0.0);
  specific_force = a - Eigen::Vector3d(0, 0, 9.81);
  return s;
}

void BM_EskfPropagate(benchmark::State& state) {
  const auto p = suite();
  estimation::ErrorStateKalmanFilter filter(estimation::eskf_params_for(p, 9.81), estimation::NavState{},
                                            estimation::initial_covariance(p, {}), 0);
  sensors::ImuSample imu;
  imu.specific_force_body_mps2 = Eigen::Vector3d(0.01, -0.02, -9.81);
  imu.angular_velocity_body_radps = Eigen::Vector3d(0.01, 0.02, -0.01);
  std::uint64_t k = 0;
  for (auto _ : state) {
    imu.tick = k++;
    filter.add_imu(imu);
    benchmark::DoNotOptimize(filter.covariance().data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EskfPropagate);

void BM_OnboardTick(benchmark::State& state) {
  const auto p = suite();
  Eigen::Vector3d f;
  const auto x0 = truth_at(0.0, f);
  estimation::OnboardEstimator est(p, 9.81, x0, f, 1, 2);
  std::uint64_t k = 0;
  for (auto _ : state) {
    ++k;
    const auto x = truth_at(static_cast<double>(k) * 1e-3, f);
    est.tick(x, f);
    benchmark::DoNotOptimize(est.filter().state());
  }
  state.SetItemsProcessed(state.iterations());
  // Rate + invert gives time / value = (seconds per tick) * f_imu.
  state.counters["cpu_share"] =
      benchmark::Counter(static_cast<double>(state.iterations()) / p.imu.sample_rate_hz,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_OnboardTick);

}  // namespace

BENCHMARK_MAIN();
