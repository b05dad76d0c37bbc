// The filter's Jacobians against central finite differences of the models they
// linearise, at random (seeded) states and inputs.
#include <gtest/gtest.h>

#include <random>

#include "tf/estimation/aiding_model.hpp"
#include "tf/estimation/nav_state.hpp"
#include "tf/math/so3.hpp"

namespace tf::estimation {
namespace {

NavState random_state(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto v3 = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)); };
  NavState x;
  x.position_ned_m = 3.0 * v3();
  x.velocity_ned_mps = 2.0 * v3();
  x.R_ned_from_body = math::so3_exp(2.0 * v3());
  x.gyro_bias_radps = 0.01 * v3();
  x.accel_bias_mps2 = 0.1 * v3();
  x.barometer_bias_m = u(rng);
  return x;
}

sensors::ImuSample random_imu(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  sensors::ImuSample s;
  s.angular_velocity_body_radps = Eigen::Vector3d(3 * u(rng), 3 * u(rng), 3 * u(rng));
  s.specific_force_body_mps2 = Eigen::Vector3d(2 * u(rng), 2 * u(rng), -9.81 + 2 * u(rng));
  return s;
}

TEST(EskfJacobians, TransitionMatrixMatchesFiniteDifferences) {
  std::mt19937_64 rng(20);
  const double dt = 0.004;  // coarse, so the exp/right-Jacobian terms matter
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const NavState x = random_state(rng);
    const sensors::ImuSample imu = random_imu(rng);
    const NavState y = propagate_nominal(x, imu, dt, 9.81);
    const ErrorMatrix F = transition_matrix(x, imu, dt);
    ErrorMatrix numeric;
    for (int j = 0; j < kErrorDim; ++j) {
      ErrorVector d = ErrorVector::Zero();
      d(j) = h;
      const ErrorVector plus = boxminus(propagate_nominal(boxplus(x, d), imu, dt, 9.81), y);
      const ErrorVector minus = boxminus(propagate_nominal(boxplus(x, -d), imu, dt, 9.81), y);
      numeric.col(j) = (plus - minus) / (2 * h);
    }
    EXPECT_LT((F - numeric).cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial << "\n" << (F - numeric);
  }
}

TEST(EskfJacobians, AidingJacobiansMatchFiniteDifferences) {
  std::mt19937_64 rng(21);
  const double h = 1e-6;
  for (auto kind : {sensors::AidingKind::kPositionNed, sensors::AidingKind::kVelocityNed,
                    sensors::AidingKind::kHeightUp, sensors::AidingKind::kYaw}) {
    for (int trial = 0; trial < 20; ++trial) {
      const NavState x = random_state(rng);
      sensors::AidingMeasurement z;
      z.kind = kind;
      z.value.setZero();
      z.value.head(z.rows()) = predict_measurement(x, kind);
      const LinearisedAiding lin = linearise(x, z);
      EXPECT_LT(lin.innovation.norm(), 1e-12);
      for (int j = 0; j < kErrorDim; ++j) {
        ErrorVector d = ErrorVector::Zero();
        d(j) = h;
        AidingVector diff = predict_measurement(boxplus(x, d), kind) - predict_measurement(boxplus(x, -d), kind);
        if (kind == sensors::AidingKind::kYaw) diff(0) = std::remainder(diff(0), 2 * M_PI);
        const AidingVector numeric = diff / (2 * h);
        EXPECT_LT((lin.H.col(j) - numeric).cwiseAbs().maxCoeff(), 1e-7)
            << "kind " << static_cast<int>(kind) << " trial " << trial << " column " << j;
      }
    }
  }
}

TEST(EskfJacobians, BoxplusAndBoxminusAreInverse) {
  std::mt19937_64 rng(22);
  std::normal_distribution<double> n(0.0, 0.3);
  for (int trial = 0; trial < 20; ++trial) {
    const NavState x = random_state(rng);
    ErrorVector d;
    for (int i = 0; i < kErrorDim; ++i) d(i) = n(rng);
    EXPECT_LT((boxminus(boxplus(x, d), x) - d).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace tf::estimation
