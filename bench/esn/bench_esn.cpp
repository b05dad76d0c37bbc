// Learner step time: reservoir update + label + buffer push + exact ridge retrain
// (Algorithm 2, one sample), in steady state (buffer full, retraining every step).
//
// Goals: Table 5.1 (5 x 20 units, F = 101) with N_b = 20: median <= 20 us on one core;
// 1000 units with a 200-sample window: <= 1 ms per step (retrained every step at 1 kHz).
//
// Each benchmark times every step individually and reports p50 / p99 / max (us) as
// counters, next to Google Benchmark's mean. Run with e.g.
//   bench_esn --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "tf/esn/compensator.hpp"
#include "tf/esn/learner.hpp"

namespace {

using tf::esn::AppliedWrench;
using tf::esn::Learner;
using tf::esn::LearnerConfig;
using tf::esn::StateSample;

/// A smooth, turning flight (states and wrenches) to feed the learner; the label
/// content does not change the cost, the solve is the same for any data.
struct Stream {
  std::vector<StateSample> states;
  std::vector<AppliedWrench> wrenches;
};

Stream make_stream(int samples) {
  Stream s;
  for (int k = 0; k < samples; ++k) {
    const double t = 0.02 * k;
    StateSample x;
    x.step = static_cast<std::uint64_t>(k);
    x.position_ned_m = Eigen::Vector3d(std::cos(0.5 * t), std::sin(t), -5.0 + 0.1 * std::sin(0.3 * t));
    x.velocity_ned_mps = Eigen::Vector3d(-0.5 * std::sin(0.5 * t), std::cos(t), 0.03 * std::cos(0.3 * t));
    const double roll = 0.1 * std::sin(1.3 * t);
    const double pitch = 0.1 * std::cos(0.7 * t);
    x.R_ned_from_body = (Eigen::AngleAxisd(0.2 * t, Eigen::Vector3d::UnitZ()) *
                         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
    x.angular_velocity_body_radps = Eigen::Vector3d(0.13 * std::cos(1.3 * t), -0.07 * std::sin(0.7 * t), 0.2);
    s.states.push_back(x);
    AppliedWrench w;
    w.thrust_N = 29.0 + std::sin(2.0 * t);
    w.torque_body_Nm = Eigen::Vector3d(0.1 * std::sin(3.0 * t), 0.1 * std::cos(2.0 * t), 0.01);
    s.wrenches.push_back(w);
  }
  return s;
}

double percentile(std::vector<double>& v, double q) {
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
  return v[i];
}

void report_percentiles(benchmark::State& state, std::vector<double>& times_us) {
  if (times_us.empty()) {
    return;
  }
  state.counters["p50_us"] = percentile(times_us, 0.50);
  state.counters["p99_us"] = percentile(times_us, 0.99);
  state.counters["max_us"] = *std::max_element(times_us.begin(), times_us.end());
}

LearnerConfig config_for(int layers, int units_per_layer, int window) {
  LearnerConfig c;
  c.model.mass_kg = 2.95;
  c.model.inertia_kgm2 = Eigen::Vector3d(0.5, 0.5, 0.5).asDiagonal();
  c.reservoir.layer_count = layers;
  c.reservoir.units_per_layer = units_per_layer;
  c.readout.window_samples = window;
  return c;
}

/// range(0) = total reservoir units (5 layers), range(1) = window N_b.
void BM_LearnerStep(benchmark::State& state) {
  const int units = static_cast<int>(state.range(0));
  const int window = static_cast<int>(state.range(1));
  const LearnerConfig config = config_for(5, units / 5, window);
  const Stream stream = make_stream(4096);
  Learner learner(config);
  std::uint64_t step = 0;
  const auto feed = [&]() -> const tf::esn::LearnerStepResult& {
    const std::size_t i = step % stream.states.size();
    StateSample s = stream.states[i];
    s.step = step++;
    return learner.step(s, stream.wrenches[(i + stream.states.size() - 1) % stream.states.size()]);
  };
  // Warm up to the steady state: buffer full, retraining every step.
  while (!learner.has_readout()) {
    feed();
  }
  for (int i = 0; i < 50; ++i) {
    feed();
  }
  std::vector<double> times_us;
  times_us.reserve(1 << 20);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto& r = feed();
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(r.prediction.data());
    if (!r.trained) {
      state.SkipWithError("learner did not retrain in steady state");
      break;
    }
    if (times_us.size() < times_us.capacity()) {
      times_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  report_percentiles(state, times_us);
  state.counters["features"] = learner.feature_count();
  state.counters["dual_form"] = learner.readout().form() == tf::esn::RidgeForm::kDual ? 1 : 0;
  state.counters["cond"] = learner.last_train_report().condition_number;
}

/// Table 5.1 with N_b = 20: the headline number.
BENCHMARK(BM_LearnerStep)->Name("LearnerStep/Table5.1/Nb20")->Args({100, 20})->Unit(benchmark::kMicrosecond);

/// Step time against reservoir size (N_l = 5) and window.
BENCHMARK(BM_LearnerStep)
    ->Name("LearnerStep/units_window")
    ->ArgsProduct({{100, 200, 500, 1000}, {20, 50, 200}})
    ->Unit(benchmark::kMicrosecond);

/// The compensator's step (reservoir update + 6 x F prediction) for Table 5.1.
void BM_CompensatorStep(benchmark::State& state) {
  const int units = static_cast<int>(state.range(0));
  const LearnerConfig config = config_for(5, units / 5, 20);
  tf::esn::Compensator compensator(config.reservoir);
  const std::vector<double> weights(static_cast<std::size_t>(6 * compensator.reservoir().feature_count()), 0.01);
  compensator.load_weights(weights, 1, 0);
  const Stream stream = make_stream(4096);
  std::uint64_t step = 0;
  std::vector<double> times_us;
  times_us.reserve(1 << 20);
  for (auto _ : state) {
    StateSample s = stream.states[step % stream.states.size()];
    s.step = step++;
    const auto t0 = std::chrono::steady_clock::now();
    const auto& out = compensator.step(s);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out.force_ned_N.data());
    if (times_us.size() < times_us.capacity()) {
      times_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
  }
  report_percentiles(state, times_us);
}
BENCHMARK(BM_CompensatorStep)->Name("CompensatorStep/units")->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
