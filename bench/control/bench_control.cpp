// Throughput of the control laws and the allocation (one core, one process).
// items_per_second is controller updates per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "tf/control/adaptive_geometric_controller.hpp"
#include "tf/control/allocation.hpp"
#include "tf/control/nominal_geometric_controller.hpp"
#include "tf/dynamics/presets.hpp"
#include "tf/math/so3.hpp"
#include "tf/trajectory/minimum_snap.hpp"
#include "tf/trajectory/sinusoidal.hpp"

namespace {

using namespace tf;
using Vec3 = Eigen::Vector3d;

/// A slowly varying state so every update does real work (no constant folding).
dynamics::RigidBodyState state_at(int k) {
  const double t = 0.002 * k;
  dynamics::RigidBodyState x;
  x.position_ned_m = Vec3(std::cos(0.35 * t), std::sin(0.7 * t), -4.0 + 0.01 * std::sin(t));
  x.velocity_ned_mps = Vec3(0.1 * std::sin(t), 0.2, -0.05);
  x.R_ned_from_body = math::so3_exp(Vec3(0.1 * std::sin(t), -0.05, 0.2 * std::cos(t)));
  x.angular_velocity_body_radps = Vec3(0.3 * std::cos(t), -0.2, 0.1);
  return x;
}

template <typename Controller>
void run_updates(benchmark::State& bench, Controller& controller) {
  const trajectory::SinusoidalTrajectory fig8 = trajectory::make_thesis_ch4_figure_eight();
  constexpr int kStates = 1024;
  std::vector<dynamics::RigidBodyState> states;
  std::vector<trajectory::ReferencePoint> refs;
  for (int k = 0; k < kStates; ++k) {
    states.push_back(state_at(k));
    refs.push_back(fig8.sample(0.002 * k));
  }
  int k = 0;
  for (auto _ : bench) {
    const dynamics::ThrustTorque u = controller.update(states[static_cast<std::size_t>(k)],
                                                       refs[static_cast<std::size_t>(k)], 0.002);
    benchmark::DoNotOptimize(u);
    k = (k + 1) % kStates;
  }
  bench.SetItemsProcessed(bench.iterations());
}

void BM_AdaptiveGeometricUpdate(benchmark::State& bench) {
  control::AdaptiveGeometricController c(control::AdaptiveGeometricParams::thesis_parrot_mini());
  run_updates(bench, c);
}
BENCHMARK(BM_AdaptiveGeometricUpdate);

void BM_LogMapUpdate(benchmark::State& bench) {
  control::AdaptiveGeometricController c(
      control::AdaptiveGeometricParams::thesis_parrot_mini().without_adaptation());
  run_updates(bench, c);
}
BENCHMARK(BM_LogMapUpdate);

void BM_NominalGeometricUpdate(benchmark::State& bench) {
  control::NominalGeometricController c(control::NominalGeometricParams::thesis_ch5());
  run_updates(bench, c);
}
BENCHMARK(BM_NominalGeometricUpdate);

void BM_PriorityAllocation(benchmark::State& bench) {
  const dynamics::VehicleParams v = dynamics::presets::parrot_mini();
  const control::PriorityAllocator allocator(dynamics::Mixer(v), v.rotor.min_speed_radps, v.rotor.max_speed_radps);
  int k = 0;
  for (auto _ : bench) {
    dynamics::ThrustTorque cmd;
    cmd.thrust_N = 0.6 + 0.3 * std::sin(0.01 * k);
    cmd.torque_body_Nm = Vec3(0.01 * std::cos(0.013 * k), -0.008, 0.002 * std::sin(0.007 * k));
    benchmark::DoNotOptimize(allocator.allocate(cmd));
    ++k;
  }
  bench.SetItemsProcessed(bench.iterations());
}
BENCHMARK(BM_PriorityAllocation);

void BM_MinimumSnapSample(benchmark::State& bench) {
  trajectory::MinimumSnapParams p;
  for (int i = 0; i < 20; ++i) {
    p.waypoints.push_back({Vec3(std::cos(0.7 * i) * 5.0, std::sin(0.9 * i) * 5.0, -3.0 - 0.1 * i), 0.1 * i});
  }
  const trajectory::MinimumSnapTrajectory traj(p);
  double t = 0.0;
  for (auto _ : bench) {
    benchmark::DoNotOptimize(traj.sample(t));
    t += 0.001;
    if (t > traj.duration_s()) t = 0.0;
  }
  bench.SetItemsProcessed(bench.iterations());
}
BENCHMARK(BM_MinimumSnapSample);

}  // namespace

BENCHMARK_MAIN();
