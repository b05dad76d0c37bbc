#include "tf/sim/external_reference.hpp"

#include <cmath>
#include <stdexcept>

#include "tf/params/checks.hpp"

namespace tf::sim {

using control::SetpointReject;
using control::SetpointVerdict;

namespace {

control::ReferenceShaperParams shaper_params(const control::ReferenceEnvelopeParams& e) {
  e.validate();
  return {e.step_max_m, e.approach_speed_mps, e.approach_acceleration_mps2};
}

}  // namespace

ExternalReference::ExternalReference(const control::ReferenceEnvelopeParams& envelope, std::uint32_t vehicle_id,
                                     double control_period_s, const control::FailsafeParams& failsafe)
    : envelope_(envelope),
      vehicle_id_(vehicle_id),
      control_period_s_(control_period_s),
      shaper_(shaper_params(envelope)),
      failsafe_(failsafe) {
  params::require_positive("control_period_s", control_period_s);
}

SetpointVerdict ExternalReference::refuse(const SetpointVerdict& verdict, double time_s) {
  ++counters_.rejected;
  ++counters_.by_reason[static_cast<std::size_t>(verdict.reason)];
  control::describe(verdict, counters_.last_reason);
  // Another vehicle's setpoint on a shared domain says nothing about ours.
  if (verdict.reason == SetpointReject::kWrongVehicle) return verdict;
  if (!current_) hold_pending_ = true;
  if (!refusing_since_s_) refusing_since_s_ = time_s;
  if (time_s - *refusing_since_s_ >= envelope_.reject_failsafe_s) failsafe_due_ = true;
  return verdict;
}

SetpointVerdict ExternalReference::offer(const ReceivedSetpoint& m, std::uint64_t step, double time_s,
                                         const trajectory::ReferencePoint& flown) {
  if (m.vehicle_id != vehicle_id_)
    return refuse({SetpointReject::kWrongVehicle, "vehicle_id", static_cast<double>(m.vehicle_id),
                   static_cast<double>(vehicle_id_)},
                  time_s);
  const double age_s = (static_cast<double>(step) - static_cast<double>(m.step)) * control_period_s_;
  if (!(std::abs(age_s) <= envelope_.max_age_s))
    return refuse({SetpointReject::kStale, "step", static_cast<double>(m.step), static_cast<double>(step)}, time_s);
  if (last_accepted_step_ && m.step < *last_accepted_step_)
    return refuse({SetpointReject::kOutOfOrder, "step", static_cast<double>(m.step),
                   static_cast<double>(*last_accepted_step_)},
                  time_s);
  if (!m.message_check.accepted()) return refuse(m.message_check, time_s);
  const trajectory::ReferencePoint& decoded = m.reference;
  if (const SetpointVerdict v = control::check_reference(decoded, envelope_); !v.accepted()) return refuse(v, time_s);

  ++counters_.accepted;
  if (shaper_.retarget(flown.position_ned_m, decoded.position_ned_m)) ++counters_.shaped;
  current_ = decoded;
  last_accepted_step_ = m.step;
  hold_pending_ = false;
  hold_.reset();
  refusing_since_s_.reset();
  failsafe_due_ = false;
  failsafe_.input_on_time(time_s);
  return {};
}

const trajectory::ReferencePoint* ExternalReference::reference(double time_s,
                                                               const dynamics::RigidBodyState& measured) {
  const double dt_s = last_time_s_ && time_s > *last_time_s_ ? time_s - *last_time_s_ : 0.0;
  last_time_s_ = time_s;
  if (failsafe_due_) {
    failsafe_.trigger(time_s, measured);
    failsafe_due_ = false;
  }
  if (failsafe_.active()) {
    in_failsafe_ = true;
    flown_ = failsafe_.reference(time_s);
    return &flown_;
  }
  if (in_failsafe_) {
    // Back from the failsafe: approach the newest setpoint from where the failsafe flew.
    in_failsafe_ = false;
    shaper_.reset();
    if (current_ && shaper_.retarget(flown_.position_ned_m, current_->position_ned_m)) ++counters_.shaped;
  }
  if (current_) {
    flown_ = *current_;
    shaper_.apply(flown_, dt_s);
    return &flown_;
  }
  if (hold_pending_ && !hold_) {
    trajectory::ReferencePoint hold;
    hold.position_ned_m = measured.position_ned_m;
    const Eigen::Matrix3d& R = measured.R_ned_from_body;
    hold.yaw_rad = std::atan2(R(1, 0), R(0, 0));
    hold_ = hold;
  }
  return hold_ ? &*hold_ : nullptr;
}

}  // namespace tf::sim
