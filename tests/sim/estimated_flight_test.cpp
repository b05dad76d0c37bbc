// Closed loop on the onboard estimator (libs/estimation) through run_embedded, from the
// shipped *-sensors scenarios.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "sim_test_support.hpp"
#include "tf/bridge/sensor_samples.hpp"
#include "tf/math/so3.hpp"
#include "tf/sim/roles.hpp"

namespace tf::sim {
namespace {

struct EstimateError {
  double position_rms_m = 0.0;
  double velocity_rms_mps = 0.0;
  double attitude_max_rad = 0.0;
};

/// Over rows from t0_s on (the filter starts with an error drawn from its initial
/// covariance: 10 mrad tilt, 20 mrad yaw).
EstimateError estimate_error(const std::vector<StepRecord>& rows, double t0_s) {
  EstimateError e;
  std::size_t n = 0;
  for (const auto& r : rows) {
    if (r.time_s < t0_s) continue;
    ++n;
    e.position_rms_m += (r.measured.position_ned_m - r.truth.position_ned_m).squaredNorm();
    e.velocity_rms_mps += (r.measured.velocity_ned_mps - r.truth.velocity_ned_mps).squaredNorm();
    e.attitude_max_rad =
        std::max(e.attitude_max_rad, math::rotation_angle_between(r.measured.R_ned_from_body, r.truth.R_ned_from_body));
  }
  e.position_rms_m = std::sqrt(e.position_rms_m / static_cast<double>(n));
  e.velocity_rms_mps = std::sqrt(e.velocity_rms_mps / static_cast<double>(n));
  return e;
}

TEST(EstimatedFlight, ControllersGetTheEstimateNotTheTruth) {
  ScenarioSpec spec = test::load_shipped_scenario("thesis-5.6.3-sensors");
  spec.duration_s = 10.0;
  const RunResult run = run_embedded(spec, "nominal", 1);
  const EstimateError e = estimate_error(run.rows, 2.0);
  // Noise reaches the controllers ...
  EXPECT_GT(e.position_rms_m, 1e-4);
  EXPECT_GT(e.velocity_rms_mps, 1e-4);
  // ... at the level RTK GNSS + a MEMS IMU support (1-2 cm fixes at 10 Hz).
  EXPECT_LT(e.position_rms_m, 0.03);
  EXPECT_LT(e.velocity_rms_mps, 0.05);
  EXPECT_LT(e.attitude_max_rad, 0.01);
}

TEST(EstimatedFlight, SameSeedSameFlightOtherSeedOtherNoise) {
  ScenarioSpec spec = test::load_shipped_scenario("thesis-5.6.3-sensors");
  spec.duration_s = 2.0;
  const RunResult a = run_embedded(spec, "esn", 3);
  const RunResult b = run_embedded(spec, "esn", 3);
  const RunResult c = run_embedded(spec, "esn", 4);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_EQ(a.rows[i].truth.position_ned_m, b.rows[i].truth.position_ned_m) << i;
    ASSERT_EQ(a.rows[i].measured.R_ned_from_body, b.rows[i].measured.R_ned_from_body) << i;
  }
  EXPECT_NE(a.rows.back().measured.position_ned_m, c.rows.back().measured.position_ned_m);
}

TEST(EstimatedFlight, TruthOverrideFliesTheTrueStateScenarioBitForBit) {
  // The sensor suite alone changes nothing when the controllers fly on the truth.
  ScenarioSpec with_suite = test::load_shipped_scenario("thesis-5.6.3-sensors");
  with_suite.state_source = StateSource::kTruth;
  with_suite.duration_s = 4.0;
  ScenarioSpec plain = test::load_shipped_scenario("thesis-5.6.3");
  plain.duration_s = 4.0;
  const RunResult a = run_embedded(with_suite, "nominal", 1);
  const RunResult b = run_embedded(plain, "nominal", 1);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_EQ(a.rows[i].truth.position_ned_m, b.rows[i].truth.position_ned_m) << i;
  }
}

TEST(EstimatedFlight, EsnKeepsFiveTimesOverNominalOnTable52AWithTheEstimator) {
  const ScenarioSpec spec = test::load_shipped_scenario("thesis-5.6.3-sensors");
  for (std::uint64_t seed : {1u, 2u}) {
    const RunResult nominal = run_embedded(spec, "nominal", seed);
    const RunResult esn = run_embedded(spec, "esn", seed);
    SCOPED_TRACE("seed " + std::to_string(seed));
    EXPECT_LT(5.0 * esn.metrics.mae_m[0], nominal.metrics.mae_m[0]);
    EXPECT_LT(5.0 * esn.metrics.mae_m[1], nominal.metrics.mae_m[1]);
    EXPECT_LT(esn.metrics.mae_m[2], nominal.metrics.mae_m[2]);
  }
}

// The split the distributed stack flies: the plant role samples the sensors only
// (kExternal), its batches cross the wire format (tf::bridge, as trustfly/sensors/samples)
// and a separate EstimatorRole fuses them. Step for step it gives the estimate, the extras
// and the flight of the plant role that keeps the estimator inside (the embedded runner).
TEST(EstimatedFlight, EstimatorRoleOnThePlantsWireBatchesEqualsTheInPlantEstimator) {
  ScenarioSpec spec = test::load_shipped_scenario("thesis-5.6.3-sensors");
  spec.duration_s = 3.0;
  PlantRole inside(spec, 2);
  PlantRole sensors_only(spec, 2, EstimatorPlacement::kExternal);
  EstimatorRole estimator(spec, 2);
  ControllerRole control_a(spec, "nominal", 2), control_b(spec, "nominal", 2);
  DisturbanceRole disturbance_a(spec, 2), disturbance_b(spec, 2);
  std::vector<trustfly_ImuSample> imu_storage;
  std::vector<trustfly_AidingSample> aiding_storage;
  sensors::SensorBatch received;
  std::size_t fixes = 0;
  for (std::uint64_t k = 0; k <= spec.step_count(); ++k) {
    const trustfly_SensorSamples m =
        bridge::to_message({spec.vehicle_id, k, sensors_only.time_s(), 0}, *sensors_only.sensor_batch(), imu_storage,
                           aiding_storage);
    bridge::sensor_batch(m, received);
    ASSERT_EQ(estimator.batch_problem(received), "") << "step " << k;
    estimator.consume(received);
    fixes += received.aiding.size();
    ASSERT_EQ(estimator.estimate().position_ned_m, inside.measured().position_ned_m) << "step " << k;
    ASSERT_EQ(estimator.estimate().R_ned_from_body, inside.measured().R_ned_from_body) << "step " << k;
    ASSERT_EQ(estimator.estimate().angular_velocity_body_radps, inside.measured().angular_velocity_body_radps);
    ASSERT_EQ(estimator.extras().acceleration_ned_mps2, inside.measured_extras().acceleration_ned_mps2);
    ASSERT_EQ(estimator.extras().rotor_speed_radps, inside.measured_extras().rotor_speed_radps);
    ASSERT_EQ(estimator.extras().mass_kg, inside.measured_extras().mass_kg);
    if (k == spec.step_count()) break;
    const auto& a = control_a.compute(inside.time_s(), inside.measured());
    const auto& b = control_b.compute(sensors_only.time_s(), estimator.estimate());
    ASSERT_EQ(a.rotor_speed_cmd_radps, b.rotor_speed_cmd_radps) << "step " << k;
    inside.advance(a.rotor_speed_cmd_radps, disturbance_a.compute(inside.time_s(), inside.truth()).total);
    sensors_only.advance(b.rotor_speed_cmd_radps, disturbance_b.compute(sensors_only.time_s(), sensors_only.truth()).total);
  }
  EXPECT_EQ(inside.truth().position_ned_m, sensors_only.truth().position_ned_m);
  EXPECT_GT(fixes, 0u);  // RTK, barometer and magnetometer fixes crossed the wire format
}

// What the estimator service refuses from the wire, before anything is fused.
TEST(EstimatedFlight, EstimatorRoleRefusesBatchesThatAreNotTheNextStepsNamingWhy) {
  ScenarioSpec spec = test::load_shipped_scenario("thesis-5.6.3-sensors");
  PlantRole plant(spec, 1, EstimatorPlacement::kExternal);
  EstimatorRole estimator(spec, 1);
  const sensors::SensorBatch first = *plant.sensor_batch();
  estimator.consume(first);
  plant.advance(dynamics::RotorSpeeds{}, {});
  const sensors::SensorBatch good = *plant.sensor_batch();
  ASSERT_EQ(estimator.batch_problem(good), "");

  auto refused = [&](sensors::SensorBatch bad, const std::string& expected) {
    const std::string problem = estimator.batch_problem(bad);
    EXPECT_NE(problem.find(expected), std::string::npos) << problem;
  };
  refused(first, "IMU samples, expected");                   // a replayed step-0 batch
  sensors::SensorBatch b = good;
  b.imu[3].tick += 1;
  refused(b, "has tick");
  b = good;
  b.imu[0].specific_force_body_mps2.x() = std::nan("");
  refused(b, "not finite");
  b = good;
  ASSERT_FALSE(b.aiding.empty());
  b.aiding[0].measurement.kind = static_cast<sensors::AidingKind>(7);
  refused(b, "unknown kind");
  b = good;
  b.aiding[0].measurement.sample_tick = b.aiding[0].delivery_tick + 1;
  refused(b, "after its delivery");
  b = good;
  b.aiding[0].delivery_tick = b.imu.back().tick + 5;
  refused(b, "outside ticks");
  EXPECT_THROW(estimator.consume(b), std::invalid_argument);
  // Nothing refused was fused: the genuine batch is still the next one.
  EXPECT_EQ(estimator.steps(), 1u);
  EXPECT_EQ(estimator.batch_problem(good), "");
}

// Real time loses batches on the wire: the estimator coasts over them on the last IMU
// sample and goes on with the next batch it gets; the flight on the estimate stays as
// good as the one that lost nothing (the next fixes pull the estimate back).
TEST(EstimatedFlight, EstimatorRoleCoastsOverLostBatchesAndTakesTheNextOne) {
  ScenarioSpec spec = test::load_shipped_scenario("thesis-5.6.3-sensors");
  spec.duration_s = 6.0;
  PlantRole plant(spec, 5, EstimatorPlacement::kExternal);
  EstimatorRole estimator(spec, 5);
  ControllerRole control(spec, "nominal", 5);
  DisturbanceRole disturbance(spec, 5);
  // Lost: step 0 (nothing consumed yet), one step, a run of 7 and one of 10 (0.2 s; the
  // plant holds its last command meanwhile, as in real time, so much longer gaps would
  // test the open-loop vehicle rather than the filter).
  auto lost = [&](std::uint64_t k) { return k == 0 || k == 40 || (k >= 100 && k < 107) || (k >= 200 && k < 210); };
  std::uint64_t bridged = 0, max_lost_run = 0;
  double max_position_error_m = 0.0, max_error_after_short_gaps_m = 0.0;
  std::optional<dynamics::RotorSpeeds> command;
  for (std::uint64_t k = 0; k <= spec.step_count(); ++k) {
    const sensors::SensorBatch batch = *plant.sensor_batch();
    if (!lost(k)) {
      ASSERT_EQ(estimator.batch_problem_after_loss(batch, k), "") << "step " << k;
      const std::uint64_t n = estimator.consume_after_loss(batch, k);
      bridged += n;
      max_lost_run = std::max(max_lost_run, n);
      ASSERT_EQ(estimator.steps(), k + 1);
      ASSERT_TRUE(estimator.estimate().position_ned_m.allFinite()) << "step " << k;
      const double error_m = (estimator.estimate().position_ned_m - plant.truth().position_ned_m).norm();
      max_position_error_m = std::max(max_position_error_m, error_m);
      if (k >= 120 && k < 200) max_error_after_short_gaps_m = std::max(max_error_after_short_gaps_m, error_m);
      command = control.compute(plant.time_s(), estimator.estimate()).rotor_speed_cmd_radps;
    }
    if (k == spec.step_count()) break;
    // The plant holds the last command it got, as it does in real time.
    plant.advance(command ? *command : dynamics::RotorSpeeds{}, disturbance.compute(plant.time_s(), plant.truth()).total);
  }
  EXPECT_EQ(bridged, 1u + 1u + 7u + 10u);
  EXPECT_EQ(max_lost_run, 10u);
  // After the gaps of 1 and 7 steps the RTK fixes hold the estimate at centimetres.
  // Coasting 0.2 s on a held sample while the vehicle flies on a held command costs
  // decimetres, and the filter is then too sure of itself (its covariance grew by the
  // sensor noise only), so that error decays slowly (docs/estimation.md).
  EXPECT_LT(max_error_after_short_gaps_m, 0.05);
  EXPECT_LT(max_position_error_m, 0.5);
  EXPECT_FALSE(plant.plant().crash());
}

TEST(EstimatedFlight, EstimatorRoleRefusesStaleBatchesAndGapsLongerThanOneSecond) {
  ScenarioSpec spec = test::load_shipped_scenario("thesis-5.6.3-sensors");
  PlantRole plant(spec, 1, EstimatorPlacement::kExternal);
  EstimatorRole estimator(spec, 1);
  estimator.consume(*plant.sensor_batch());
  plant.advance(dynamics::RotorSpeeds{}, {});
  const sensors::SensorBatch step1 = *plant.sensor_batch();
  estimator.consume(step1);
  // Step 1 again (a late duplicate): older than the next step.
  EXPECT_NE(estimator.batch_problem_after_loss(step1, 1).find("older"), std::string::npos);
  // A step number far ahead (forged or after a long outage): refused, nothing coasted.
  const std::uint64_t far = estimator.steps() + estimator.max_lost_steps() + 1;
  EXPECT_NE(estimator.batch_problem_after_loss(step1, far).find("steps ahead"), std::string::npos);
  EXPECT_THROW(estimator.consume_after_loss(step1, far), std::invalid_argument);
  // Step 1's samples labelled step 3: their ticks are not step 3's.
  EXPECT_NE(estimator.batch_problem_after_loss(step1, 3).find("has tick"), std::string::npos);
  EXPECT_EQ(estimator.steps(), 2u);
  // One second of lost steps is the longest gap bridged: the batch after it is taken.
  ASSERT_EQ(estimator.max_lost_steps(), 50u);  // 1 kHz IMU, 20 ms control period
  for (std::uint64_t i = 0; i <= estimator.max_lost_steps(); ++i) plant.advance(dynamics::RotorSpeeds{}, {});
  ASSERT_EQ(plant.step(), estimator.steps() + estimator.max_lost_steps());
  const sensors::SensorBatch after_gap = *plant.sensor_batch();
  EXPECT_EQ(estimator.batch_problem_after_loss(after_gap, plant.step()), "");
  EXPECT_EQ(estimator.consume_after_loss(after_gap, plant.step()), estimator.max_lost_steps());
  EXPECT_EQ(estimator.steps(), plant.step() + 1);
  EXPECT_TRUE(estimator.estimate().position_ned_m.allFinite());
}

}  // namespace
}  // namespace tf::sim
