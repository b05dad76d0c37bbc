#include "tf/esn/esp_trajectories.hpp"

#include <random>
#include <string>

#include "esp_runs.hpp"
#include "validation.hpp"

namespace tf::esn {

EspTrajectories esp_trajectories(const DeepReservoir& reservoir, const Eigen::MatrixXd& inputs,
                                 const EspOptions& options, int unit) {
  options.validate();
  const int nl = reservoir.layer_count();
  const int nr = reservoir.units_per_layer();
  detail::require_int("esp_trajectories unit", unit, 0, nr - 1);
  const int washout = detail::checked_esp_washout(reservoir, inputs, options, "esp_trajectories");
  const Eigen::Index steps = inputs.cols();
  const int nic = options.initial_conditions;

  EspTrajectories out;
  out.unit = unit;
  for (int l = 0; l < nl; ++l) {
    out.unit_state.emplace_back(steps, nic + 1);
    out.distance.emplace_back(steps, nic);
  }
  DeepReservoir run = reservoir;
  const Eigen::MatrixXd reference = detail::reference_trajectory(run, inputs, [&](Eigen::Index k) {
    for (int l = 0; l < nl; ++l) out.unit_state[static_cast<std::size_t>(l)](k, 0) = run.layer_state(l)(unit);
  });
  // The same draws, in the same order, as esp_index() (detail::set_random_initial_state).
  std::mt19937_64 rng(options.seed);
  Eigen::VectorXd initial(nr);
  for (int j = 0; j < nic; ++j) {
    detail::set_random_initial_state(run, rng, options.initial_state_amplitude, initial);
    for (Eigen::Index k = 0; k < steps; ++k) {
      run.update(inputs.col(k));
      for (int l = 0; l < nl; ++l) {
        const Eigen::Index offset = static_cast<Eigen::Index>(l) * nr;
        out.unit_state[static_cast<std::size_t>(l)](k, j + 1) = run.layer_state(l)(unit);
        out.distance[static_cast<std::size_t>(l)](k, j) =
            (reference.col(k).segment(offset, nr) - run.features().segment(offset, nr)).norm();
      }
    }
  }
  out.report.initial_conditions = nic;
  out.report.washout_steps = washout;
  out.report.steps = static_cast<int>(steps);
  for (int l = 0; l < nl; ++l) {
    const Eigen::MatrixXd& d = out.distance[static_cast<std::size_t>(l)];
    // (5.13): mean over k = N_w+1..N (0-based rows N_w..N-1), then over the N_ic runs.
    out.report.index_per_layer.push_back(d.bottomRows(steps - washout).colwise().mean().mean());
    out.report.spectral_radius_per_layer.push_back(reservoir.spectral_radius(l));
  }
  return out;
}

}  // namespace tf::esn
