// What checking an external setpoint costs per control step, against the control step
// itself (one core, one process). Each iteration of the setpoint benchmarks is what the
// controller service does per received setpoint and per state: ExternalReference::offer
// (stamp, message and envelope checks, decode) and reference() (shaping); the control
// step is a nominal-law update plus allocation (bench_control has the other laws).
#include <benchmark/benchmark.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tf/bridge/reference.hpp"
#include "tf/control/allocation.hpp"
#include "tf/control/nominal_geometric_controller.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/dynamics/presets.hpp"
#include "tf/sim/external_reference.hpp"
#include "tf/trajectory/sinusoidal.hpp"

namespace {

using namespace tf;
constexpr double kPeriod_s = 0.002;
constexpr int kSamples = 1024;

std::vector<trustfly_ReferenceSetpoint> figure_eight_setpoints() {
  const trajectory::SinusoidalTrajectory fig8 = trajectory::make_thesis_ch4_figure_eight();
  std::vector<trustfly_ReferenceSetpoint> out;
  for (int k = 0; k < kSamples; ++k) {
    const double t = kPeriod_s * k;
    out.push_back(bridge::to_message(bridge::Stamp{1, static_cast<std::uint64_t>(k), t, 0}, fig8.sample(t)));
  }
  return out;
}

control::ReferenceEnvelopeParams roomy_envelope() {
  control::ReferenceEnvelopeParams e;
  e.flight_volume_min_ned_m = Eigen::Vector3d(-20, -20, -20);
  e.flight_volume_max_ned_m = Eigen::Vector3d(20, 20, 0);
  // The thesis figure-8 (Ch. 4) is aggressive: every sample must pass for the valid case.
  e.speed_max_mps = 50.0;
  e.acceleration_max_mps2 = 100.0;
  e.jerk_max_mps3 = 1e4;
  e.snap_max_mps4 = 1e6;
  e.yaw_rate_max_radps = 50.0;
  e.yaw_acceleration_max_radps2 = 1e4;
  return e;
}

void run_setpoints(benchmark::State& bench, const std::vector<trustfly_ReferenceSetpoint>& setpoints) {
  sim::ExternalReference external(roomy_envelope(), 1, kPeriod_s);
  const dynamics::RigidBodyState measured;
  trajectory::ReferencePoint flown;
  std::uint64_t step = 0;
  for (auto _ : bench) {
    trustfly_ReferenceSetpoint m = setpoints[step % kSamples];
    m.step = step;  // always fresh and in order
    const control::SetpointVerdict v = external.offer(bridge::received_setpoint(m), step, kPeriod_s * static_cast<double>(step), flown);
    const trajectory::ReferencePoint* r = external.reference(kPeriod_s * static_cast<double>(step), measured);
    benchmark::DoNotOptimize(v);
    benchmark::DoNotOptimize(r);
    ++step;
  }
  bench.SetItemsProcessed(bench.iterations());
  const auto& c = external.counters();
  bench.counters["refused_fraction"] = static_cast<double>(c.rejected) / static_cast<double>(c.rejected + c.accepted);
}

void BM_SetpointCheckValid(benchmark::State& bench) { run_setpoints(bench, figure_eight_setpoints()); }
BENCHMARK(BM_SetpointCheckValid);

void BM_SetpointCheckNaN(benchmark::State& bench) {
  // Refused at the message check (the cheapest way out, for a flood).
  auto setpoints = figure_eight_setpoints();
  for (auto& m : setpoints) m.acceleration_ned_mps2[2] = std::numeric_limits<double>::quiet_NaN();
  run_setpoints(bench, setpoints);
}
BENCHMARK(BM_SetpointCheckNaN);

void BM_SetpointCheckOutsideVolume(benchmark::State& bench) {
  // Refused by the envelope, after every finite check and the decode.
  auto setpoints = figure_eight_setpoints();
  for (auto& m : setpoints) m.position_ned_m[0] = 1e6;
  run_setpoints(bench, setpoints);
}
BENCHMARK(BM_SetpointCheckOutsideVolume);

void BM_ControlStepNominal(benchmark::State& bench) {
  // The step the check is measured against: the nominal law (5.6-5.9) and allocation.
  const auto setpoints = figure_eight_setpoints();
  std::vector<trajectory::ReferencePoint> refs;
  for (const auto& m : setpoints) refs.push_back(bridge::reference_point(m));
  control::NominalGeometricController law(control::NominalGeometricParams::thesis_ch5());
  const dynamics::VehicleParams vehicle = dynamics::presets::thesis_ch5();
  const dynamics::Mixer mixer(vehicle);
  control::PriorityAllocator allocator(mixer, vehicle.rotor.min_speed_radps, vehicle.rotor.max_speed_radps);
  dynamics::RigidBodyState x;
  x.position_ned_m = Eigen::Vector3d(8.0, 0.0, -4.0);
  std::size_t k = 0;
  for (auto _ : bench) {
    const dynamics::ThrustTorque u = law.update(x, refs[k % kSamples], kPeriod_s);
    const auto allocation = allocator.allocate(u);
    benchmark::DoNotOptimize(allocation);
    ++k;
  }
  bench.SetItemsProcessed(bench.iterations());
}
BENCHMARK(BM_ControlStepNominal);

}  // namespace

BENCHMARK_MAIN();
