// Throughput of the plant. Reported as items_per_second = physics steps per second
// (and derivative evaluations per second for the vector field alone).
// Run: bench_dynamics --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>

#include "tf/dynamics/mixer.hpp"
#include "tf/dynamics/plant.hpp"
#include "tf/dynamics/plant_model.hpp"
#include "tf/dynamics/presets.hpp"

namespace {

using tf::dynamics::DisturbanceInput;
using tf::dynamics::Plant;
using tf::dynamics::RigidBodyState;
using tf::dynamics::RotorSpeeds;

/// AirSim quad (motor lag and all drag terms on) flying in wind, commands varying every
/// control period so the motor lag is always active.
void BM_PlantPhysicsSteps(benchmark::State& state) {
  const double control_period_s = static_cast<double>(state.range(0)) * 1e-3;
  const tf::dynamics::VehicleParams vehicle = tf::dynamics::presets::airsim_quad();
  RigidBodyState x0;
  x0.position_ned_m = Eigen::Vector3d(0.0, 0.0, -1e6);  // never reaches the ground
  x0.angular_velocity_body_radps = Eigen::Vector3d(0.1, -0.2, 0.05);
  Plant plant(vehicle, x0);
  const RotorSpeeds hover = tf::dynamics::hover_rotor_speeds(vehicle, vehicle.mass_kg);
  DisturbanceInput d;
  d.wind_velocity_ned_mps = Eigen::Vector3d(3.0, 1.0, 0.0);
  d.force_ned_N = Eigen::Vector3d(0.2, 0.1, 0.0);
  std::uint64_t k = 0;
  const std::uint64_t start_steps = plant.physics_step_count();
  for (auto _ : state) {
    const double wobble = 5.0 * std::sin(0.01 * static_cast<double>(k++));
    const RotorSpeeds cmd{hover[0] + wobble, hover[1] - wobble, hover[2] + wobble, hover[3] - wobble};
    plant.step(control_period_s, cmd, d);
    benchmark::DoNotOptimize(plant.state());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(plant.physics_step_count() - start_steps));
  state.counters["physics_steps_per_s"] = benchmark::Counter(
      static_cast<double>(plant.physics_step_count() - start_steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantPhysicsSteps)->Arg(1)->Arg(10)->Arg(20)->ArgName("control_period_ms");

void BM_PlantDerivative(benchmark::State& state) {
  const tf::dynamics::VehicleParams vehicle = tf::dynamics::presets::airsim_quad();
  const tf::dynamics::Mixer mixer(vehicle);
  const auto mass = tf::dynamics::MassProperties::from(vehicle.mass_kg, vehicle.inertia_kgm2);
  RigidBodyState x;
  x.velocity_ned_mps = Eigen::Vector3d(3.0, -1.0, 0.5);
  x.angular_velocity_body_radps = Eigen::Vector3d(0.4, -0.7, 0.9);
  DisturbanceInput d;
  d.wind_velocity_ned_mps = Eigen::Vector3d(1.0, 2.0, 0.0);
  RotorSpeeds w{600.0, 610.0, 620.0, 590.0};
  for (auto _ : state) {
    benchmark::DoNotOptimize(w);
    benchmark::DoNotOptimize(tf::dynamics::plant_derivative(vehicle, mixer, mass, x, w, d));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PlantDerivative);

}  // namespace

BENCHMARK_MAIN();
