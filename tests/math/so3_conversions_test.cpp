// Euler ZYX, quaternions and projection onto SO(3).
#include <gtest/gtest.h>

#include <numbers>

#include "so3_samples.hpp"
#include "tf/math/so3.hpp"

namespace tf::math {
namespace {

using test::kSampleCount;
using test::rotation_samples;
constexpr double kPi = std::numbers::pi;

Mat3 Rx(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }
Mat3 Ry(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 Rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }

TEST(So3Euler, RotationFromEulerIsRzRyRx) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (int k = 0; k < 10000; ++k) {
    const Vec3 e(u(rng), 0.5 * u(rng), u(rng));
    const Mat3 expected = Rz(e.z()) * Ry(e.y()) * Rx(e.x());
    EXPECT_LT((rotation_from_euler_zyx(e) - expected).norm(), 1e-15);
  }
}

TEST(So3Euler, EulerRoundTripAwayFromGimbalLock) {
  // Angles are recovered to 1e-12: the conditioning degrades like 1/cos(pitch), and
  // we stop at |pitch| = pi/2 - 1e-3, i.e. 1e3 * eps ~ 2e-13.
  std::mt19937_64 rng(32);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  std::uniform_real_distribution<double> pitch(-kPi / 2 + 1e-3, kPi / 2 - 1e-3);
  for (int k = 0; k < 10000; ++k) {
    const Vec3 e(u(rng), pitch(rng), u(rng));
    EXPECT_LT((euler_zyx_from_rotation(rotation_from_euler_zyx(e)) - e).norm(), 1e-12)
        << e.transpose();
  }
}

TEST(So3Euler, RotationRoundTripEverywhereIncludingGimbalLock) {
  for (const auto& s : rotation_samples(kSampleCount, 33)) {
    const Mat3 R = so3_exp(s.phi_rad);
    EXPECT_LT((rotation_from_euler_zyx(euler_zyx_from_rotation(R)) - R).norm(), 1e-14);
  }
  std::mt19937_64 rng(34);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  std::uniform_real_distribution<double> lg(-16.0, -1.0);
  for (int k = 0; k < 10000; ++k) {
    const double sign = (k % 2 == 0) ? 1.0 : -1.0;
    const double pitch = sign * (kPi / 2 - std::pow(10.0, lg(rng)));
    const Mat3 R = rotation_from_euler_zyx(Vec3(u(rng), pitch, u(rng)));
    const Vec3 e = euler_zyx_from_rotation(R);
    EXPECT_LT((rotation_from_euler_zyx(e) - R).norm(), 1e-14) << "pitch " << pitch;
    EXPECT_LE(std::abs(e.y()), kPi / 2);
  }
  // Exact lock: roll is set to 0 and the in-plane angle goes to yaw.
  const Mat3 R_lock = rotation_from_euler_zyx(Vec3(0.3, kPi / 2, 1.1));
  const Vec3 e_lock = euler_zyx_from_rotation(R_lock);
  EXPECT_LT((rotation_from_euler_zyx(e_lock) - R_lock).norm(), 1e-14);
}

TEST(So3Quaternion, HamiltonConventionAndPositiveScalar) {
  // exp(theta a) <-> q = (cos(theta/2), sin(theta/2) a), Hamilton, w >= 0.
  for (const auto& s : rotation_samples(kSampleCount, 35)) {
    const double theta = s.phi_rad.norm();
    const Eigen::Quaterniond q = quaternion_from_rotation(so3_exp(s.phi_rad));
    EXPECT_GE(q.w(), 0.0);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    const Vec3 axis = theta > 0.0 ? Vec3(s.phi_rad / theta) : Vec3::UnitX();
    Eigen::Vector4d expected(std::cos(0.5 * theta), 0.0, 0.0, 0.0);
    expected.tail<3>() = std::sin(0.5 * theta) * axis;
    const Eigen::Vector4d got(q.w(), q.x(), q.y(), q.z());
    double err = (got - expected).norm();
    if (expected(0) < 1e-8) {
      err = std::min(err, (got + expected).norm());  // w ~ 0: sign is free
    }
    EXPECT_LT(err, 1e-14) << "theta " << theta;
  }
}

TEST(So3Quaternion, RoundTripsAndComposition) {
  std::mt19937_64 rng(36);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 0; k < 10000; ++k) {
    Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
    Eigen::Quaterniond p(n(rng), n(rng), n(rng), n(rng));
    // Not normalised on purpose: rotation_from_quaternion normalises.
    const Mat3 Rq = rotation_from_quaternion(q);
    const Mat3 Rp = rotation_from_quaternion(p);
    EXPECT_LT((Rq.transpose() * Rq - Mat3::Identity()).norm(), 1e-14);
    EXPECT_LT((rotation_from_quaternion(q * p) - Rq * Rp).norm(), 1e-14);
    q.normalize();
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();
    const Eigen::Quaterniond q_back = quaternion_from_rotation(Rq);
    EXPECT_LT((q_back.coeffs() - q.coeffs()).norm(), 1e-14);
    EXPECT_LT((rotation_from_quaternion(q_back) - Rq).norm(), 1e-14);
  }
}

TEST(So3Projection, RecoversRotationFromPolarFactor) {
  // M = R (I + S) with S symmetric and small is a polar decomposition, so the nearest
  // rotation is exactly R.
  std::mt19937_64 rng(37);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (const auto& s : rotation_samples(kSampleCount, 38)) {
    const Mat3 R = so3_exp(s.phi_rad);
    Mat3 S;
    S << u(rng), u(rng), u(rng), 0, u(rng), u(rng), 0, 0, u(rng);
    S = (0.5 * (S + S.transpose())).eval();
    const Mat3 P = project_to_so3(R * (Mat3::Identity() + S));
    EXPECT_LT((P - R).norm(), 1e-14);
    EXPECT_NEAR(P.determinant(), 1.0, 1e-14);
  }
}

TEST(So3Projection, ReflectionMapsToProperRotation) {
  const Mat3 M = Vec3(1.0, 1.0, -1.0).asDiagonal();
  const Mat3 P = project_to_so3(M);
  EXPECT_NEAR(P.determinant(), 1.0, 1e-14);
  EXPECT_LT((P.transpose() * P - Mat3::Identity()).norm(), 1e-14);
}

}  // namespace
}  // namespace tf::math
