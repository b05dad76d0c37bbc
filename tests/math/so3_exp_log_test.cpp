// exp / log properties over seeded samples that include angles near 0 and near pi.
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "so3_samples.hpp"
#include "tf/math/so3.hpp"

namespace tf::math {
namespace {

using test::kSampleCount;
using test::rotation_samples;
constexpr double kPi = std::numbers::pi;

// Rounding-level tolerances. One matrix product or trig call costs ~1e-16 per entry;
// the formulas combine O(10) of them, so 1e-14 leaves an order of magnitude of margin.
constexpr double kRoundTripTol = 1e-14;

TEST(So3Exp, MatchesEigenAngleAxisAndIsARotation) {
  for (const auto& s : rotation_samples(kSampleCount, 1)) {
    const double theta = s.phi_rad.norm();
    const Mat3 R = so3_exp(s.phi_rad);
    EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), kRoundTripTol);
    EXPECT_NEAR(R.determinant(), 1.0, kRoundTripTol);
    // Independent reference: Eigen's axis-angle (valid for theta > 0).
    if (theta > 0.0) {
      const Mat3 R_ref = Eigen::AngleAxisd(theta, s.phi_rad / theta).toRotationMatrix();
      EXPECT_LT((R - R_ref).norm(), kRoundTripTol) << "theta " << theta;
    } else {
      EXPECT_EQ((R - Mat3::Identity()).norm(), 0.0);
    }
  }
}

TEST(So3Log, ExpOfLogIsIdentity) {
  double worst = 0.0;
  for (const auto& s : rotation_samples(kSampleCount, 2)) {
    const Mat3 R = so3_exp(s.phi_rad);
    const Vec3 phi = so3_log(R);
    EXPECT_LE(phi.norm(), kPi + 1e-15);
    worst = std::max(worst, (so3_exp(phi) - R).norm());
  }
  EXPECT_LT(worst, kRoundTripTol);
}

TEST(So3Log, ExpOfLogIsIdentityForRandomQuaternions) {
  // A second, exp-independent source of rotations.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 10000; ++k) {
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
    const Mat3 R = q.toRotationMatrix();
    EXPECT_LT((so3_exp(so3_log(R)) - R).norm(), kRoundTripTol);
  }
}

TEST(So3Log, LogOfExpIsIdentity) {
  // For |phi| < pi log inverts exp. Within ~1e-15 of pi exp(phi) and exp(-phi) are
  // equal to rounding, so there the sign cannot be recovered and both are accepted
  // (both are valid logarithms). Everything else must match to 1e-14 absolute, which
  // is the accuracy the thesis' 2.8 formula cannot reach near pi (it divides by
  // sin(theta)): this is the test of the symmetric-part axis recovery.
  constexpr double kSignAmbiguousDelta_rad = 1e-14;
  double worst = 0.0;
  for (const auto& s : rotation_samples(kSampleCount, 4)) {
    const Vec3 phi = so3_log(so3_exp(s.phi_rad));
    double err = (phi - s.phi_rad).norm();
    if (kPi - s.phi_rad.norm() < kSignAmbiguousDelta_rad) {
      err = std::min(err, (phi + s.phi_rad).norm());
    }
    worst = std::max(worst, err);
    EXPECT_LT(err, kRoundTripTol) << "theta " << s.phi_rad.norm() << " pi-theta "
                                  << kPi - s.phi_rad.norm();
  }
  EXPECT_LT(worst, kRoundTripTol);
}

TEST(So3Log, NearPiRecoversAxisAndSign) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 axis = test::random_unit_vector(rng);
    for (double delta : {1e-9, 3e-10, 1e-10, 1e-11, 1e-12, 1e-13}) {
      const Vec3 phi = (kPi - delta) * axis;
      const Vec3 log_phi = so3_log(so3_exp(phi));
      EXPECT_LT((log_phi - phi).norm(), kRoundTripTol) << "delta " << delta;
    }
  }
}

TEST(So3Log, ExactlyPiAndIdentity) {
  EXPECT_EQ(so3_log(Mat3::Identity()).norm(), 0.0);
  const Mat3 R_pi_x = Vec3(1.0, -1.0, -1.0).asDiagonal();
  const Vec3 phi = so3_log(R_pi_x);
  EXPECT_NEAR(phi.norm(), kPi, 1e-15);
  EXPECT_NEAR(std::abs(phi.x()), kPi, 1e-15);
  EXPECT_LT((so3_exp(phi) - R_pi_x).norm(), kRoundTripTol);
}

TEST(So3ExpLog, SeriesAndClosedFormAgreeAtThreshold) {
  // The series/closed-form switch is at 1e-2 rad. Just below and just above it both
  // branches must match the independent Eigen axis-angle reference to rounding.
  std::mt19937_64 rng(6);
  for (int k = 0; k < 1000; ++k) {
    const Vec3 axis = test::random_unit_vector(rng);
    for (double theta : {1e-2 * (1.0 - 1e-12), 1e-2 * (1.0 + 1e-12)}) {
      const Vec3 phi = theta * axis;
      const Mat3 R_ref = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
      EXPECT_LT((so3_exp(phi) - R_ref).norm(), 1e-15);
      EXPECT_LT((so3_log(R_ref) - phi).norm(), 1e-16);
    }
  }
}

TEST(So3Angle, GeodesicAngleBetween) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  for (const auto& s : rotation_samples(2000, 8)) {
    const Mat3 R_a = so3_exp(s.phi_rad);
    const double theta = angle(rng);
    const Mat3 R_b = R_a * so3_exp(theta * test::random_unit_vector(rng));
    EXPECT_NEAR(rotation_angle_between(R_a, R_b), theta, 1e-13);
    EXPECT_NEAR(rotation_angle_between(R_b, R_a), theta, 1e-13);
  }
}

}  // namespace
}  // namespace tf::math
