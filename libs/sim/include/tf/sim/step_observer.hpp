#pragma once
// A hook into the embedded runner: called once per lockstep step with everything the
// three roles computed, so a caller can emit what a distributed run would publish at
// that step (e.g. `trustfly sim --out` writes the topics to MCAP) without libs/sim
// knowing about DDS or files.
#include <cstdint>

#include "tf/sim/step_values.hpp"
#include "tf/sim/roles.hpp"

namespace tf::sim {

struct StepView {
  std::uint64_t step = 0;
  double time_s = 0.0;
  /// The last step (k = N): the plant publishes its state and the peers still answer it,
  /// but the plant does not integrate the answer any more.
  bool final_step = false;
  const PlantRole& plant;
  /// What the disturbance role computed from truth at t_k.
  const DisturbanceWrench& wrench;
  /// The controller after computing the command of this step (reference, status, learner).
  const ControllerRole& control;
  const ActuatorCommand& command;
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  /// Called after the command and the wrench of the step were computed, before the
  /// plant integrates them. An exception aborts the run.
  virtual void on_step(const StepView& view) = 0;
};

}  // namespace tf::sim
