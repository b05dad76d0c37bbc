#include "tf/disturbance/step_gust.hpp"

#include <cmath>
#include <numbers>

#include "validation.hpp"

namespace tf::disturbance {

void StepGustParams::validate() const {
  params::check_fields<StepGustParams>(*this, kStepGustFields, "StepGustParams.");
  if (!(std::isinf(hold_time_s) && hold_time_s > 0.0) && !ranges::kDurationS.contains(hold_time_s)) {
    params::fail_range("StepGustParams.hold_time_s", ranges::kDurationS.expected_value() + " (or +inf)", hold_time_s);
  }
}

StepGust::StepGust(const StepGustParams& params) : params_(params) { params_.validate(); }

namespace {
// (1 - cos) ramp from 0 at tau = 0 to 1 at tau = ramp; a step if ramp == 0.
double rise(double tau_s, double ramp_s) {
  if (tau_s < 0.0) return 0.0;
  if (tau_s >= ramp_s) return 1.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * tau_s / ramp_s));
}
}  // namespace

double StepGust::envelope(double time_s) const {
  const double tau = time_s - params_.start_time_s;
  const double fall_start = params_.ramp_time_s + params_.hold_time_s;  // may be +inf
  return rise(tau, params_.ramp_time_s) - rise(tau - fall_start, params_.ramp_time_s);
}

SourceOutput StepGust::evaluate(double time_s, const dynamics::RigidBodyState& /*state*/) const {
  SourceOutput out;
  out.wind_velocity_ned_mps = envelope(time_s) * params_.gust_ned_mps;
  return out;
}

}  // namespace tf::disturbance
