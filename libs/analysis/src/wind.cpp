#include "tf/analysis/wind.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace tf::analysis {
namespace {

bool names_wind(const std::string& source) {
  std::string lower = source;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.find("wind") != std::string::npos;
}

double component_wind_force(const LoggedDisturbance& d) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const LoggedComponent& c : d.components) {
    if (names_wind(c.source)) sum += c.force_ned_N;
  }
  return sum.norm();
}

}  // namespace

WindMeasure parse_wind_measure(const std::string& text) {
  if (text == "auto") return WindMeasure::kAuto;
  if (text == "velocity") return WindMeasure::kVelocity;
  if (text == "wind-force") return WindMeasure::kWindComponentForce;
  if (text == "force") return WindMeasure::kTotalForce;
  throw std::invalid_argument("--wind: expected one of auto, velocity, wind-force, force; got '" + text + "'");
}

double WindSeries::at(std::uint64_t step) const {
  if (magnitude.empty()) return 0.0;
  if (step < first_step) return magnitude.front();
  const std::uint64_t i = std::min<std::uint64_t>(step - first_step, magnitude.size() - 1);
  return magnitude[static_cast<std::size_t>(i)];
}

WindSeries wind_series(const FlightLog& log, WindMeasure requested) {
  if (log.measured.empty()) throw std::runtime_error(log.source + ": trustfly/state/measured: no samples");
  if (log.disturbances.empty() || log.disturbances.front().step > log.measured.front().step) {
    throw std::runtime_error(log.source + ": trustfly/disturbance/wrench: expected a sample at or before step " +
                             std::to_string(log.measured.front().step) + " to colour the plots by wind");
  }
  bool any_velocity = false;
  std::set<std::string> wind_sources;
  for (const LoggedDisturbance& d : log.disturbances) {
    any_velocity = any_velocity || d.wind_velocity_ned_mps.squaredNorm() > 0.0;
    for (const LoggedComponent& c : d.components) {
      if (names_wind(c.source)) wind_sources.insert(c.source);
    }
  }
  WindSeries w;
  w.measure = requested;
  if (requested == WindMeasure::kAuto) {
    w.measure = any_velocity ? WindMeasure::kVelocity
                             : (!wind_sources.empty() ? WindMeasure::kWindComponentForce : WindMeasure::kTotalForce);
  }
  if (w.measure == WindMeasure::kWindComponentForce && wind_sources.empty()) {
    throw std::runtime_error(log.source +
                             ": --wind wind-force: no disturbance component has 'wind' in its source name");
  }
  switch (w.measure) {
    case WindMeasure::kVelocity:
      w.column = "wind_speed_mps";
      w.label = "|wind velocity| (m/s)";
      break;
    case WindMeasure::kWindComponentForce:
      w.column = "wind_force_N";
      w.label = "|wind force| (N)";
      for (const std::string& s : wind_sources) w.components += (w.components.empty() ? "" : ",") + s;
      break;
    default:
      w.column = "disturbance_force_N";
      w.label = "|lumped disturbance force| (N)";
      break;
  }
  w.first_step = log.measured.front().step;
  std::size_t d = 0;
  for (const esn::StateSample& s : log.measured) {
    while (d + 1 < log.disturbances.size() && log.disturbances[d + 1].step <= s.step) ++d;
    const LoggedDisturbance& sample = log.disturbances[d];
    double value = 0.0;
    if (w.measure == WindMeasure::kVelocity) {
      value = sample.wind_velocity_ned_mps.norm();
    } else if (w.measure == WindMeasure::kWindComponentForce) {
      value = component_wind_force(sample);
    } else {
      value = sample.force_ned_N.norm();
    }
    w.magnitude.push_back(value);
  }
  return w;
}

}  // namespace tf::analysis
