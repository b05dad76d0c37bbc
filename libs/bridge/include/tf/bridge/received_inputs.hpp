#pragma once
// What the plant's measured states and the controller's commands must be before a
// consumer uses them: trustfly-learner (states and commands, before they enter its
// training window) and trustfly-controller (states, before they reach the law). The
// learner trains the readout that the controller flies (thesis Ch. 5), so a sample it
// learns from steers the vehicle one retrain later: a NaN or a 1e300 in the window makes
// every readout for window_samples steps useless; a state of the last step ends the
// controller's run; a state from the future makes the genuine ones look stale.
// A measured state is accepted when
//   - it is of the consumer's vehicle;
//   - every double is finite (bridge::all_finite);
//   - it is physically plausible (ReceivedInputLimits: position, speed, body rates,
//     acceleration, rotor speeds within the rotor limits, a rotation matrix, a mass);
//   - its step is within the scenario and its time is that step's (step x period, within
//     half a period), so step and time advance together;
//   - its step is newer than the newest state accepted (a replayed or duplicated step is
//     refused), and at most max_step_jump newer: 1 in lockstep, where the plant publishes
//     every step in order, so that a forged future state cannot be accepted and leave the
//     learner waiting for a command that does not exist yet. A larger jump is refused
//     unless resync_states states in a row continue from it (a learner that joins late,
//     or states lost in real time, see such a gap once; a single forged future state
//     does not stall the consumer).
// A command is accepted when it is of the consumer's vehicle, every double is finite, its
// rotor speeds are within the rotor limits (what the plant accepts, bridge::PlantInputs),
// its time is its step's, and its step is neither older than the newest state accepted by
// more than command_lag_max_steps (a flood of stale commands would push the genuine ones
// out of the pairing) nor ahead of it by more than command_lead_max_steps (command k
// follows state k; a forged future command would make the pairing give up waiting for
// the genuine one). Both bounds are relative to the states, which commands cannot move.
//
// These checks refuse samples that cannot be the plant's or the controller's. A forger
// that sends plausible samples with the right steps is not refused: only an
// authenticated domain can tell who sent a sample (docs/trust.md). Allocation-free.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "tf/dynamics/vehicle_params.hpp"
#include "trustfly.h"

namespace tf::bridge {

/// Physical plausibility, not a flight envelope: far beyond anything a small quadrotor
/// flies, close enough that the learner's least squares stay well inside double range.
struct ReceivedInputLimits {
  double position_max_m = 1e4;         ///< |each NED coordinate|
  double speed_max_mps = 100.0;        ///< |v_ned|
  double angular_rate_max_radps = 100.0;
  double acceleration_max_mps2 = 1000.0;
  double rotation_tolerance = 1e-6;   ///< max |R^T R - I| entry
  double mass_max_kg = 1000.0;        ///< and > 0
  /// A genuine gap larger than this (a late joiner, states lost in real time) costs
  /// resync_states states.
  std::uint64_t max_step_jump_lockstep = 1;
  std::uint64_t max_step_jump_realtime = 100;
  std::uint64_t resync_states = 3;
  /// A command's step against the newest accepted state: states are taken before
  /// commands, in batches of 64, so a genuine command is at most a batch ahead; a learner
  /// that is behind pairs states with commands up to its backlog old.
  std::uint64_t command_lead_max_steps = 64;
  std::uint64_t command_lag_max_steps = 256;
};

/// Why a sample was refused. Append only (counts are reported by index).
enum class InputReject : std::uint8_t {
  kNone = 0,
  kWrongVehicle = 1,
  kNotFinite = 2,
  kOutOfRange = 3,
  kStepTime = 4,     ///< time is not the step's, or the step is past the scenario's end
  kOutOfOrder = 5,   ///< not newer than the newest accepted state (replayed, duplicated, stale)
  kStepJump = 6,     ///< a state too far ahead, or a command too far from the states
};
inline constexpr std::size_t kInputRejectCount = 7;

/// Short name of a reason ("wrong vehicle", "not finite", ...).
const char* to_string(InputReject reason);

struct InputCounts {
  std::uint64_t refused = 0;
  std::array<std::uint64_t, kInputRejectCount> by_reason{};
};

class ReceivedInputs {
 public:
  /// `last_step`: the scenario's last step (ScenarioSpec::step_count()); `lockstep`: the
  /// run's mode (it sets the step jump). Throws std::invalid_argument if
  /// control_period_s <= 0.
  ReceivedInputs(std::uint32_t vehicle_id, double control_period_s, std::uint64_t last_step,
                 const dynamics::RotorParams& rotor, bool lockstep, const ReceivedInputLimits& limits = {});

  /// kNone when the state may be learned from; otherwise counts the refusal.
  InputReject accept(const trustfly_VehicleState& m);
  /// kNone when the command may be paired with a state; otherwise counts the refusal.
  InputReject accept(const trustfly_ActuatorCommand& m);

  const InputCounts& states() const { return states_; }
  const InputCounts& commands() const { return commands_; }
  std::uint64_t refused() const { return states_.refused + commands_.refused; }

  /// "refused states 3 (not finite 1, out of order 2), commands 1 (wrong vehicle 1)",
  /// "" when nothing was refused; NUL-terminated, truncated to fit. No allocation.
  void describe(std::span<char> out) const;

 private:
  InputReject check_state(const trustfly_VehicleState& m);
  InputReject check_command(const trustfly_ActuatorCommand& m) const;
  static InputReject count(InputCounts& counts, InputReject reason);

  std::uint32_t vehicle_id_;
  double control_period_s_;
  std::uint64_t last_step_;
  dynamics::RotorParams rotor_;
  ReceivedInputLimits limits_;
  std::uint64_t max_step_jump_;
  bool any_state_ = false;
  std::uint64_t newest_step_ = 0;  ///< of the newest accepted state
  // A run of states continuing a refused jump (see the file comment).
  std::uint64_t jump_next_step_ = 0;
  std::uint64_t jump_run_ = 0;
  InputCounts states_;
  InputCounts commands_;
};

}  // namespace tf::bridge
