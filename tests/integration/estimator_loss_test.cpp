// trustfly-estimator in real time loses sensor batches and keeps estimating: this test
// plays the plant (the plant role's sensor batches of thesis-5.6.3-sensors over
// trustfly/sensors/samples, the real-time QoS) and withholds some batches, as a
// best-effort stream overwritten under a descheduled reader would lose them. The real
// estimator process must coast over each gap, publish the estimate of every later step it
// gets (close to the truth), finish the run and say in its FINISHED heartbeat how many
// batches it lost.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <thread>

#include "../support/child_process.hpp"
#include "../support/keep_all_qos.hpp"
#include "../support/paths.hpp"
#include "tf/bridge/sensor_samples.hpp"
#include "tf/dds/participant.hpp"
#include "tf/dynamics/mixer.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/service/service_runtime.hpp"
#include "tf/sim/roles.hpp"

using namespace std::chrono_literals;
using tf::testing::ChildProcess;

namespace {

TEST(EstimatorLoss, RealTimeEstimatorCoastsOverLostBatchesAndFinishes) {
  const std::string scenario = tf::testing::source_path("configs/scenarios/thesis-5.6.3-sensors.yaml");
  auto spec = tf::scenario::load_scenario(scenario);
  spec.duration_s = 2.0;
  const auto domain = tf::testing::test_domain_id(57);
  const std::uint64_t seed = spec.seed;

  tf::dds::Participant participant({domain, {}});
  tf::dds::Writer<trustfly_SensorSamples> samples(participant, tf::dds::topic_spec("sensor_samples"),
                                                  tf::service::realtime_qos(spec.control_period_s));
  tf::dds::Reader<trustfly_VehicleState> estimates(participant, tf::dds::topic_spec("state_estimated"),
                                                   tf::testing::keep_all_no_deadline());
  tf::dds::Reader<trustfly_ServiceHeartbeat> beats(participant, tf::dds::topic_spec("heartbeat"),
                                                   tf::testing::keep_all_no_deadline());
  ChildProcess estimator({tf::testing::binary_path("services/estimator/trustfly-estimator"), "--scenario", scenario,
                          "--domain", std::to_string(domain), "--duration", "2", "--mode", "realtime", "--seed",
                          std::to_string(seed), "--log-level", "warn"});
  ASSERT_TRUE(samples.wait_for_readers(1, 20s));

  // Lost: one batch, a run of 5, and the one before the last.
  const std::uint64_t last_step = spec.step_count();
  const std::set<std::uint64_t> withheld{20, 50, 51, 52, 53, 54, last_step - 1};
  tf::sim::PlantRole plant(spec, seed, tf::sim::EstimatorPlacement::kExternal);
  const auto hover = tf::dynamics::hover_rotor_speeds(spec.vehicle, spec.vehicle.mass_kg);
  std::map<std::uint64_t, Eigen::Vector3d> truth_position_ned_m;
  std::map<std::uint64_t, Eigen::Vector3d> estimated_position_ned_m;
  std::vector<trustfly_ImuSample> imu_storage;
  std::vector<trustfly_AidingSample> aiding_storage;
  auto collect = [&] {
    estimates.take_each([&](const trustfly_VehicleState& m, const dds_sample_info_t&) {
      estimated_position_ned_m[m.step] = {m.position_ned_m[0], m.position_ned_m[1], m.position_ned_m[2]};
    });
  };
  for (std::uint64_t k = 0; k <= last_step; ++k) {
    truth_position_ned_m[k] = plant.truth().position_ned_m;
    if (!withheld.contains(k)) {
      samples.write(tf::bridge::to_message({spec.vehicle_id, k, plant.time_s(), 0}, *plant.sensor_batch(),
                                           imu_storage, aiding_storage));
    }
    // The plant's pace: one batch per control period.
    std::this_thread::sleep_for(std::chrono::duration<double>(spec.control_period_s));
    collect();
    if (k < last_step) plant.advance(hover, {});
  }

  ASSERT_EQ(estimator.wait(30s), 0);
  collect();
  // Every step it was given after a gap was estimated (the last one too), none it was not.
  for (std::uint64_t k : {21u, 55u}) EXPECT_TRUE(estimated_position_ned_m.contains(k)) << "step " << k;
  EXPECT_TRUE(estimated_position_ned_m.contains(last_step));
  for (std::uint64_t k : withheld) EXPECT_FALSE(estimated_position_ned_m.contains(k)) << "step " << k;
  for (const auto& [k, p] : estimated_position_ned_m) {
    ASSERT_TRUE(p.allFinite()) << "step " << k;
    EXPECT_LT((p - truth_position_ned_m.at(k)).norm(), 0.1) << "step " << k;
  }
  // The FINISHED heartbeat counts the lost batches (at least those withheld; a loaded
  // machine may lose more on the best-effort stream).
  std::string finished;
  beats.take_each([&](const trustfly_ServiceHeartbeat& b, const dds_sample_info_t&) {
    if (std::string(b.service_name) == "estimator" && b.state == trustfly_SERVICE_STATE_FINISHED) finished = b.detail;
  });
  const auto at = finished.find("lost ");
  ASSERT_NE(at, std::string::npos) << finished;
  EXPECT_GE(std::stoull(finished.substr(at + 5)), withheld.size()) << finished;
}

}  // namespace
