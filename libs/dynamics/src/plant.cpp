#include "tf/dynamics/plant.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "tf/dynamics/motor_lag.hpp"
#include "tf/dynamics/plant_model.hpp"
#include "tf/dynamics/rkmk4.hpp"
#include "validation.hpp"

namespace tf::dynamics {
namespace {

/// Scheduled changes closer than this to a step boundary take effect at the boundary
/// instead of splitting off a sliver of a step, s.
constexpr double kTimeEpsilon_s = 1e-9;

void validate_initial_state(const RigidBodyState& x) {
  if (!x.position_ned_m.allFinite())
    detail::fail_range("initial position_ned_m", "finite", x.position_ned_m.norm());
  if (!x.velocity_ned_mps.allFinite())
    detail::fail_range("initial velocity_ned_mps", "finite", x.velocity_ned_mps.norm());
  if (!x.angular_velocity_body_radps.allFinite()) {
    detail::fail_range("initial angular_velocity_body_radps", "finite", x.angular_velocity_body_radps.norm());
  }
  const Eigen::Matrix3d& R = x.R_ned_from_body;
  const double orthogonality_error = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  if (!R.allFinite() || !(orthogonality_error <= 1e-9) || !(R.determinant() > 0.0)) {
    detail::fail_range("initial R_ned_from_body (|R^T R - I|)", "a rotation matrix (<= 1e-9, det +1)",
                       orthogonality_error);
  }
}

void validate_disturbance(const DisturbanceInput& d) {
  if (!d.force_ned_N.allFinite())
    detail::fail_range("disturbance.force_ned_N", "finite", d.force_ned_N.norm());
  if (!d.torque_body_Nm.allFinite())
    detail::fail_range("disturbance.torque_body_Nm", "finite", d.torque_body_Nm.norm());
  if (!d.wind_velocity_ned_mps.allFinite()) {
    detail::fail_range("disturbance.wind_velocity_ned_mps", "finite", d.wind_velocity_ned_mps.norm());
  }
  detail::require_closed("disturbance.thrust_ratio", d.thrust_ratio, 0.0, 100.0);
}

}  // namespace

bool disturbance_in_range(const DisturbanceInput& d) {
  return d.force_ned_N.allFinite() && d.torque_body_Nm.allFinite() && d.wind_velocity_ned_mps.allFinite() &&
         d.thrust_ratio >= 0.0 && d.thrust_ratio <= 100.0;
}

void PlantOptions::validate() const {
  params::check_fields<PlantOptions>(*this, kPlantFields);
  ground_contact.validate();
  validate_mass_schedule(mass_schedule);
  if (initial_rotor_speed_radps) {
    for (std::size_t i = 0; i < 4; ++i) {
      detail::require_closed("initial_rotor_speed_radps[" + std::to_string(i) + "]",
                             (*initial_rotor_speed_radps)[i], 0.0, 1e5);
    }
  }
}

Plant::Plant(const VehicleParams& vehicle, const RigidBodyState& initial_state, PlantOptions options)
    : vehicle_(detail::validated(vehicle)),
      options_(detail::validated(std::move(options))),
      mixer_(vehicle_),
      mass_(MassProperties::from(vehicle_.mass_kg, vehicle_.inertia_kgm2)),
      state_(initial_state) {
  validate_initial_state(initial_state);
  contact_events_.reserve(8);  // step() then never allocates in practice
  apply_due_mass_changes(0.0);

  on_ground_ = options_.ground_contact.plane &&
               state_.position_ned_m.z() >= -options_.ground_contact.contact_tolerance_m;
  if (on_ground_) state_ = resting_state(state_);

  RotorSpeeds initial_speed{};
  if (options_.initial_rotor_speed_radps) {
    initial_speed = *options_.initial_rotor_speed_radps;
  } else if (on_ground_) {
    initial_speed.fill(vehicle_.rotor.min_speed_radps);
  } else {
    initial_speed = hover_rotor_speeds(vehicle_, mass_.mass_kg);
  }
  rotor_speed_radps_ = clamp_rotor_speed_command(vehicle_.rotor, initial_speed);
  commanded_rotor_speed_radps_ = rotor_speed_radps_;
  update_specific_force(DisturbanceInput{});
}

StateDerivative Plant::derivative(const RigidBodyState& x, const RotorSpeeds& rotor_speed_radps,
                                  const DisturbanceInput& disturbance) const {
  return plant_derivative(vehicle_, mixer_, mass_, x, rotor_speed_radps, disturbance);
}

void Plant::step(double control_period_s, const RotorSpeeds& commanded_rotor_speed_radps,
                 const DisturbanceInput& disturbance) {
  detail::require_open_closed("control_period_s", control_period_s, 0.0, 10.0);
  validate_disturbance(disturbance);
  commanded_rotor_speed_radps_ = clamp_rotor_speed_command(vehicle_.rotor, commanded_rotor_speed_radps);
  contact_events_.clear();

  // Equal sub-steps no longer than physics_step_max_s; the relative slack keeps a period
  // that is an exact multiple (0.01 / 0.001) from rounding up to one extra step.
  const double ratio = control_period_s / options_.physics_step_max_s;
  const auto substeps =
      std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(ratio * (1.0 - 1e-12))));
  const double start_time_s = time_s_;
  const double substep_s = control_period_s / static_cast<double>(substeps);
  for (std::int64_t k = 1; k < substeps; ++k) {
    advance_to(start_time_s + substep_s * static_cast<double>(k), disturbance);
  }
  advance_to(start_time_s + control_period_s, disturbance);  // the exact end, no accumulated rounding
  update_specific_force(disturbance);
}

void Plant::advance_to(double target_time_s, const DisturbanceInput& disturbance) {
  // A scheduled change strictly inside this step splits it, so m and J switch exactly at
  // the scheduled time rather than at the next physics-step boundary.
  const MassPropertiesSchedule& schedule = options_.mass_schedule;
  while (next_mass_change_ < schedule.size() &&
         schedule[next_mass_change_].time_s < target_time_s - kTimeEpsilon_s) {
    const double change_time_s = schedule[next_mass_change_].time_s;
    if (change_time_s > time_s_ + kTimeEpsilon_s) {
      integrate(change_time_s - time_s_, disturbance);
      time_s_ = change_time_s;
    }
    apply_due_mass_changes(time_s_ + kTimeEpsilon_s);
  }
  if (target_time_s > time_s_) integrate(target_time_s - time_s_, disturbance);
  time_s_ = target_time_s;
  apply_due_mass_changes(time_s_ + kTimeEpsilon_s);
}

void Plant::apply_due_mass_changes(double up_to_time_s) {
  const MassPropertiesSchedule& schedule = options_.mass_schedule;
  bool changed = false;
  double mass_kg = mass_.mass_kg;
  Eigen::Matrix3d inertia_kgm2 = mass_.inertia_kgm2;
  while (next_mass_change_ < schedule.size() && schedule[next_mass_change_].time_s <= up_to_time_s) {
    const MassPropertiesChange& change = schedule[next_mass_change_++];
    if (change.mass_kg) mass_kg = *change.mass_kg;
    if (change.inertia_kgm2) inertia_kgm2 = *change.inertia_kgm2;
    changed = true;
  }
  if (changed) mass_ = MassProperties::from(mass_kg, inertia_kgm2);
}

void Plant::integrate(double step_s, const DisturbanceInput& disturbance) {
  const RotorSpeedNodes nodes =
      rotor_speed_nodes(vehicle_.rotor, rotor_speed_radps_, commanded_rotor_speed_radps_, step_s);
  ++physics_step_count_;

  if (on_ground_) {
    // Lift-off test at the start of the step: does the net vertical force point up?
    const StateDerivative at_rest = derivative(state_, nodes.start_radps, disturbance);
    if (!(at_rest.acceleration_ned_mps2.z() < 0.0)) {
      rotor_speed_radps_ = nodes.end_radps;  // the rotors spin up while the legs carry the weight
      return;
    }
    on_ground_ = false;
    landed_ = false;
    contact_events_.push_back({ContactEventKind::kTakeOff, time_s_, 0.0});
  }

  state_ = rkmk4_step(state_, step_s, [&](Rk4Node node, double /*offset_s*/, const RigidBodyState& x) {
    const RotorSpeeds& speeds = node == Rk4Node::kStart ? nodes.start_radps
                                : node == Rk4Node::kMid ? nodes.mid_radps
                                                        : nodes.end_radps;
    return plant_derivative(vehicle_, mixer_, mass_, x, speeds, disturbance);
  });
  rotor_speed_radps_ = nodes.end_radps;

  if (options_.ground_contact.plane && state_.position_ned_m.z() > 0.0) touch_down(time_s_ + step_s);
}

void Plant::touch_down(double time_s) {
  const double speed_mps = state_.velocity_ned_mps.norm();
  const GroundContactParams& ground = options_.ground_contact;
  const bool soft = speed_mps <= ground.landing_speed_max_mps;
  const double tilt_rad = tilt_from_vertical_rad(state_.R_ned_from_body);
  if (!crash_ && (speed_mps > ground.touchdown_speed_max_mps || tilt_rad > ground.ground_tilt_max_rad)) {
    crash_ = Crash{time_s, speed_mps, tilt_rad};
  }
  contact_events_.push_back(
      {soft ? ContactEventKind::kLanding : ContactEventKind::kHardTouchdown, time_s, speed_mps});
  state_ = resting_state(state_);
  on_ground_ = true;
  landed_ = soft;
  if (soft) ++landing_count_;
}

void Plant::update_specific_force(const DisturbanceInput& disturbance) {
  Eigen::Vector3d acceleration_ned_mps2 = Eigen::Vector3d::Zero();
  if (!on_ground_) {
    acceleration_ned_mps2 = derivative(state_, rotor_speed_radps_, disturbance).acceleration_ned_mps2;
  }
  specific_force_body_mps2_ =
      tf::dynamics::specific_force_body_mps2(state_, acceleration_ned_mps2, vehicle_.gravity_mps2);
}

}  // namespace tf::dynamics
