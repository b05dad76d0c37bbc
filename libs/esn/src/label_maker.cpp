#include "tf/esn/label_maker.hpp"

#include <Eigen/Eigenvalues>

#include "tf/math/so3.hpp"
#include "validation.hpp"

namespace tf::esn {

void NominalModel::validate() const {
  detail::require_open_closed("model.mass_kg", mass_kg, 0.0, 1e4);
  if (!inertia_kgm2.allFinite()) {
    detail::fail_range("model.inertia_kgm2", "a finite matrix", inertia_kgm2.norm());
  }
  const double asymmetry = (inertia_kgm2 - inertia_kgm2.transpose()).norm();
  if (asymmetry > 1e-9 * inertia_kgm2.norm()) {
    detail::fail_range("model.inertia_kgm2 (|J - J^T|)", "a symmetric matrix", asymmetry);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia_kgm2, Eigen::EigenvaluesOnly);
  detail::require_open_closed("model.inertia_kgm2 (smallest principal moment)", eig.eigenvalues()(0), 0.0, 1e6);
  detail::require_closed("model.gravity_mps2", gravity_mps2, 0.0, 100.0);
  detail::require_open_closed("model.sample_time_s", sample_time_s, 0.0, 10.0);
}

Wrench6 make_label(const NominalModel& model, const StateSample& previous, const StateSample& current,
                   const AppliedWrench& applied_from_previous) {
  const double m = model.mass_kg;
  const Eigen::Matrix3d& J = model.inertia_kgm2;
  const double ts = model.sample_time_s;
  // Rotor force in NED at the start of the interval (5.5a): R [0, 0, -T].
  const Eigen::Vector3d f_u_ned_N =
      previous.R_ned_from_body * Eigen::Vector3d(0.0, 0.0, -applied_from_previous.thrust_N);
  const Eigen::Vector3d gravity_ned_N(0.0, 0.0, m * model.gravity_mps2);
  const Eigen::Vector3d& w0 = previous.angular_velocity_body_radps;
  Wrench6 label;
  if (model.label_source == NominalModel::LabelSource::kSpecificForce) {
    label.head<3>() = m * current.acceleration_ned_mps2 - gravity_ned_N - f_u_ned_N;
  } else {
    label.head<3>() = m * (current.velocity_ned_mps - previous.velocity_ned_mps) / ts - gravity_ned_N - f_u_ned_N;
  }
  label.tail<3>() = J * (current.angular_velocity_body_radps - w0) / ts + math::hat(w0) * (J * w0) -
                    applied_from_previous.torque_body_Nm;
  return label;
}

LabelMaker::LabelMaker(const NominalModel& model) : model_(model) { model_.validate(); }

LabelResult LabelMaker::push(const StateSample& current, const AppliedWrench& applied_from_previous) {
  LabelResult result;
  if (!all_finite(current)) {
    // A broken sample must not become the reference for the next label either.
    has_previous_ = false;
    return result;
  }
  if (has_previous_ && current.step == previous_.step + 1 && all_finite(applied_from_previous)) {
    result.label = make_label(model_, previous_, current, applied_from_previous);
    result.step = previous_.step;
    result.valid = result.label.allFinite();
  }
  previous_ = current;
  has_previous_ = true;
  return result;
}

}  // namespace tf::esn
