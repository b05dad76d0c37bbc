// The controller-side compensator reproduces the learner's prediction when it runs the
// same reservoir on the same state stream with the learner's weights.
#include <gtest/gtest.h>

#include <limits>

#include "synthetic_flight.hpp"
#include "tf/esn/compensator.hpp"
#include "tf/esn/learner.hpp"

namespace tf::esn {
namespace {

TEST(Compensator, MatchesTheLearnerWithTheSameWeights) {
  LearnerConfig config;
  config.model = test::thesis_vehicle();
  const test::FlightLog log = test::fly_figure_eight(config.model, test::thesis_scenario_a(), 200);
  Learner learner(config);
  Compensator compensator(config.reservoir);
  EXPECT_EQ(compensator.reservoir().fingerprint(), learner.fingerprint());
  int applied = 0;
  for (std::size_t k = 0; k < log.states.size(); ++k) {
    // The learner publishes after sample k; the controller applies the snapshot and then
    // predicts for sample k with its own reservoir.
    const LearnerStepResult& r = learner.step(log.states[k], k == 0 ? AppliedWrench{} : log.wrenches[k - 1]);
    if (learner.has_readout()) {
      SnapshotAge age;
      age.steps = k - learner.trained_through_step();
      const SnapshotVerdict v = compensator.offer(learner.snapshot_view(), SnapshotLimits{}, age);
      ASSERT_TRUE(v.accepted()) << v.reason();
      ++applied;
    }
    const CompensatorOutput& out = compensator.step(log.states[k]);
    EXPECT_EQ(out.valid, r.prediction_valid);
    EXPECT_EQ(out.version, r.version);
    EXPECT_EQ(out.force_ned_N, r.prediction.head<3>());  // bitwise: same arithmetic
    EXPECT_EQ(out.torque_body_Nm, r.prediction.tail<3>());
  }
  EXPECT_EQ(applied, 200 - 25);
  EXPECT_EQ(compensator.applied_version(), learner.version());
  // Re-offering the same snapshot: not newer.
  EXPECT_EQ(compensator.offer(learner.snapshot_view(), SnapshotLimits{}, SnapshotAge{}).decision,
            SnapshotDecision::kNotNewer);
}

TEST(Compensator, RejectedSnapshotsLeaveTheWeightsAlone) {
  ReservoirConfig rc;
  Compensator compensator(rc);
  std::vector<double> weights(6 * 101, 0.01);
  SnapshotView s;
  s.version = 1;
  s.reservoir_fingerprint = compensator.reservoir().fingerprint() ^ 1u;
  s.feature_count = 101;
  s.output_count = 6;
  s.weights_rowmajor = weights;
  EXPECT_EQ(compensator.offer(s, SnapshotLimits{}, SnapshotAge{}).decision, SnapshotDecision::kWrongFingerprint);
  EXPECT_FALSE(compensator.has_weights());
  EXPECT_EQ(compensator.step(StateSample{}).force_ned_N, Eigen::Vector3d::Zero());
  EXPECT_FALSE(compensator.last_output().valid);
  s.reservoir_fingerprint = compensator.reservoir().fingerprint();
  EXPECT_TRUE(compensator.offer(s, SnapshotLimits{}, SnapshotAge{}).accepted());
  EXPECT_TRUE(compensator.has_weights());
  EXPECT_EQ(compensator.applied_version(), 1u);
  // Prediction = W features with the bias feature 1: with every weight 0.01 and the
  // state from one update, each output is 0.01 * sum(features).
  const CompensatorOutput& out = compensator.step(StateSample{});
  EXPECT_TRUE(out.valid);
  EXPECT_NEAR(out.force_ned_N.x(), 0.01 * compensator.reservoir().features().sum(), 1e-15);
  // Clearing keeps the version so an old snapshot cannot come back.
  compensator.clear_weights();
  EXPECT_EQ(compensator.offer(s, SnapshotLimits{}, SnapshotAge{}).decision, SnapshotDecision::kNotNewer);
  EXPECT_THROW(compensator.load_weights(std::span<const double>(weights.data(), 10), 5, 0), std::invalid_argument);
  // A non-finite state does not enter the reservoir.
  StateSample bad;
  bad.position_ned_m.z() = std::numeric_limits<double>::infinity();
  const std::uint64_t updates = compensator.reservoir().updates_since_reset();
  EXPECT_FALSE(compensator.step(bad).valid);
  EXPECT_EQ(compensator.reservoir().updates_since_reset(), updates);
}

}  // namespace
}  // namespace tf::esn
