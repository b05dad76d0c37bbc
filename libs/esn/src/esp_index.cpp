#include "tf/esn/esp_index.hpp"

#include <random>
#include <string>

#include "esp_runs.hpp"
#include "validation.hpp"

namespace tf::esn {

void EspOptions::validate() const {
  detail::require_int("esp.initial_conditions", initial_conditions, 1, 1000000);
  detail::require_open_closed("esp.initial_state_amplitude", initial_state_amplitude, 0.0, 1e6);
  detail::require_int("esp.washout_steps (-1 = reservoir's)", washout_steps, -1, 1000000000);
}

EspReport esp_index(const DeepReservoir& reservoir, const Eigen::MatrixXd& inputs, const EspOptions& options) {
  options.validate();
  const int nl = reservoir.layer_count();
  const int nr = reservoir.units_per_layer();
  const int washout = detail::checked_esp_washout(reservoir, inputs, options, "esp_index");
  const Eigen::Index steps = inputs.cols();

  // Reference trajectory from the zero state, all layers stacked: (N_l N_r) x N.
  DeepReservoir run = reservoir;
  const Eigen::MatrixXd reference = detail::reference_trajectory(run, inputs, [](Eigen::Index) {});

  EspReport report;
  report.index_per_layer.assign(static_cast<std::size_t>(nl), 0.0);
  report.initial_conditions = options.initial_conditions;
  report.washout_steps = washout;
  report.steps = static_cast<int>(steps);
  for (int l = 0; l < nl; ++l) {
    report.spectral_radius_per_layer.push_back(reservoir.spectral_radius(l));
  }

  std::mt19937_64 rng(options.seed);
  Eigen::VectorXd initial(nr);
  const double averaged = static_cast<double>(steps - washout);
  for (int j = 0; j < options.initial_conditions; ++j) {
    detail::set_random_initial_state(run, rng, options.initial_state_amplitude, initial);
    std::vector<double> distance_sum(static_cast<std::size_t>(nl), 0.0);
    for (Eigen::Index k = 0; k < steps; ++k) {
      run.update(inputs.col(k));
      if (k < washout) {  // k is 0-based: sample k+1 of (5.13); keep k+1 > N_w
        continue;
      }
      for (int l = 0; l < nl; ++l) {
        const Eigen::Index offset = static_cast<Eigen::Index>(l) * nr;
        distance_sum[static_cast<std::size_t>(l)] +=
            (reference.col(k).segment(offset, nr) - run.features().segment(offset, nr)).norm();
      }
    }
    for (int l = 0; l < nl; ++l) {
      report.index_per_layer[static_cast<std::size_t>(l)] += distance_sum[static_cast<std::size_t>(l)] / averaged;
    }
  }
  for (double& index : report.index_per_layer) {
    index /= options.initial_conditions;
  }
  return report;
}

}  // namespace tf::esn
