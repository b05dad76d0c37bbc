#include "tf/analysis/flight_log.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace tf::analysis {

void FlightLog::sort_and_check() {
  auto fail = [&](const std::string& what) { throw std::runtime_error(source + ": " + what); };
  if (measured.size() != measured_time_s.size()) fail("internal: measured states and times differ in count");
  std::vector<std::size_t> order(measured.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return measured[a].step < measured[b].step; });
  std::vector<esn::StateSample> states;
  std::vector<double> times;
  for (const std::size_t i : order) {
    states.push_back(measured[i]);
    times.push_back(measured_time_s[i]);
  }
  measured = std::move(states);
  measured_time_s = std::move(times);
  for (std::size_t i = 1; i < measured.size(); ++i) {
    if (measured[i].step != measured[i - 1].step + 1) {
      fail("trustfly/state/measured: expected consecutive steps, got step " + std::to_string(measured[i - 1].step) +
           " followed by " + std::to_string(measured[i].step) +
           (measured[i].step == measured[i - 1].step ? " (a second vehicle or writer?)" : " (samples missing)"));
    }
  }
  std::stable_sort(snapshots.begin(), snapshots.end(),
                   [](const LoggedSnapshot& a, const LoggedSnapshot& b) { return a.step < b.step; });
  for (std::size_t i = 0; i < snapshots.size(); ++i) {
    const LoggedSnapshot& s = snapshots[i];
    const std::string where = "trustfly/learner/esn_weights at step " + std::to_string(s.step) + ": ";
    if (s.output_count <= 0 || s.feature_count <= 0 ||
        s.weights_rowmajor.size() != static_cast<std::size_t>(s.output_count) * static_cast<std::size_t>(s.feature_count)) {
      fail(where + "expected output_count x feature_count = " + std::to_string(s.output_count) + " x " +
           std::to_string(s.feature_count) + " weights, got " + std::to_string(s.weights_rowmajor.size()));
    }
    if (i > 0) {
      const LoggedSnapshot& p = snapshots[i - 1];
      if (s.output_count != p.output_count || s.feature_count != p.feature_count) {
        fail(where + "expected the shape of the earlier snapshots (" + std::to_string(p.output_count) + " x " +
             std::to_string(p.feature_count) + "), got " + std::to_string(s.output_count) + " x " +
             std::to_string(s.feature_count));
      }
      if (s.version <= p.version) {
        fail(where + "expected versions to increase, got " + std::to_string(s.version) + " after " +
             std::to_string(p.version));
      }
    }
  }
  std::stable_sort(disturbances.begin(), disturbances.end(),
                   [](const LoggedDisturbance& a, const LoggedDisturbance& b) { return a.step < b.step; });
}

}  // namespace tf::analysis
