#pragma once
// What esp_index() and esp_trajectories() share (5.13): the input checks, the reference
// run from the zero state, and the random initial states of the perturbed runs. One copy,
// so that the trajectories use exactly the index's initial states (same options, same
// random stream, same draw order). Internal.
#include <random>
#include <string>

#include <Eigen/Core>

#include "tf/esn/deep_reservoir.hpp"
#include "tf/esn/esp_index.hpp"
#include "validation.hpp"

namespace tf::esn::detail {

/// The washout N_w of the computation (the options', or the reservoir's when -1), after
/// checking that `inputs` has the reservoir's input rows and more columns than N_w;
/// errors name `caller`.
inline int checked_esp_washout(const DeepReservoir& reservoir, const Eigen::MatrixXd& inputs,
                               const EspOptions& options, const std::string& caller) {
  const int washout = options.washout_steps >= 0 ? options.washout_steps : reservoir.config().washout_steps;
  if (inputs.rows() != reservoir.input_count()) {
    fail_range(caller + " inputs.rows()", "input_count = " + std::to_string(reservoir.input_count()), inputs.rows());
  }
  if (inputs.cols() <= washout) {
    fail_range(caller + " inputs.cols()", "more than the washout (" + std::to_string(washout) + ")", inputs.cols());
  }
  return washout;
}

/// Runs `run` from the zero state over `inputs`: the reference trajectory, all layers
/// stacked, (N_l N_r) x N. `each_step(k)` is called after step k's update.
template <class EachStep>
Eigen::MatrixXd reference_trajectory(DeepReservoir& run, const Eigen::MatrixXd& inputs, EachStep&& each_step) {
  run.reset();
  Eigen::MatrixXd reference(static_cast<Eigen::Index>(run.layer_count()) * run.units_per_layer(), inputs.cols());
  for (Eigen::Index k = 0; k < inputs.cols(); ++k) {
    run.update(inputs.col(k));
    reference.col(k) = run.features().head(reference.rows());
    each_step(k);
  }
  return reference;
}

/// Resets `run` and sets every layer's state to the next draw of one initial condition:
/// uniform in [-amplitude, amplitude), layer by layer, unit by unit. `scratch` holds N_r.
inline void set_random_initial_state(DeepReservoir& run, std::mt19937_64& rng, double amplitude,
                                     Eigen::VectorXd& scratch) {
  run.reset();
  for (int l = 0; l < run.layer_count(); ++l) {
    for (Eigen::Index i = 0; i < run.units_per_layer(); ++i) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // [0, 1), 53 bits
      scratch(i) = amplitude * (2.0 * u - 1.0);
    }
    run.set_layer_state(l, scratch);
  }
}

}  // namespace tf::esn::detail
