#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "tf/trajectory/flip.hpp"
#include "tf/trajectory/hover.hpp"
#include "tf/trajectory/minimum_snap.hpp"
#include "tf/trajectory/point_to_point.hpp"
#include "tf/trajectory/sequence.hpp"
#include "tf/trajectory/sinusoidal.hpp"
#include "finite_difference.hpp"

namespace tf::trajectory {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Thesis 4.6.3 scenario shape: take off, hover at the helix start, helix from 10 s
// (blended in over 2 s), then blend into a hover where the helix is at 30 s.
TrajectorySequence takeoff_hover_helix_hover() {
  const Eigen::Vector3d start(0.0, 0.0, -5.0);
  auto helix = std::make_shared<SinusoidalTrajectory>(make_thesis_elliptical_helix(20.0));
  const ReferencePoint helix_end = helix->sample(20.0);
  SequenceBuilder b;
  b.then(std::make_shared<PointToPointTrajectory>(make_takeoff(Eigen::Vector3d::Zero(), 5.0, 6.0)))
      .then(std::make_shared<HoverTrajectory>(start, 0.0, 4.0))
      .then(helix, 2.0)
      .then(std::make_shared<HoverTrajectory>(helix_end.position_ned_m, helix_end.yaw_rad), 3.0);
  return b.build();
}

TEST(Sequence, ContinuousToSnapAtEveryJoint) {
  const TrajectorySequence seq = takeoff_hover_helix_hover();
  ASSERT_EQ(seq.entries().size(), 4u);
  for (const double t : {6.0, 10.0, 12.0, 30.0, 33.0}) {
    testing::expect_continuous_at(seq, t, "joint");
  }
  // Inside the blend windows the composite derivatives are still exact.
  for (double t = 10.05; t < 12.0; t += 0.17) {
    testing::expect_derivatives_match_finite_differences(seq, t, "blend in");
  }
  for (double t = 30.05; t < 33.0; t += 0.23) {
    testing::expect_derivatives_match_finite_differences(seq, t, "blend out");
  }
  // Outside the windows each entry is reproduced exactly in its local time.
  const SinusoidalTrajectory helix = make_thesis_elliptical_helix();
  for (double t = 12.5; t < 30.0; t += 2.1) {
    EXPECT_LT((seq.sample(t).position_ned_m - helix.sample(t - 10.0).position_ned_m).norm(), 1e-12);
    EXPECT_NEAR(seq.sample(t).yaw_rad, helix.sample(t - 10.0).yaw_rad, 1e-12);
  }
  EXPECT_TRUE(std::isinf(seq.duration_s()));
  EXPECT_LT(seq.sample(40.0).velocity_ned_mps.norm(), 1e-15);
}

TEST(Sequence, HardSwitchBetweenRestToRestPiecesIsAlreadyC4) {
  const Eigen::Vector3d a(0.0, 0.0, -2.0);
  const Eigen::Vector3d b(3.0, 1.0, -2.5);
  PointToPointParams move;
  move.start_ned_m = a;
  move.end_ned_m = b;
  move.duration_s = 3.0;
  SequenceBuilder builder;
  builder.then(std::make_shared<HoverTrajectory>(a, 0.0, 2.0))
      .then(std::make_shared<PointToPointTrajectory>(move))
      .then(std::make_shared<HoverTrajectory>(b, 0.0));
  const TrajectorySequence seq = builder.build();
  testing::expect_continuous_at(seq, 2.0, "hover->move");
  testing::expect_continuous_at(seq, 5.0, "move->hover");
}

TEST(Sequence, MinimumSnapBlendedFromHoverKeepsSnapContinuous) {
  MinimumSnapParams p;
  p.waypoints = {{{0, 0, -2}, 0.0}, {{2, 1, -2}, 0.3}, {{4, 0, -3}, 0.0}};
  p.segment_durations_s = {2.0, 2.0};
  auto ms = std::make_shared<MinimumSnapTrajectory>(p);
  // Min-snap starts at rest up to jerk but with non-zero snap; the blend removes the
  // snap step at the joint.
  ASSERT_GT(ms->sample(0.0).snap_ned_mps4.norm(), 1e-3);
  // Blend in from a hover at the start; blend out into a hover that starts 0.5 s before
  // the min-snap piece ends (then_overlapping), so the window closes where the
  // min-snap is at rest and the hover takes over with zero snap.
  SequenceBuilder builder;
  builder.then(std::make_shared<HoverTrajectory>(Eigen::Vector3d(0, 0, -2), 0.0, 1.0))
      .then(ms, 0.5)
      .then_overlapping(std::make_shared<HoverTrajectory>(Eigen::Vector3d(4, 0, -3), 0.0), 0.5);
  const TrajectorySequence seq = builder.build();
  EXPECT_DOUBLE_EQ(seq.entries()[2].start_time_s, 4.5);
  // The blend is C^4 but not C^5: crackle can step at the window ends, so look closer.
  const double delta = 1e-10;
  testing::expect_continuous_at(seq, 1.0, "hover->min-snap", delta);
  testing::expect_continuous_at(seq, 1.5, "end of blend", delta);
  testing::expect_continuous_at(seq, 4.5, "min-snap->hover", delta);
  testing::expect_continuous_at(seq, 5.0, "end of blend out", delta);
  EXPECT_LT((seq.sample(5.0).position_ned_m - Eigen::Vector3d(4, 0, -3)).norm(), 1e-12);
  // A short window has large higher derivatives: use a smaller difference step.
  for (double t = 4.52; t < 5.0; t += 0.05) {
    testing::expect_derivatives_match_finite_differences(seq, t, "blend out", 1e-5);
  }
}

TEST(Sequence, YawBlendTurnsTheShortWay) {
  SequenceBuilder builder;
  builder.then(std::make_shared<HoverTrajectory>(Eigen::Vector3d::Zero(), 3.0, 1.0))
      .then(std::make_shared<HoverTrajectory>(Eigen::Vector3d::Zero(), -3.0), 1.0);
  const TrajectorySequence seq = builder.build();
  // From +3.0 rad to -3.0 rad the short way is through pi (0.283 rad), not through 0.
  for (double t = 1.0; t <= 2.0; t += 0.05) {
    const double yaw = seq.sample(t).yaw_rad;
    EXPECT_GE(yaw, 3.0 - 1e-12) << t;
    EXPECT_LE(yaw, 2.0 * kPi - 3.0 + 1e-12) << t;
  }
  EXPECT_NEAR(std::remainder(seq.sample(2.5).yaw_rad - (-3.0), 2.0 * kPi), 0.0, 1e-12);
}

TEST(Sequence, FlipSwitchesHardAndRejectsBlending) {
  const Eigen::Vector3d hover(0.0, 0.0, -4.0);
  FlipParams fp;
  fp.position_ned_m = hover;
  auto flip = std::make_shared<FlipTrajectory>(fp);
  SequenceBuilder builder;
  builder.at(0.0, std::make_shared<HoverTrajectory>(hover))
      .at(15.0, flip)
      .at(15.5, std::make_shared<HoverTrajectory>(hover));
  const TrajectorySequence seq = builder.build();
  EXPECT_EQ(seq.sample(14.9).mode, ReferenceMode::kPosition);
  EXPECT_EQ(seq.sample(15.2).mode, ReferenceMode::kAttitude);
  EXPECT_EQ(seq.sample(15.6).mode, ReferenceMode::kPosition);

  SequenceBuilder blended;
  blended.at(0.0, std::make_shared<HoverTrajectory>(hover)).at(15.0, flip, 0.2);
  EXPECT_THROW(blended.build(), std::invalid_argument);
}

TEST(Sequence, RejectsBadOrdering) {
  auto h = std::make_shared<HoverTrajectory>(Eigen::Vector3d::Zero());
  EXPECT_THROW(TrajectorySequence({{h, 1.0, 0.0}}), std::invalid_argument);
  EXPECT_THROW(TrajectorySequence({{h, 0.0, 0.0}, {h, 2.0, 1.0}, {h, 2.5, 0.0}}), std::invalid_argument);
  EXPECT_THROW(TrajectorySequence({{nullptr, 0.0, 0.0}}), std::invalid_argument);
  SequenceBuilder open;
  open.then(h);
  EXPECT_THROW(open.then(h), std::invalid_argument);
}

}  // namespace
}  // namespace tf::trajectory
