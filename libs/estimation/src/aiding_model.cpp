#include "tf/estimation/aiding_model.hpp"

#include <cmath>

namespace tf::estimation {

AidingVector predict_measurement(const NavState& x, sensors::AidingKind kind) {
  AidingVector h;
  switch (kind) {
    case sensors::AidingKind::kPositionNed:
      h = x.position_ned_m;
      break;
    case sensors::AidingKind::kVelocityNed:
      h = x.velocity_ned_mps;
      break;
    case sensors::AidingKind::kHeightUp:
      h.resize(1);
      h(0) = -x.position_ned_m.z() + x.barometer_bias_m;
      break;
    case sensors::AidingKind::kYaw:
      h.resize(1);
      h(0) = std::atan2(x.R_ned_from_body(1, 0), x.R_ned_from_body(0, 0));
      break;
  }
  return h;
}

LinearisedAiding linearise(const NavState& x, const sensors::AidingMeasurement& z) {
  LinearisedAiding out;
  const int rows = z.rows();
  out.innovation = z.value.head(rows) - predict_measurement(x, z.kind);
  out.noise_variance = z.noise_std.head(rows).cwiseProduct(z.noise_std.head(rows));
  out.H = AidingJacobian::Zero(rows, kErrorDim);
  switch (z.kind) {
    case sensors::AidingKind::kPositionNed:
      out.H.block<3, 3>(0, kIdxP).setIdentity();
      break;
    case sensors::AidingKind::kVelocityNed:
      out.H.block<3, 3>(0, kIdxV).setIdentity();
      break;
    case sensors::AidingKind::kHeightUp:
      out.H(0, kIdxP + 2) = -1.0;
      out.H(0, kIdxBaro) = 1.0;
      break;
    case sensors::AidingKind::kYaw: {
      // R exp(hat(d)) ~ R + R hat(d); its first column changes by R [0, d_z, -d_y]^T, so
      // dR_00 = R_01 d_z - R_02 d_y and dR_10 = R_11 d_z - R_12 d_y.
      const Eigen::Matrix3d& R = x.R_ned_from_body;
      const double c = R(0, 0);
      const double s = R(1, 0);
      const double n = c * c + s * s;
      out.H(0, kIdxTheta + 1) = (-c * R(1, 2) + s * R(0, 2)) / n;
      out.H(0, kIdxTheta + 2) = (c * R(1, 1) - s * R(0, 1)) / n;
      out.innovation(0) = std::remainder(out.innovation(0), 2.0 * M_PI);
      break;
    }
  }
  return out;
}

}  // namespace tf::estimation
