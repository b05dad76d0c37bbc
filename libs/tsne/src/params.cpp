#include "tf/tsne/params.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "tf/params/checks.hpp"

namespace tf::tsne {

const char* to_string(Method method) {
  switch (method) {
    case Method::kAuto:
      return "auto";
    case Method::kExact:
      return "exact";
    case Method::kBarnesHut:
      return "barnes-hut";
  }
  return "?";
}

void TsneParams::validate() const {
  params::require_closed("tsne.perplexity", perplexity, 1.0, 1e6);
  params::require_int("tsne.iterations", iterations, 1, 1000000);
  params::require_int("tsne.exaggeration_iterations", exaggeration_iterations, 0, iterations);
  params::require_closed("tsne.early_exaggeration", early_exaggeration, 1.0, 1000.0);
  params::require_open_closed("tsne.learning_rate", learning_rate, 0.0, 1e6);
  params::require_closed("tsne.initial_momentum", initial_momentum, 0.0, 0.999);
  params::require_closed("tsne.final_momentum", final_momentum, 0.0, 0.999);
  params::require_int("tsne.momentum_switch_iteration", momentum_switch_iteration, 0, iterations);
  params::require_open_closed("tsne.min_gain", min_gain, 0.0, 1.0);
  params::require_int("tsne.exact_max_points", exact_max_points, 2, 100000);
  params::require_closed("tsne.theta", theta, 0.0, 2.0);
  params::require_int("tsne.max_input_dims", max_input_dims, 2, 100000);
  params::require_open_closed("tsne.initial_stddev", initial_stddev, 0.0, 1e3);
  params::require_int("tsne.kl_every", kl_every, 0, iterations);
  params::require_open_closed("tsne.entropy_tolerance_nats", entropy_tolerance_nats, 0.0, 1.0);
  params::require_int("tsne.max_bisection_steps", max_bisection_steps, 1, 10000);
}

void TsneParams::validate_for(int point_count) const {
  validate();
  params::require_int("tsne point count", point_count, 3, 10000000);
  // ln(N - 1) is the largest entropy a conditional over N - 1 neighbours can reach.
  if (!(perplexity < static_cast<double>(point_count - 1))) {
    params::fail_range("tsne.perplexity", "< N - 1 = " + std::to_string(point_count - 1) + " for " +
                                              std::to_string(point_count) + " points",
                       perplexity);
  }
}

Method TsneParams::resolved_method(int point_count) const {
  if (method != Method::kAuto) return method;
  return point_count <= exact_max_points ? Method::kExact : Method::kBarnesHut;
}

int TsneParams::neighbour_count(int point_count) const {
  const int by_perplexity = static_cast<int>(std::floor(3.0 * perplexity));
  return std::min(point_count - 1, std::max(by_perplexity, 1));
}

}  // namespace tf::tsne
