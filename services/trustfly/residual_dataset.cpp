#include "residual_dataset.hpp"

#include <stdexcept>
#include <string>

#include "tf/dynamics/mixer.hpp"
#include "tf/sim/roles.hpp"

namespace tf::cli {

ResidualDataset make_residual_dataset(const runlog::TrainingLog& log, const esn::NominalModel& model,
                                      const dynamics::VehicleParams& vehicle, double from_s, double until_s) {
  const dynamics::Mixer mixer(vehicle);
  esn::LabelMaker labels(model);
  std::vector<Eigen::Matrix<double, 10, 1>> inputs;
  std::vector<esn::Wrench6> targets;
  ResidualDataset out;
  Eigen::VectorXd u(esn::kQuadrotorInputCount);
  const runlog::TrainingSample* previous = nullptr;
  for (const runlog::TrainingSample& sample : log.samples) {
    esn::AppliedWrench applied;
    bool usable = previous != nullptr && previous->has_command;
    if (usable) {
      // The same function the online learner's applied wrench comes from.
      const dynamics::ThrustTorque w = sim::applied_wrench(mixer, previous->rotor_speed_cmd_radps);
      applied.thrust_N = w.thrust_N;
      applied.torque_body_Nm = w.torque_body_Nm;
    } else {
      labels.reset();  // no wrench for the interval: the next label starts afresh
    }
    const esn::LabelResult r = labels.push(sample.state, applied);
    // Stamps are sums of T_s: a nanosecond of slack keeps 27.99999999999 s out of a
    // span that ends at 28 s.
    constexpr double kSlack_s = 1e-9;
    if (previous != nullptr && previous->time_s >= from_s - kSlack_s && previous->time_s < until_s - kSlack_s) {
      if (usable && r.valid && r.step == previous->step) {
        esn::encode_input(previous->state, u);
        inputs.emplace_back(u);
        targets.push_back(r.label);
        out.steps.push_back(previous->step);
        out.times_s.push_back(previous->time_s);
      } else {
        ++out.skipped;
      }
    }
    previous = &sample;
  }
  out.inputs.resize(esn::kQuadrotorInputCount, static_cast<Eigen::Index>(inputs.size()));
  out.labels.resize(esn::kQuadrotorOutputCount, static_cast<Eigen::Index>(targets.size()));
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    out.inputs.col(static_cast<Eigen::Index>(i)) = inputs[i];
    out.labels.col(static_cast<Eigen::Index>(i)) = targets[i];
  }
  return out;
}

std::vector<esn::RecordedStep> recorded_steps(const runlog::TrainingLog& log, const dynamics::VehicleParams& vehicle,
                                              double until_s) {
  const dynamics::Mixer mixer(vehicle);
  std::vector<esn::RecordedStep> steps;
  const runlog::TrainingSample* previous = nullptr;
  for (const runlog::TrainingSample& sample : log.samples) {
    esn::RecordedStep s;
    s.state = sample.state;
    if (previous != nullptr) {
      if (!previous->has_command) {
        throw std::runtime_error(log.path + ": step " + std::to_string(previous->step) +
                                 " has no actuator command logged; the frozen readout needs every step's wrench");
      }
      const dynamics::ThrustTorque w = sim::applied_wrench(mixer, previous->rotor_speed_cmd_radps);
      s.applied_over_previous_interval.thrust_N = w.thrust_N;
      s.applied_over_previous_interval.torque_body_Nm = w.torque_body_Nm;
    }
    steps.push_back(s);
    constexpr double kSlack_s = 1e-9;  // stamps are sums of T_s (residual_dataset.hpp)
    if (sample.time_s >= until_s - kSlack_s) break;
    previous = &sample;
  }
  return steps;
}

}  // namespace tf::cli
