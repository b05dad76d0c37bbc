// The learning controller (thesis 5.10-5.12, Algorithm 2) in closed loop on Table 5.2
// scenario A (configs/scenarios/thesis-5.6.3.yaml): it removes most of the nominal law's
// error; bad snapshots are refused, counted and never change the flight; the
// compensation stays inside its envelope; the step does not allocate; runs are
// deterministic per seed.
//
// This file includes tests/support/heap_counter.hpp, which replaces the global
// allocation functions, so it must stay the only file of sim_test that does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <vector>

#include "sim_test_support.hpp"
#include "tf/control/allocation.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/scenario/esn_loader.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/learning_controller.hpp"
#include "tf/sim/roles.hpp"
// Last: its replacement functions must follow every system declaration of them.
#include "../support/heap_counter.hpp"

namespace {
namespace heap = tf::testing::heap;
// Every allocation through either path (operator new also goes through malloc).
long allocations() { return heap::new_calls + heap::malloc_calls; }
}  // namespace

namespace tf::sim {
namespace {

ScenarioSpec scenario_a(double duration_s) {
  auto spec = test::load_shipped_scenario("thesis-5.6.3");
  spec.duration_s = duration_s;
  return spec;
}

std::unique_ptr<LearningController> make_esn(const ScenarioSpec& spec, std::uint64_t run_seed) {
  auto made = spec.controllers.make_for_run("esn", ControllerContext{run_seed, spec.control_period_s});
  auto* learning = dynamic_cast<LearningController*>(made.get());
  EXPECT_NE(learning, nullptr);
  made.release();
  return std::unique_ptr<LearningController>(learning);
}

// The shipped scenario's ESN settings with the run's seed, ready to be modified.
LearningControllerParams shipped_params(const ScenarioSpec& spec, std::uint64_t run_seed) {
  return make_esn(spec, run_seed)->params();
}

// Scenario A flown step by step with a controller the test holds on to (ControllerRole
// owns its controller; here the test needs to offer snapshots in between).
class Flight {
 public:
  Flight(const ScenarioSpec& spec, std::unique_ptr<LearningController> controller, std::uint64_t run_seed)
      : spec_(spec), plant_(spec, run_seed), disturbance_(spec, run_seed), mixer_(spec.vehicle),
        allocator_(mixer_, spec.vehicle.rotor.min_speed_radps, spec.vehicle.rotor.max_speed_radps),
        controller_(std::move(controller)) {}

  /// One control step; returns the command. Counts allocations of the controller step
  /// (update + record_applied) when `count` is set.
  dynamics::ThrustTorque step(bool count = false) {
    const double t = plant_.time_s();
    const auto& wrench = disturbance_.compute(t, plant_.truth());
    const auto reference = spec_.trajectory->sample(t);
    heap::counting = count;
    const double dt_s = first_ ? 0.0 : spec_.control_period_s;
    const dynamics::ThrustTorque command = controller_->update(plant_.measured(), reference, dt_s);
    const control::AllocationResult allocation = allocator_.allocate(command);
    controller_->record_applied(allocation.achieved);
    heap::counting = false;
    first_ = false;
    plant_.advance(allocation.rotor_speed_radps, wrench.total);
    return command;
  }

  LearningController& controller() { return *controller_; }
  const PlantRole& plant() const { return plant_; }

 private:
  ScenarioSpec spec_;
  PlantRole plant_;
  DisturbanceRole disturbance_;
  dynamics::Mixer mixer_;
  control::PriorityAllocator allocator_;
  std::unique_ptr<LearningController> controller_;
  bool first_ = true;
};

bool same_bits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), 3 * sizeof(double)) == 0;
}
bool same_command(const dynamics::ThrustTorque& a, const dynamics::ThrustTorque& b) {
  return std::memcmp(&a.thrust_N, &b.thrust_N, sizeof(double)) == 0 && same_bits(a.torque_body_Nm, b.torque_body_Nm);
}

// --- closed-loop performance ---------------------------------------------------------

TEST(LearningController, ReducesScenarioAErrorFiveFoldInXAndY) {
  const auto spec = scenario_a(10.0);  // the first half of the 20 s run
  const auto nominal = run_embedded(spec, "nominal", spec.seed);
  ASSERT_TRUE(nominal.metrics.finite);
  for (std::uint64_t seed = spec.seed; seed < spec.seed + 3; ++seed) {
    const auto esn = run_embedded(spec, "esn", seed);
    ASSERT_TRUE(esn.metrics.finite) << "seed " << seed;
    for (std::size_t axis = 0; axis < 2; ++axis) {
      EXPECT_LT(5.0 * esn.metrics.mae_m[axis], nominal.metrics.mae_m[axis]) << "seed " << seed << " axis " << axis;
    }
    // Altitude: at least no worse than the nominal law.
    EXPECT_LT(esn.metrics.mae_m[2], nominal.metrics.mae_m[2]) << "seed " << seed;
    // Once converged (last 4 s) the compensation in use matches the true constant force:
    // 0.05 N mean absolute error per axis (of 5 / 3 / 0 N), 0.5 N at worst.
    Eigen::Vector3d abs_sum = Eigen::Vector3d::Zero(), worst = Eigen::Vector3d::Zero();
    int n = 0;
    for (const auto& row : esn.rows) {
      if (row.time_s < 6.0 || row.step + 1 >= esn.rows.size()) continue;
      const Eigen::Vector3d e = (row.compensation_force_ned_N - row.disturbance.force_ned_N).cwiseAbs();
      abs_sum += e;
      worst = worst.cwiseMax(e);
      ++n;
    }
    ASSERT_GT(n, 150);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(abs_sum[i] / n, 0.05) << "seed " << seed << " axis " << i;
      EXPECT_LT(worst[i], 0.5) << "seed " << seed << " axis " << i;
    }
  }
}

TEST(LearningController, SynchronousModeUsesWeightsTrainedThroughThePreviousStep) {
  const auto spec = scenario_a(2.0);
  Flight flight(spec, make_esn(spec, 5), 5);
  std::uint64_t compensated_steps = 0;
  for (int k = 0; k < 100; ++k) {
    flight.step();
    const auto& s = flight.controller().learning_status();
    ASSERT_EQ(s.step, static_cast<std::uint64_t>(k));
    if (!s.compensating) continue;
    ++compensated_steps;
    EXPECT_EQ(s.applied_trained_through_step + 1, s.step);
    EXPECT_EQ(s.applied_version, s.learner_version);
    // The compensator (own reservoir, same inputs) reproduces the learner's prediction.
    EXPECT_TRUE(same_bits(s.estimate.force_ned_N, s.prediction.head<3>())) << "step " << k;
    EXPECT_TRUE(same_bits(s.estimate.torque_body_Nm, s.prediction.tail<3>())) << "step " << k;
  }
  const auto& s = flight.controller().learning_status();
  EXPECT_GT(compensated_steps, 80u);
  EXPECT_EQ(s.snapshots_applied, s.learner_version);
  EXPECT_EQ(s.snapshots_rejected, 0u);
}

// --- snapshot validation -------------------------------------------------------------

struct BadSnapshot {
  const char* name;
  esn::SnapshotDecision expected;
  void (*spoil)(esn::SnapshotView& view, std::vector<double>& weights, std::uint64_t next_step);
};

TEST(LearningController, RefusedSnapshotsAreCountedAndNeverChangeTheFlight) {
  const BadSnapshot cases[] = {
      {"wrong fingerprint", esn::SnapshotDecision::kWrongFingerprint,
       [](esn::SnapshotView& v, std::vector<double>&, std::uint64_t) { v.reservoir_fingerprint ^= 1; }},
      {"NaN weight", esn::SnapshotDecision::kNonFiniteWeight,
       [](esn::SnapshotView&, std::vector<double>& w, std::uint64_t) { w[17] = std::nan(""); }},
      {"stale", esn::SnapshotDecision::kStale,
       [](esn::SnapshotView& v, std::vector<double>&, std::uint64_t next) { v.trained_through_step = next - 7; }},
      {"oversized", esn::SnapshotDecision::kNormTooLarge,
       [](esn::SnapshotView&, std::vector<double>& w, std::uint64_t) {
         for (auto& x : w) x *= 1e5;
       }},
      {"not newer", esn::SnapshotDecision::kNotNewer,
       [](esn::SnapshotView& v, std::vector<double>&, std::uint64_t) { v.version -= 1; }},
  };
  const auto spec = scenario_a(4.0);
  for (const auto& bad : cases) {
    // Twin flights; only `spoiled` is offered the bad snapshot.
    Flight reference(spec, make_esn(spec, 11), 11);
    Flight spoiled(spec, make_esn(spec, 11), 11);
    for (int k = 0; k < 60; ++k) ASSERT_TRUE(same_command(reference.step(), spoiled.step()));

    // Different weights than the ones in use (scaled by 3), a newer version, fresh.
    const auto& learner = spoiled.controller().learner();
    std::vector<double> weights(learner.weights_rowmajor().begin(), learner.weights_rowmajor().end());
    for (auto& x : weights) x *= 3.0;
    const std::uint64_t next_step = spoiled.controller().learning_status().step + 1;
    esn::SnapshotView view;
    view.version = learner.version() + 1;
    view.trained_through_step = next_step - 1;
    view.reservoir_fingerprint = learner.fingerprint();
    view.feature_count = static_cast<std::uint32_t>(learner.feature_count());
    view.output_count = 6;
    bad.spoil(view, weights, next_step);
    view.weights_rowmajor = weights;

    const auto before = spoiled.controller().compensator().weights();
    const auto verdict = spoiled.controller().offer_snapshot(view);
    EXPECT_EQ(verdict.decision, bad.expected) << bad.name << ": " << verdict.reason();
    const auto& s = spoiled.controller().learning_status();
    EXPECT_EQ(s.snapshots_rejected, 1u) << bad.name;
    EXPECT_EQ(s.last_reject, bad.expected) << bad.name;
    EXPECT_STREQ(s.last_reject_reason(), esn::to_string(bad.expected)) << bad.name;
    EXPECT_EQ(s.last_reject_step, next_step) << bad.name;
    EXPECT_TRUE(spoiled.controller().compensator().weights() == before) << bad.name;

    // The rest of the flight is bit for bit the one without the bad snapshot.
    for (int k = 0; k < 100; ++k) {
      ASSERT_TRUE(same_command(reference.step(), spoiled.step())) << bad.name << " step " << k;
      const auto& a = reference.controller().learning_status();
      const auto& b = spoiled.controller().learning_status();
      ASSERT_TRUE(same_bits(a.compensation.force_ned_N, b.compensation.force_ned_N)) << bad.name;
      ASSERT_TRUE(same_bits(a.compensation.torque_body_Nm, b.compensation.torque_body_Nm)) << bad.name;
      ASSERT_EQ(a.applied_version, b.applied_version) << bad.name;
    }
    EXPECT_EQ(spoiled.controller().learning_status().snapshots_rejected, 1u) << bad.name;
  }
}

TEST(LearningController, EveryRejectedReadoutLeavesTheNominalFlightUnchanged) {
  // A norm limit no trained readout meets: every snapshot is refused, and the run is the
  // nominal one bit for bit.
  auto spec = scenario_a(3.0);
  const auto nominal = run_embedded(spec, "nominal", spec.seed);
  auto params = shipped_params(spec, spec.seed);
  params.max_weight_norm = 1e-9;
  const auto make = spec.controllers.make;
  spec.controllers.make_for_run = [&](const std::string&, const ControllerContext&) {
    return std::unique_ptr<control::Controller>(std::make_unique<LearningController>(make("nominal"), params));
  };
  const auto esn = run_embedded(spec, "esn", spec.seed);
  std::string difference;
  EXPECT_TRUE(identical(nominal.rows, esn.rows, &difference)) << difference;
  for (const auto& row : esn.rows) {
    ASSERT_EQ(row.esn_version, 0u);
    ASSERT_TRUE(row.compensation_force_ned_N.isZero(0.0));
  }
  // The learner kept training and every readout was refused: the counts, through a
  // flight of our own (run_embedded does not keep its controller).
  Flight flight(spec, std::make_unique<LearningController>(make("nominal"), params), spec.seed);
  for (int k = 0; k < 150; ++k) flight.step();
  const auto& s = flight.controller().learning_status();
  EXPECT_GT(s.learner_version, 100u);
  EXPECT_EQ(s.snapshots_rejected, s.learner_version);
  EXPECT_EQ(s.snapshots_applied, 0u);
  EXPECT_EQ(s.last_reject, esn::SnapshotDecision::kNormTooLarge);
  EXPECT_FALSE(s.compensating);
}

// --- envelope ------------------------------------------------------------------------

TEST(LearningController, CompensationIsClippedToTheEnvelope) {
  auto spec = scenario_a(3.0);
  auto params = shipped_params(spec, spec.seed);
  // The true force is [5, 3, 0] N and the torque 2 sin(2 pi t) N m: clip below both.
  params.force_envelope_N = {1.0, 0.5, 0.0};
  params.torque_envelope_Nm = {0.3, 0.3, 0.0};
  const auto make = spec.controllers.make;
  spec.controllers.make_for_run = [&](const std::string&, const ControllerContext&) {
    return std::unique_ptr<control::Controller>(std::make_unique<LearningController>(make("nominal"), params));
  };
  const auto run = run_embedded(spec, "esn", spec.seed);
  bool force_at_limit = false, torque_at_limit = false, prediction_beyond = false;
  for (const auto& r : run.rows) {
    for (int i = 0; i < 3; ++i) {
      ASSERT_LE(std::abs(r.compensation_force_ned_N[i]), params.force_envelope_N[i]) << "step " << r.step;
      ASSERT_LE(std::abs(r.compensation_torque_body_Nm[i]), params.torque_envelope_Nm[i]) << "step " << r.step;
    }
    force_at_limit = force_at_limit || r.compensation_force_ned_N[0] == 1.0;
    torque_at_limit = torque_at_limit || std::abs(r.compensation_torque_body_Nm[0]) == 0.3;
    prediction_beyond = prediction_beyond || r.esn_prediction_force_ned_N[0] > 4.0;
  }
  EXPECT_TRUE(force_at_limit);
  EXPECT_TRUE(torque_at_limit);
  EXPECT_TRUE(prediction_beyond);  // the learner itself is not clipped

  // Clipping is per axis: within the envelope the value passes unchanged.
  Flight flight(spec, std::make_unique<LearningController>(make("nominal"), params), spec.seed);
  for (int k = 0; k < 120; ++k) {
    flight.step();
    const auto& s = flight.controller().learning_status();
    if (!s.compensating) continue;
    for (int i = 0; i < 3; ++i) {
      const double limit = params.force_envelope_N[i];
      const double expected = std::clamp(s.estimate.force_ned_N[i], -limit, limit);
      ASSERT_EQ(s.compensation.force_ned_N[i], expected);
    }
    EXPECT_EQ(s.force_clipped, (s.estimate.force_ned_N.array().abs() > params.force_envelope_N.array()).any());
  }
}

// --- real-time and determinism -------------------------------------------------------

TEST(LearningController, StepAllocatesNothingAfterStartUp) {
  const auto spec = scenario_a(8.0);
  Flight flight(spec, make_esn(spec, 3), 3);
  for (int k = 0; k < 5; ++k) flight.step();  // start-up
  heap::new_calls = heap::malloc_calls = 0;
  for (int k = 0; k < 300; ++k) flight.step(/*count=*/true);
  EXPECT_EQ(allocations(), 0);
  EXPECT_GT(flight.controller().learning_status().snapshots_applied, 250u);

  // The counter works: a vector allocation inside the counted region is seen.
  heap::counting = true;
  std::vector<double>* probe = new std::vector<double>(1000);
  heap::counting = false;
  delete probe;
  EXPECT_GE(allocations(), 1);
}

TEST(LearningController, SameSeedSameRowsOtherSeedOtherReservoir) {
  const auto spec = scenario_a(3.0);
  const auto a = run_embedded(spec, "esn", 4);
  const auto b = run_embedded(spec, "esn", 4);
  std::string difference;
  ASSERT_TRUE(identical(a.rows, b.rows, &difference)) << difference;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const auto& x = a.rows[i];
    const auto& y = b.rows[i];
    ASSERT_TRUE(same_bits(x.compensation_force_ned_N, y.compensation_force_ned_N) &&
                same_bits(x.compensation_torque_body_Nm, y.compensation_torque_body_Nm) &&
                same_bits(x.esn_prediction_force_ned_N, y.esn_prediction_force_ned_N) &&
                same_bits(x.esn_label_force_ned_N, y.esn_label_force_ned_N) && x.esn_version == y.esn_version)
        << "row " << i;
  }
  // Another seed draws another reservoir (the scenario has no other randomness).
  EXPECT_NE(make_esn(spec, 4)->learner().fingerprint(), make_esn(spec, 5)->learner().fingerprint());
  const auto c = run_embedded(spec, "esn", 5);
  EXPECT_FALSE(identical(a.rows, c.rows, nullptr));
}

TEST(LearningController, RecordsTheLabelOfEachStepInItsRow) {
  // The label of step k (5.5) uses the states of rows k and k+1 and row k's command;
  // recompute it independently from the rows.
  const auto spec = scenario_a(1.0);
  const auto run = run_embedded(spec, "esn", 2);
  const double m = spec.vehicle.mass_kg, g = spec.vehicle.gravity_mps2, ts = spec.control_period_s;
  int checked = 0;
  for (std::size_t k = 0; k + 1 < run.rows.size(); ++k) {
    const auto& r = run.rows[k];
    const auto& next = run.rows[k + 1];
    ASSERT_TRUE(r.esn_label_valid) << "step " << k;
    // The applied thrust is the allocated one; with unsaturated rotors it equals the
    // command (the rotor limits of this vehicle do not bind in scenario A).
    const Eigen::Vector3d f_u = r.measured.R_ned_from_body * Eigen::Vector3d(0, 0, -r.command.thrust_torque.thrust_N);
    const Eigen::Vector3d dv = next.measured.velocity_ned_mps - r.measured.velocity_ned_mps;
    const Eigen::Vector3d f_a = m * dv / ts - m * g * Eigen::Vector3d::UnitZ() - f_u;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.esn_label_force_ned_N[i], f_a[i], 1e-6 * (1 + std::abs(f_a[i])));
    ++checked;
  }
  EXPECT_EQ(checked, 50);
  EXPECT_FALSE(run.rows.back().esn_label_valid);
}

// --- configuration -------------------------------------------------------------------

TEST(EsnLoader, AbsentSectionGivesTable51AndVehicleEnvelopes) {
  const auto vehicle = test::load_shipped_scenario("thesis-5.6.3").vehicle;
  const auto p = scenario::load_esn(std::nullopt, vehicle, 0.02);
  EXPECT_EQ(p.reservoir.units_per_layer, 20);
  EXPECT_EQ(p.reservoir.layer_count, 5);
  EXPECT_EQ(p.reservoir.spectral_radius, 0.9);
  EXPECT_EQ(p.reservoir.washout_steps, 5);
  EXPECT_EQ(p.readout.window_samples, 20);
  EXPECT_EQ(p.readout.ridge_lambda, 0.1);
  EXPECT_EQ(p.readout.effective_min_train_samples(), 20);
  EXPECT_DOUBLE_EQ(p.force_envelope_N[0], 0.5 * 2.95 * 9.81);
  EXPECT_DOUBLE_EQ(p.torque_envelope_Nm[2], 0.2 * 2.95 * 9.81);
  EXPECT_EQ(p.model.mass_kg, 2.95);
}

TEST(EsnLoader, ReadsEveryGroupAndRejectsTyposAndBadRanges) {
  const auto vehicle = test::load_shipped_scenario("thesis-5.6.3").vehicle;
  const auto node = config::Node::load_string(
      "reservoir: {units_per_layer: 8, layer_count: 2, input_scale: [1, 2, 2, 2, 1, 1, 1, 3, 3, 3]}\n"
      "readout: {window_samples: 30, ridge_lambda: 0.5, form: primal}\n"
      "limits: {max_weight_norm: 50, max_staleness_steps: 3, force_envelope_N: [1, 2, 3], torque_envelope_Nm: 0.7}\n",
      "esn.yaml");
  const auto p = scenario::load_esn(node, vehicle, 0.02);
  EXPECT_EQ(p.reservoir.feature_count(), 17);
  EXPECT_EQ(p.reservoir.input_scale[8], 3.0);
  EXPECT_EQ(p.readout.window_samples, 30);
  EXPECT_EQ(p.readout.form, esn::RidgeFormChoice::kPrimal);
  EXPECT_EQ(p.max_weight_norm, 50.0);
  EXPECT_EQ(p.max_staleness_steps, 3u);
  EXPECT_EQ(p.force_envelope_N, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.torque_envelope_Nm, Eigen::Vector3d::Constant(0.7));

  EXPECT_THROW(scenario::load_esn(config::Node::load_string("readout: {window: 20}", "t"), vehicle, 0.02),
               config::ConfigError);
  EXPECT_THROW(scenario::load_esn(config::Node::load_string("reservoir: {spectral_radius: -1}", "t"), vehicle, 0.02),
               config::ConfigError);
  EXPECT_THROW(scenario::load_esn(config::Node::load_string("limits: {max_staleness_steps: 0}", "t"), vehicle, 0.02),
               config::ConfigError);
  EXPECT_THROW(
      scenario::load_esn(config::Node::load_string("limits: {force_envelope_N: [1, -1, 1]}", "t"), vehicle, 0.02),
      config::ConfigError);
  EXPECT_THROW(scenario::load_esn(config::Node::load_string("reservoir: {input_offset: [1, 2]}", "t"), vehicle, 0.02),
               config::ConfigError);
}

TEST(EsnLoader, ControllerNamesNeedTheRunContext) {
  const auto spec = scenario_a(1.0);
  EXPECT_THROW(spec.controllers.make("esn"), std::invalid_argument);
  ASSERT_TRUE(spec.controllers.make_for_run);
  const auto adaptive = spec.controllers.make_for_run("adaptive+esn", ControllerContext{1, 0.02});
  const auto* learning = dynamic_cast<const LearningController*>(adaptive.get());
  ASSERT_NE(learning, nullptr);
  EXPECT_NE(dynamic_cast<const control::AdaptiveGeometricController*>(&learning->base()), nullptr);
  EXPECT_EQ(learning->learner().config().model.sample_time_s, 0.02);
  EXPECT_EQ(learning->learner().config().reservoir.seed, learner_seed(1));
  // Plain names still come out of make_for_run.
  EXPECT_EQ(dynamic_cast<const LearningController*>(spec.controllers.make_for_run("nominal", {}).get()), nullptr);
}

}  // namespace
}  // namespace tf::sim
