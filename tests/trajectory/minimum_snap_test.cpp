#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/LU>

#include "tf/trajectory/minimum_snap.hpp"
#include "finite_difference.hpp"

namespace tf::trajectory {
namespace {

using Coeffs = MinimumSnapTrajectory::SegmentCoefficients;

MinimumSnapParams square_with_yaw() {
  MinimumSnapParams p;
  p.waypoints = {{{0.0, 0.0, -2.0}, 0.0},  {{3.0, 0.0, -2.5}, 0.5}, {{3.0, 4.0, -3.0}, 1.0},
                 {{0.0, 4.0, -2.0}, 0.2},  {{0.0, 0.0, -2.0}, 0.0}};
  p.segment_durations_s = {2.0, 3.0, 2.5, 3.5};
  return p;
}

double falling(int k, int n) {
  double f = 1.0;
  for (int i = 0; i < n; ++i) f *= k - i;
  return f;
}

/// Independent construction: one 7th-order polynomial per segment from its two end
/// points' derivatives 0..3 (Hermite), in normalised time.
Coeffs hermite_segment(const Eigen::Matrix<double, 4, 4>& start, const Eigen::Matrix<double, 4, 4>& end,
                       double T) {
  // start(n, j): n-th time derivative of output j at the segment start.
  Eigen::Matrix<double, 8, 8> A = Eigen::Matrix<double, 8, 8>::Zero();
  Eigen::Matrix<double, 8, 4> b;
  for (int n = 0; n < 4; ++n) {
    for (int k = n; k < 8; ++k) {
      A(n, k) = (k == n) ? falling(k, n) : 0.0;        // s = 0
      A(4 + n, k) = falling(k, n);                      // s = 1
    }
    b.row(n) = std::pow(T, n) * start.row(n);
    b.row(4 + n) = std::pow(T, n) * end.row(n);
  }
  return A.partialPivLu().solve(b);
}

/// Derivatives 0..3 of all four outputs of `traj` at time t, from sample().
Eigen::Matrix<double, 4, 4> derivatives_at(const MinimumSnapTrajectory& traj, double t) {
  const ReferencePoint r = traj.sample(t);
  Eigen::Matrix<double, 4, 4> d = Eigen::Matrix<double, 4, 4>::Zero();
  for (int n = 0; n < 4; ++n) {
    d.block<1, 3>(n, 0) = r.position_derivative(n).transpose();
  }
  d(0, 3) = r.yaw_rad;
  d(1, 3) = r.yaw_rate_radps;
  d(2, 3) = r.yaw_acceleration_radps2;
  return d;
}

TEST(MinimumSnap, SingleRestToRestSegmentIsTheKnownPolynomial) {
  MinimumSnapParams p;
  p.waypoints = {{{0.0, 0.0, 0.0}, 0.0}, {{2.0, -1.0, -3.0}, 1.0}};
  p.segment_durations_s = {4.0};
  const MinimumSnapTrajectory traj(p);
  // Rest-to-rest in derivatives 1..3: q(s) = 35 s^4 - 84 s^5 + 70 s^6 - 20 s^7.
  for (double t = 0.0; t <= 4.0; t += 0.25) {
    const double s = t / 4.0;
    const double q = 35 * std::pow(s, 4) - 84 * std::pow(s, 5) + 70 * std::pow(s, 6) - 20 * std::pow(s, 7);
    EXPECT_LT((traj.sample(t).position_ned_m - q * Eigen::Vector3d(2.0, -1.0, -3.0)).norm(), 1e-10) << t;
    EXPECT_NEAR(traj.sample(t).yaw_rad, q, 1e-10);
  }
}

TEST(MinimumSnap, PassesThroughWaypointsWithPrescribedBoundaryDerivatives) {
  MinimumSnapParams p = square_with_yaw();
  p.start_derivatives_ned[0] = Eigen::Vector3d(0.5, 0.0, 0.0);
  p.end_derivatives_ned[1] = Eigen::Vector3d(0.0, 0.2, 0.0);
  const MinimumSnapTrajectory traj(p);
  const auto& knots = traj.knot_times_s();
  ASSERT_EQ(knots.size(), 5u);
  EXPECT_DOUBLE_EQ(traj.duration_s(), 11.0);
  for (std::size_t i = 0; i < p.waypoints.size(); ++i) {
    EXPECT_LT((traj.sample(knots[i]).position_ned_m - p.waypoints[i].position_ned_m).norm(), 1e-9) << i;
    EXPECT_NEAR(traj.sample(knots[i]).yaw_rad, p.waypoints[i].yaw_rad, 1e-9) << i;
  }
  EXPECT_LT((traj.sample(0.0).velocity_ned_mps - Eigen::Vector3d(0.5, 0.0, 0.0)).norm(), 1e-9);
  EXPECT_LT(traj.sample(0.0).acceleration_ned_mps2.norm(), 1e-9);
  EXPECT_LT(traj.sample(0.0).jerk_ned_mps3.norm(), 1e-9);
  EXPECT_LT(traj.sample(11.0).velocity_ned_mps.norm(), 1e-9);
  EXPECT_LT((traj.sample(11.0).acceleration_ned_mps2 - Eigen::Vector3d(0.0, 0.2, 0.0)).norm(), 1e-9);
  // After the end the trajectory holds the last point at rest.
  EXPECT_LT((traj.sample(20.0).position_ned_m - p.waypoints.back().position_ned_m).norm(), 1e-9);
  EXPECT_LT(traj.sample(20.0).velocity_ned_mps.norm(), 1e-15);
}

TEST(MinimumSnap, ContinuousToSnapAtInteriorWaypointsAndDerivativesMatchFd) {
  const MinimumSnapTrajectory traj(square_with_yaw());
  const auto& knots = traj.knot_times_s();
  for (std::size_t i = 1; i + 1 < knots.size(); ++i) {
    testing::expect_continuous_at(traj, knots[i], "min-snap knot " + std::to_string(i), 1e-9, 1e-6);
  }
  // Derivatives 5 and 6 (not exposed in ReferencePoint) are continuous too: compare the
  // polynomials on both sides of each knot directly.
  const auto& c = traj.coefficients();
  for (std::size_t i = 0; i + 1 < c.size(); ++i) {
    const double Ta = knots[i + 1] - knots[i];
    const double Tb = knots[i + 2] - knots[i + 1];
    for (int n = 5; n <= 6; ++n) {
      Eigen::Matrix<double, 1, 4> left = Eigen::Matrix<double, 1, 4>::Zero();
      for (int k = n; k < 8; ++k) left += falling(k, n) * c[i].row(k);
      const Eigen::Matrix<double, 1, 4> right = falling(n, n) * c[i + 1].row(n);
      EXPECT_LT((left / std::pow(Ta, n) - right / std::pow(Tb, n)).norm(), 1e-7) << "knot " << i + 1 << " n " << n;
    }
  }
  for (double t = 0.1; t < traj.duration_s(); t += 0.43) {
    testing::expect_derivatives_match_finite_differences(traj, t, "min-snap");
  }
}

TEST(MinimumSnap, SnapCostMatchesNumericalIntegration) {
  const MinimumSnapTrajectory traj(square_with_yaw());
  // Composite Simpson on each segment (integrand is a polynomial of degree 6 per
  // segment, Simpson with 200 panels is accurate to ~1e-9 relative).
  double integral = 0.0;
  const auto& knots = traj.knot_times_s();
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const int n = 200;
    const double h = (knots[i + 1] - knots[i]) / n;
    for (int j = 0; j <= n; ++j) {
      // Stay inside the segment at its end point (the knot belongs to the next one).
      const double t = knots[i] + std::min(j * h, knots[i + 1] - knots[i] - 1e-12);
      const double w = (j == 0 || j == n) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0);
      integral += w * h / 3.0 * traj.sample(t).snap_ned_mps4.squaredNorm();
    }
  }
  EXPECT_NEAR(traj.snap_cost(), integral, 1e-6 * integral);
}

TEST(MinimumSnap, CostIsBelowEveryPerturbedFeasibleTrajectory) {
  const MinimumSnapParams p = square_with_yaw();
  const MinimumSnapTrajectory traj(p);
  const auto& knots = traj.knot_times_s();
  const std::size_t n_seg = knots.size() - 1;
  std::vector<Eigen::Matrix<double, 4, 4>> knot_derivs;
  for (std::size_t i = 0; i <= n_seg; ++i) {
    knot_derivs.push_back(derivatives_at(traj, knots[i]));
  }
  // The C^3 Hermite reconstruction from the optimal knot derivatives must reproduce
  // the optimum (same cost); perturbing the free interior derivatives 1..3 gives other
  // feasible trajectories through the same waypoints, which must all cost more.
  std::mt19937_64 rng(20240601);
  std::normal_distribution<double> noise(0.0, 0.3);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Eigen::Matrix<double, 4, 4>> d = knot_derivs;
    if (trial > 0) {
      for (std::size_t i = 1; i < n_seg; ++i) {
        for (int n = 1; n < 4; ++n) {
          for (int j = 0; j < 3; ++j) d[i](n, j) += noise(rng);
        }
      }
    }
    double cost = 0.0;
    for (std::size_t i = 0; i < n_seg; ++i) {
      const double T = knots[i + 1] - knots[i];
      cost += segment_snap_cost(hermite_segment(d[i], d[i + 1], T), T);
    }
    if (trial == 0) {
      EXPECT_NEAR(cost, traj.snap_cost(), 1e-8 * cost);
    } else {
      EXPECT_GT(cost, traj.snap_cost()) << "trial " << trial;
    }
  }
}

TEST(MinimumSnap, TimeAllocationAndValidation) {
  std::vector<Waypoint> w = {{{0, 0, -1}, 0.0}, {{4, 0, -1}, 0.0}, {{4, 0.1, -1}, 3.0}};
  const std::vector<double> T = allocate_segment_durations(w, 2.0, 1.5, 0.5);
  ASSERT_EQ(T.size(), 2u);
  EXPECT_DOUBLE_EQ(T[0], 2.0);  // 4 m at 2 m/s
  EXPECT_DOUBLE_EQ(T[1], 2.0);  // 3 rad at 1.5 rad/s dominates 0.1 m
  MinimumSnapParams p;
  p.waypoints = w;
  const MinimumSnapTrajectory allocated(p);
  EXPECT_NEAR(allocated.duration_s(), 4.0 / 1.0 + 3.0 / 1.0, 1e-12);

  MinimumSnapParams bad;
  bad.waypoints = {{{0, 0, 0}, 0.0}};
  EXPECT_THROW(MinimumSnapTrajectory{bad}, std::invalid_argument);
  MinimumSnapParams wrong_count = square_with_yaw();
  wrong_count.segment_durations_s.pop_back();
  try {
    MinimumSnapTrajectory{wrong_count};
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("segment_durations_s"), std::string::npos);
  }
}

}  // namespace
}  // namespace tf::trajectory
