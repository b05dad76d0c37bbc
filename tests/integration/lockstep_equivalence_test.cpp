// The same scenario and seed, flown once in this process (no DDS) and once as three
// service processes over DDS in lockstep (four with state_source: estimated: the
// estimator beside the controller), give bit-identical trajectories. Processes are
// pinned: plant and disturbance on core 0, controller (and estimator) on core 1.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "../support/child_process.hpp"
#include "../support/paths.hpp"
#include "exact_trace.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/embedded_run.hpp"

using namespace std::chrono_literals;
using tf::testing::ChildProcess;

namespace {

std::string source(const std::string& rel) { return tf::testing::source_path(rel); }
std::string binary(const std::string& rel) { return tf::testing::binary_path(rel); }

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> service(const std::string& name, const std::string& core, const std::string& scenario,
                                 std::uint32_t domain, const std::string& duration) {
  return {"/usr/bin/taskset", "-c", core, binary("services/" + name + "/trustfly-" + name), "--scenario", scenario,
          "--domain", std::to_string(domain), "--duration", duration, "--log-level", "warn"};
}

void expect_distributed_equals_embedded(const std::string& scenario_rel, double duration_s, std::uint32_t offset,
                                        const std::string& controller_name = "") {
  const std::string scenario = source(scenario_rel);
  auto spec = tf::scenario::load_scenario(scenario);
  spec.duration_s = duration_s;
  const bool estimated = spec.state_source == tf::sim::StateSource::kEstimated;
  const auto domain = tf::testing::test_domain_id(offset);
  auto trace_path = [&](const std::string& what) {
    return (std::filesystem::temp_directory_path() / ("tf-lockstep-" + std::to_string(::getpid()) + "-" +
                                                      std::to_string(offset) + what + ".trace"))
        .string();
  };
  const std::string trace = trace_path("");
  const std::string estimate_trace = trace_path("-estimate");
  const std::string duration = std::to_string(duration_s);
  auto plant_args = service("plant", "0", scenario, domain, duration);
  plant_args.insert(plant_args.end(), {"--trace", trace});
  auto controller_args = service("controller", "1", scenario, domain, duration);
  // A named (learning) controller trains in process, as the embedded runner does.
  if (!controller_name.empty()) {
    controller_args.insert(controller_args.end(), {"--controller", controller_name, "--learner", "embedded"});
  }
  std::optional<ChildProcess> estimator;
  if (estimated) {
    auto estimator_args = service("estimator", "1", scenario, domain, duration);
    estimator_args.insert(estimator_args.end(), {"--trace", estimate_trace});
    estimator.emplace(estimator_args);
  }
  ChildProcess controller(controller_args);
  ChildProcess disturbance(service("disturbance", "0", scenario, domain, duration));
  ChildProcess plant(plant_args);
  ASSERT_EQ(plant.wait(120s), 0);
  ASSERT_EQ(controller.wait(30s), 0);
  ASSERT_EQ(disturbance.wait(30s), 0);
  if (estimator) {
    ASSERT_EQ(estimator->wait(30s), 0);
  }

  const auto embedded = tf::sim::run_embedded(
      spec, controller_name.empty() ? spec.controllers.default_controller : controller_name, spec.seed);
  if (!estimated) {
    ASSERT_NO_FATAL_FAILURE(tf::testing::expect_trace_equals_embedded(trace, embedded.rows, spec.step_count()));
    return;
  }
  // With the estimator the plant has no measured state (it publishes sensor samples):
  // its trace holds truth, command and disturbance, and the estimator's trace the
  // estimate of every step. Together: every column of the embedded run.
  std::vector<tf::sim::StepRecord> plant_rows = embedded.rows, estimate_rows;
  for (auto& row : plant_rows) {
    tf::sim::StepRecord estimate_row;
    estimate_row.step = row.step;
    estimate_row.time_s = row.time_s;
    estimate_row.measured = row.measured;
    estimate_rows.push_back(estimate_row);
    row.measured = tf::dynamics::RigidBodyState{};
  }
  ASSERT_NO_FATAL_FAILURE(tf::testing::expect_trace_equals_embedded(trace, plant_rows, spec.step_count()));
  ASSERT_NO_FATAL_FAILURE(
      tf::testing::expect_trace_equals_embedded(estimate_trace, estimate_rows, spec.step_count()));
}

}  // namespace

TEST(LockstepEquivalence, ThesisScenarioAOverDdsMatchesEmbeddedBitForBit) {
  expect_distributed_equals_embedded("configs/scenarios/thesis-5.6.3.yaml", 4.0, 11);
}

TEST(LockstepEquivalence, TurbulenceGroundEffectAndLandingMatchBitForBit) {
  // Dryden filters (stateful, seeded), Conyers ground effect, take-off from the ground.
  expect_distributed_equals_embedded("configs/scenarios/hover.yaml", 3.0, 12);
}

TEST(LockstepEquivalence, EstimatorAndSpecificForceLabelsMatchBitForBit) {
  // The plant service runs the sensors, trustfly-estimator the filter; the ESN's
  // specific-force labels take the estimator's mean acceleration from the estimated
  // VehicleState.
  expect_distributed_equals_embedded("configs/scenarios/thesis-5.6.3-sensors.yaml", 3.0, 14, "esn");
}

TEST(LockstepPeers, MissingControllerEndsTheRunNamingTheTopic) {
  const auto domain = tf::testing::test_domain_id(13);
  const std::string scenario = source("configs/scenarios/thesis-5.6.3.yaml");
  ChildProcess disturbance(service("disturbance", "0", scenario, domain, "1"));
  const std::string log = (std::filesystem::temp_directory_path() / ("tf-peer-" + std::to_string(::getpid()))).string();
  std::vector<std::string> args = {"/bin/sh", "-c", "exec \"$0\" \"$@\" 2>" + log};
  for (auto& a : service("plant", "0", scenario, domain, "1")) args.push_back(a);
  args.insert(args.end(), {"--peer-timeout", "1"});
  ChildProcess plant(args);
  const auto code = plant.wait(30s);
  ASSERT_TRUE(code.has_value());
  EXPECT_NE(*code, 0);
  const std::string text = read_file(log);
  std::filesystem::remove(log);
  EXPECT_NE(text.find("(the controller)"), std::string::npos) << text;
  EXPECT_NE(text.find("[plant]"), std::string::npos) << text;
}
