// Two vehicles' lockstep service sets on one DDS domain (issue 18): Table 5.2 A as
// vehicle 1, and moved 4 m east as vehicle 2. Every topic carries both vehicles' samples;
// each service reads only its own vehicle's (libs/dds vehicle scope), so both runs finish
// and each equals its own embedded run bit for bit. The vehicles fly different numbers,
// so a service that used the other vehicle's samples would show in its trace.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <thread>

#include "../support/child_process.hpp"
#include "../support/keep_all_qos.hpp"
#include "../support/paths.hpp"
#include "../support/scratch_dir.hpp"
#include "exact_trace.hpp"
#include "tf/deploy/vehicle_scenario.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/embedded_run.hpp"

using namespace std::chrono_literals;
using tf::testing::ChildProcess;

namespace {

std::vector<std::string> service(const std::string& name, const std::string& core, const std::string& scenario,
                                 std::uint32_t domain, const std::string& duration) {
  return {"/usr/bin/taskset", "-c", core, tf::testing::binary_path("services/" + name + "/trustfly-" + name),
          "--scenario", scenario, "--domain", std::to_string(domain), "--duration", duration, "--log-level", "warn"};
}

// The FINISHED heartbeats' details by (vehicle, service).
using Finished = std::map<std::pair<std::uint32_t, std::string>, std::string>;

void collect_finished(tf::dds::Reader<trustfly_ServiceHeartbeat>& beats, Finished& finished) {
  beats.take_each([&](const trustfly_ServiceHeartbeat& b, const dds_sample_info_t&) {
    if (b.state == trustfly_SERVICE_STATE_FINISHED) finished[{b.vehicle_id, b.service_name}] = b.detail;
  });
}

}  // namespace

TEST(FleetIsolation, TwoLockstepSetsOnOneDomainEachEqualTheirOwnEmbeddedRun) {
  const auto domain = tf::testing::test_domain_id(31);
  const tf::testing::Scratch scratch("fleet-isolation");
  const std::string base = tf::testing::source_path("configs/scenarios/thesis-5.6.3.yaml");
  const double duration_s = 6.0;
  const std::string duration = std::to_string(duration_s);

  tf::dds::Participant participant({domain, {}});
  tf::dds::Reader<trustfly_ServiceHeartbeat> beats(participant, tf::dds::topic_spec("heartbeat"),
                                                   tf::testing::keep_all_no_deadline());

  struct Vehicle {
    std::uint32_t id;
    std::optional<std::array<double, 3>> offset_ned_m;
    std::string scenario, trace;
  };
  std::vector<Vehicle> vehicles{{1, std::nullopt, "", ""}, {2, std::array<double, 3>{0, 4, 0}, "", ""}};
  for (auto& v : vehicles) {
    const std::string n = std::to_string(v.id);
    v.scenario = scratch.write("vehicle-" + n + ".yaml", tf::deploy::vehicle_scenario_yaml(base, {v.id, v.offset_ned_m}));
    v.trace = (scratch.dir / ("vehicle-" + n + ".trace")).string();
  }

  // Controllers and disturbance services first, then the plants: each plant waits until
  // every controller on the domain reads its states (tf::dds::includes_all), so each
  // vehicle's services receive, and must refuse, the other vehicle's samples.
  std::vector<std::unique_ptr<ChildProcess>> peers, plants;
  for (const auto& v : vehicles) {
    peers.push_back(std::make_unique<ChildProcess>(service("controller", "1", v.scenario, domain, duration)));
    peers.push_back(std::make_unique<ChildProcess>(service("disturbance", "0", v.scenario, domain, duration)));
  }
  for (const auto& v : vehicles) {
    auto args = service("plant", "0", v.scenario, domain, duration);
    args.insert(args.end(), {"--trace", v.trace});
    plants.push_back(std::make_unique<ChildProcess>(args));
  }
  Finished finished;
  for (auto& p : plants) {
    while (!p->wait(50ms)) collect_finished(beats, finished);
  }
  for (auto& p : plants) ASSERT_EQ(p->wait(120s), 0);
  for (auto& p : peers) ASSERT_EQ(p->wait(30s), 0);
  for (int i = 0; i < 20 && finished.size() < 6; ++i) {
    beats.wait(100ms);
    collect_finished(beats, finished);
  }

  for (const auto& v : vehicles) {
    SCOPED_TRACE("vehicle " + std::to_string(v.id));
    auto spec = tf::scenario::load_scenario(v.scenario);
    ASSERT_EQ(spec.vehicle_id, v.id);
    spec.duration_s = duration_s;
    const auto embedded = tf::sim::run_embedded(spec, spec.controllers.default_controller, spec.seed);
    ASSERT_NO_FATAL_FAILURE(tf::testing::expect_trace_equals_embedded(v.trace, embedded.rows, spec.step_count()));
    // The controller saw the other plant's states and refused them.
    const auto it = finished.find({v.id, "controller"});
    ASSERT_NE(it, finished.end()) << "no FINISHED heartbeat of vehicle " << v.id << "'s controller";
    EXPECT_NE(it->second.find("samples of other vehicles dropped"), std::string::npos) << it->second;
  }
}
