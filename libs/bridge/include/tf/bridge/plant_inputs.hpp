#pragma once
// What the plant accepts from the wire. A command whose rotor speeds are not finite or
// not within the rotor limits, or whose mode is outside the ControlMode enum, or a disturbance the plant cannot integrate (not finite,
// thrust ratio outside [0, 100]), is not an input: it is counted and treated as lost,
// as an ESC treats a corrupt frame (real time: the last valid input is held; lockstep:
// the valid input of the step is still waited for). Our controller and disturbance
// service never send such a sample, so a refused one was forged or corrupted.
#include <cstdint>

#include "tf/dynamics/vehicle_params.hpp"
#include "trustfly.h"

namespace tf::bridge {

class PlantInputs {
 public:
  explicit PlantInputs(const dynamics::RotorParams& rotor) : rotor_(rotor) {}

  /// True when the command may drive the rotors; counts a refusal.
  bool accept(const trustfly_ActuatorCommand& m);
  /// True when the wrench may be integrated; counts a refusal.
  bool accept(const trustfly_DisturbanceWrench& m);

  std::uint64_t commands_refused() const { return commands_refused_; }
  std::uint64_t wrenches_refused() const { return wrenches_refused_; }

 private:
  dynamics::RotorParams rotor_;
  std::uint64_t commands_refused_ = 0;
  std::uint64_t wrenches_refused_ = 0;
};

}  // namespace tf::bridge
