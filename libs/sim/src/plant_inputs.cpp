#include "tf/sim/plant_inputs.hpp"

#include "tf/bridge/messages.hpp"
#include "tf/dynamics/motor_lag.hpp"
#include "tf/dynamics/plant.hpp"

namespace tf::sim {

bool PlantInputs::accept(const trustfly_ActuatorCommand& m) {
  // The plant integrates the rotor speeds only; the rest of the command is logged.
  const dynamics::RotorSpeeds w{m.rotor_speed_cmd_radps[0], m.rotor_speed_cmd_radps[1], m.rotor_speed_cmd_radps[2],
                                m.rotor_speed_cmd_radps[3]};
  if (dynamics::rotor_command_in_range(rotor_, w)) return true;
  ++commands_refused_;
  return false;
}

bool PlantInputs::accept(const trustfly_DisturbanceWrench& m) {
  if (bridge::all_finite(m) && dynamics::disturbance_in_range(bridge::disturbance_total(m))) return true;
  ++wrenches_refused_;
  return false;
}

}  // namespace tf::sim
