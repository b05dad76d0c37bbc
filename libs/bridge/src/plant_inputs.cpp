#include "tf/bridge/plant_inputs.hpp"

#include "tf/bridge/messages.hpp"
#include "tf/dynamics/motor_lag.hpp"
#include "tf/dynamics/plant.hpp"

namespace tf::bridge {

bool PlantInputs::accept(const trustfly_ActuatorCommand& m) {
  // The plant integrates the rotor speeds only; the rest of the command is logged, and
  // a mode outside the enum would not convert (bridge::actuator_command).
  const dynamics::RotorSpeeds w{m.rotor_speed_cmd_radps[0], m.rotor_speed_cmd_radps[1], m.rotor_speed_cmd_radps[2],
                                m.rotor_speed_cmd_radps[3]};
  const bool known_mode = m.mode >= trustfly_CONTROL_MODE_POSITION && m.mode <= trustfly_CONTROL_MODE_FAILSAFE_DESCENT;
  if (known_mode && dynamics::rotor_command_in_range(rotor_, w)) return true;
  ++commands_refused_;
  return false;
}

bool PlantInputs::accept(const trustfly_DisturbanceWrench& m) {
  if (all_finite(m) && dynamics::disturbance_in_range(disturbance_total(m))) return true;
  ++wrenches_refused_;
  return false;
}

}  // namespace tf::bridge
