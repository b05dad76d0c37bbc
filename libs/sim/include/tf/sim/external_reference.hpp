#pragma once
// What the controller does with trustfly/reference/setpoint: every sample is checked
// (vehicle id, age of its step, order, mode, finite fields, the reference envelope)
// before it replaces the reference; a refused one is counted with its reason and the
// last valid reference is kept (or, when there is none yet, the position where the
// vehicle was is held). Setpoints refused without a valid one in between for
// reject_failsafe_s start the failsafe (level, then a slow descent); valid ones for the
// failsafe's recovery time end it. A valid jump is approached, not stepped
// (ReferenceShaper). Time is the controller's simulation time, so a lockstep run with
// the same setpoints is the same run. Allocation-free after construction.
#include <array>
#include <cstdint>
#include <optional>

#include "tf/control/failsafe.hpp"
#include "tf/control/reference_envelope.hpp"
#include "tf/control/reference_shaper.hpp"
#include "tf/dynamics/types.hpp"
#include "tf/trajectory/reference_point.hpp"

namespace tf::sim {

struct SetpointCounters {
  std::uint32_t accepted = 0;
  std::uint32_t rejected = 0;
  /// Accepted jumps beyond step_max_m that were approached instead of stepped to.
  std::uint32_t shaped = 0;
  /// Indexed by control::SetpointReject.
  std::array<std::uint32_t, control::kSetpointRejectCount> by_reason{};
  /// describe() of the newest refusal ("" before the first), NUL-terminated.
  std::array<char, 64> last_reason{};
};

/// One received trustfly/reference/setpoint as libs/bridge decodes it
/// (bridge::received_setpoint): its stamp, the verdict of the checks only the message
/// itself can show (mode enum, every double finite, unit quaternion), and the decoded
/// reference when that verdict accepts.
struct ReceivedSetpoint {
  std::uint32_t vehicle_id = 0;
  std::uint64_t step = 0;
  control::SetpointVerdict message_check;
  trajectory::ReferencePoint reference;  ///< valid only when message_check.accepted()
};

class ExternalReference {
 public:
  /// Throws std::invalid_argument if the envelope is invalid or control_period_s <= 0.
  ExternalReference(const control::ReferenceEnvelopeParams& envelope, std::uint32_t vehicle_id,
                    double control_period_s, const control::FailsafeParams& failsafe = {});

  /// One received setpoint. `step` and `time_s`: the controller's current step (the
  /// newest state it answered) and its simulation time; `flown`: the reference the
  /// controller flew for it (a jump is shaped from there).
  control::SetpointVerdict offer(const ReceivedSetpoint& m, std::uint64_t step, double time_s,
                                 const trajectory::ReferencePoint& flown);

  /// The reference for the measured state at time_s, or nullptr while no setpoint has
  /// arrived (the scenario's trajectory is flown). Valid until the next call.
  const trajectory::ReferencePoint* reference(double time_s, const dynamics::RigidBodyState& measured);

  /// Some setpoint of this vehicle arrived (valid or not): the external source took over.
  bool active() const { return current_.has_value() || hold_pending_ || hold_.has_value(); }
  /// A stream of refused setpoints put the vehicle in the failsafe.
  control::FailsafePhase failsafe_phase(double time_s) const { return failsafe_.phase(time_s); }
  bool failsafe_active() const { return failsafe_.active(); }
  const SetpointCounters& counters() const { return counters_; }
  const control::ReferenceEnvelopeParams& envelope() const { return envelope_; }

 private:
  control::SetpointVerdict refuse(const control::SetpointVerdict& verdict, double time_s);

  control::ReferenceEnvelopeParams envelope_;
  std::uint32_t vehicle_id_;
  double control_period_s_;
  control::ReferenceShaper shaper_;
  control::Failsafe failsafe_;
  SetpointCounters counters_;
  std::optional<trajectory::ReferencePoint> current_;  ///< newest valid setpoint, unshaped
  std::optional<std::uint64_t> last_accepted_step_;
  bool hold_pending_ = false;                       ///< refused with no valid one yet
  std::optional<trajectory::ReferencePoint> hold_;  ///< the held position then
  std::optional<double> refusing_since_s_;          ///< first refusal since the last valid one
  bool failsafe_due_ = false;
  bool in_failsafe_ = false;
  std::optional<double> last_time_s_;
  trajectory::ReferencePoint flown_;
};

}  // namespace tf::sim
