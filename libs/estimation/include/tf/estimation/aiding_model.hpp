#pragma once
// Measurement models of the aiding sensors, linearised in the filter's error state:
//   position  z = p                  H = [I 0 0 0 0 0]
//   velocity  z = v                  H = [0 I 0 0 0 0]
//   height    z = -p_z + b_baro      H = -e_pz + e_baro
//   yaw       z = atan2(R_10, R_00)  H = d yaw / d dtheta (body-frame error), the
//             innovation wrapped to (-pi, pi]
#include <Eigen/Core>

#include "tf/estimation/nav_state.hpp"
#include "tf/sensors/measurements.hpp"

namespace tf::estimation {

using AidingJacobian = Eigen::Matrix<double, Eigen::Dynamic, kErrorDim, Eigen::RowMajor, 3, kErrorDim>;
using AidingVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;

/// h(x) for the measurement's kind (rows() entries).
AidingVector predict_measurement(const NavState& x, sensors::AidingKind kind);

struct LinearisedAiding {
  AidingVector innovation;  ///< z - h(x), yaw wrapped
  AidingJacobian H;
  AidingVector noise_variance;  ///< diagonal of R
};

LinearisedAiding linearise(const NavState& x, const sensors::AidingMeasurement& z);

}  // namespace tf::estimation
