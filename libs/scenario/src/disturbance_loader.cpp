#include "tf/scenario/disturbance_loader.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "tf/disturbance/constant_wind.hpp"
#include "tf/disturbance/constant_wrench.hpp"
#include "tf/disturbance/dryden_turbulence.hpp"
#include "tf/disturbance/gaussian_force.hpp"
#include "tf/disturbance/periodic_wind.hpp"
#include "tf/disturbance/sinusoidal_wrench.hpp"
#include "tf/disturbance/step_gust.hpp"

namespace tf::scenario {
namespace {

using config::Node;
namespace dist = tf::disturbance;

// Accepted ranges. They are plausibility bounds for a small multirotor scenario, wide
// enough for every thesis profile and narrow enough to catch unit slips (degrees for
// radians, km/h for m/s, ms for s). The README's "Scenario keys" lists the same numbers.
struct Range {
  double min;
  double max;
};
constexpr Range kAirSpeedMps{-60.0, 60.0};  // wind components, mean/amplitude speeds
constexpr Range kForceN{-1000.0, 1000.0};
constexpr Range kTorqueNm{-100.0, 100.0};
constexpr Range kFrequencyHz{0.0, 100.0};
constexpr Range kPhaseRad{-2.0 * std::numbers::pi, 2.0 * std::numbers::pi};
constexpr Range kDirection{-1000.0, 1000.0};  // normalised by the source
constexpr Range kTimeS{0.0, 86400.0};         // instants after the start of the run
constexpr Range kDurationS{0.0, 86400.0};
constexpr Range kPulseMeanS{-86400.0, 86400.0};  // a pulse may peak before t = 0
constexpr Range kPulseSigmaS{1e-3, 86400.0};
constexpr Range kDrydenW20Mps{0.0, 60.0};
constexpr Range kDrydenSigmaMps{0.0, 30.0};
constexpr Range kDrydenLengthM{1.0, 10000.0};
constexpr Range kDrydenMinAirspeedMps{0.01, 60.0};
constexpr Range kDrydenMinAltitudeM{0.1, 304.8};  // up to 1000 ft, the model's ceiling
constexpr Range kRotorHeightM{-1.0, 1.0};
constexpr Range kMaxThrustRatio{1.0, 100.0};
constexpr Range kPropRadiusM{0.005, 2.0};
constexpr Range kPropSpacingM{0.01, 10.0};

double number(const Node& map, std::string_view key, Range r) { return map.number(key, r.min, r.max); }
double number_or(const Node& map, std::string_view key, double fallback, Range r) {
  return map.number_or(key, fallback, r.min, r.max);
}

[[noreturn]] void fail_range(const Node& node, Range r, double got) {
  std::ostringstream msg;
  msg << "expected a number in [" << r.min << ", " << r.max << "], got " << got;
  node.fail(msg.str());
}

/// Three numbers, each in `r`; an out-of-range entry is reported at that entry.
Eigen::Vector3d vector3(const Node& map, std::string_view key, Range r) {
  (void)map.numbers(key, 3);  // type and length, with the config layer's messages
  const std::vector<Node> entries = map.child(key).elements();
  Eigen::Vector3d out;
  for (Eigen::Index i = 0; i < 3; ++i) {
    const Node& e = entries[static_cast<std::size_t>(i)];
    const double v = e.as<double>();
    if (v < r.min || v > r.max) fail_range(e, r, v);
    out(i) = v;
  }
  return out;
}

Eigen::Vector3d vector3_or(const Node& map, std::string_view key, const Eigen::Vector3d& fallback, Range r) {
  return map.has(key) ? vector3(map, key, r) : fallback;
}

/// Runs the struct's own checks (cross-field ones such as a zero wind direction that
/// per-key ranges cannot see) and reports them at `node`.
template <class Params>
void validate_at(const Node& node, const Params& params) {
  try {
    params.validate();
  } catch (const std::invalid_argument& e) {
    node.fail(e.what());
  }
}

std::vector<std::string> keys_with_common(std::initializer_list<std::string_view> type_keys) {
  std::vector<std::string> keys = {"name", "type"};
  for (auto k : type_keys) keys.emplace_back(k);
  return keys;
}

dist::ConstantWindParams parse_constant_wind(const Node& n) {
  n.expect_keys(keys_with_common({"wind_ned_mps"}));
  dist::ConstantWindParams p;
  p.wind_ned_mps = vector3(n, "wind_ned_mps", kAirSpeedMps);
  return p;
}

dist::PeriodicWindParams parse_periodic_wind(const Node& n) {
  n.expect_keys(keys_with_common({"direction_ned", "mean_speed_mps", "amplitude_mps", "frequency_hz", "phase_rad"}));
  dist::PeriodicWindParams p;
  p.direction_ned = vector3(n, "direction_ned", kDirection);
  p.mean_speed_mps = number(n, "mean_speed_mps", kAirSpeedMps);
  p.amplitude_mps = number(n, "amplitude_mps", kAirSpeedMps);
  p.frequency_hz = number(n, "frequency_hz", kFrequencyHz);
  p.phase_rad = number_or(n, "phase_rad", 0.0, kPhaseRad);
  return p;
}

dist::StepGustParams parse_step_gust(const Node& n) {
  n.expect_keys(keys_with_common({"gust_ned_mps", "start_time_s", "ramp_time_s", "hold_time_s"}));
  dist::StepGustParams p;
  p.gust_ned_mps = vector3(n, "gust_ned_mps", kAirSpeedMps);
  p.start_time_s = number(n, "start_time_s", kTimeS);
  p.ramp_time_s = number_or(n, "ramp_time_s", 0.0, kDurationS);
  // A permanent step is spelled out ("forever") rather than implied by a missing key.
  const Node hold = n.child("hold_time_s");
  if (hold.yaml().IsScalar() && hold.yaml().Scalar() == "forever") {
    p.hold_time_s = std::numeric_limits<double>::infinity();
  } else {
    p.hold_time_s = number(n, "hold_time_s", kDurationS);
  }
  return p;
}

dist::DrydenParams parse_dryden(const Node& n) {
  dist::DrydenParams p;
  const std::string mode = n.choice_or("mode", "low_altitude", {"low_altitude", "fixed"});
  // The scale keys of the other mode would be silently ignored, so they are unknown keys.
  if (mode == "low_altitude") {
    n.expect_keys(keys_with_common(
        {"mode", "wind_speed_at_6m_mps", "mean_wind_ned_mps", "min_airspeed_mps", "min_altitude_m"}));
    p.mode = dist::DrydenScaleMode::kLowAltitude;
    p.wind_speed_at_6m_mps = number(n, "wind_speed_at_6m_mps", kDrydenW20Mps);
  } else {
    n.expect_keys(keys_with_common(
        {"mode", "sigma_uvw_mps", "length_uvw_m", "mean_wind_ned_mps", "min_airspeed_mps", "min_altitude_m"}));
    p.mode = dist::DrydenScaleMode::kFixed;
    p.fixed_scales.sigma_uvw_mps = vector3(n, "sigma_uvw_mps", kDrydenSigmaMps);
    p.fixed_scales.length_uvw_m = vector3(n, "length_uvw_m", kDrydenLengthM);
  }
  p.mean_wind_ned_mps = vector3_or(n, "mean_wind_ned_mps", Eigen::Vector3d::Zero(), kAirSpeedMps);
  p.min_airspeed_mps = number_or(n, "min_airspeed_mps", p.min_airspeed_mps, kDrydenMinAirspeedMps);
  p.min_altitude_m = number_or(n, "min_altitude_m", p.min_altitude_m, kDrydenMinAltitudeM);
  // No seed key: the runner reseeds every source from the run seed (sim::disturbance_seed),
  // so a per-file seed would be overwritten anyway.
  return p;
}

void require_one_of(const Node& n, std::string_view a, std::string_view b) {
  if (!n.has(a) && !n.has(b)) {
    n.fail("expected '" + std::string(a) + "' and/or '" + std::string(b) + "'");
  }
}

dist::ConstantWrenchParams parse_constant_wrench(const Node& n) {
  n.expect_keys(keys_with_common({"force_ned_N", "torque_body_Nm"}));
  require_one_of(n, "force_ned_N", "torque_body_Nm");
  dist::ConstantWrenchParams p;
  p.force_ned_N = vector3_or(n, "force_ned_N", Eigen::Vector3d::Zero(), kForceN);
  p.torque_body_Nm = vector3_or(n, "torque_body_Nm", Eigen::Vector3d::Zero(), kTorqueNm);
  return p;
}

/// {offset, amplitude, frequency_hz, phase_rad}; the unit of offset and amplitude is the
/// one of the enclosing key (N or N m), whose range `value_range` is.
dist::Sinusoid3 parse_sinusoid3(const Node& n, Range value_range) {
  n.expect_keys({"offset", "amplitude", "frequency_hz", "phase_rad"});
  dist::Sinusoid3 s;
  s.offset = vector3_or(n, "offset", Eigen::Vector3d::Zero(), value_range);
  s.amplitude = vector3(n, "amplitude", value_range);
  s.frequency_hz = vector3(n, "frequency_hz", kFrequencyHz);
  s.phase_rad = vector3_or(n, "phase_rad", Eigen::Vector3d::Zero(), kPhaseRad);
  return s;
}

dist::SinusoidalWrenchParams parse_sinusoidal_wrench(const Node& n) {
  n.expect_keys(keys_with_common({"force_ned_N", "torque_body_Nm"}));
  require_one_of(n, "force_ned_N", "torque_body_Nm");
  dist::SinusoidalWrenchParams p;
  if (n.has("force_ned_N")) p.force_ned_N = parse_sinusoid3(n.child("force_ned_N"), kForceN);
  if (n.has("torque_body_Nm")) p.torque_body_Nm = parse_sinusoid3(n.child("torque_body_Nm"), kTorqueNm);
  return p;
}

dist::GaussianForceParams parse_gaussian_force(const Node& n) {
  n.expect_keys(keys_with_common({"pulses_ned"}));
  const Node axes = n.child("pulses_ned");
  axes.expect_keys({"x", "y", "z"});
  dist::GaussianForceParams p;
  constexpr std::string_view kAxes[3] = {"x", "y", "z"};
  std::size_t count = 0;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const auto list = axes.optional_child(kAxes[axis]);
    if (!list) continue;
    for (const Node& pulse : list->elements()) {
      pulse.expect_keys({"amplitude_N", "mean_s", "sigma_s"});
      // (5.15): g(a, mu, sigma) = a exp(-(t - mu)^2 / (2 sigma^2)).
      p.pulses_ned[axis].push_back({number(pulse, "amplitude_N", kForceN), number(pulse, "mean_s", kPulseMeanS),
                                    number(pulse, "sigma_s", kPulseSigmaS)});
      ++count;
    }
  }
  if (count == 0) axes.fail("expected at least one pulse in x, y or z");
  return p;
}

template <class Source, class Params>
sim::DisturbanceSourceSpec make_spec(const Node& element, const std::string& type, Params params) {
  validate_at(element, params);
  // Captured by value: every run builds its own source from the same parameters.
  return {"", type, [params]() -> std::unique_ptr<dist::DisturbanceSource> {
            return std::make_unique<Source>(params);
          }};
}

sim::DisturbanceSourceSpec make_typed(const Node& e, const std::string& type) {
  if (type == "constant_wind") return make_spec<dist::ConstantWind>(e, type, parse_constant_wind(e));
  if (type == "periodic_wind") return make_spec<dist::PeriodicWind>(e, type, parse_periodic_wind(e));
  if (type == "step_gust") return make_spec<dist::StepGust>(e, type, parse_step_gust(e));
  if (type == "dryden") return make_spec<dist::DrydenTurbulence>(e, type, parse_dryden(e));
  if (type == "constant_wrench") return make_spec<dist::ConstantWrench>(e, type, parse_constant_wrench(e));
  if (type == "sinusoidal_wrench") return make_spec<dist::SinusoidalWrench>(e, type, parse_sinusoidal_wrench(e));
  return make_spec<dist::GaussianForce>(e, type, parse_gaussian_force(e));  // choice() left no other
}

sim::DisturbanceSourceSpec load_one(const Node& e) {
  const std::string type = e.choice("type", {"constant_wind", "periodic_wind", "step_gust", "dryden",
                                             "constant_wrench", "sinusoidal_wrench", "gaussian_force"});
  // Key-check and parse before reading the name, so a mistyped key is reported as such
  // even when it is the name key itself.
  sim::DisturbanceSourceSpec spec = make_typed(e, type);
  spec.name = e.get<std::string>("name");
  if (spec.name.empty()) e.child("name").fail("expected a non-empty name");
  return spec;
}

/// `map.model`: one of the scenario-file model names.
dist::GroundEffectModel model_at(const Node& map) {
  const std::string name = map.choice("model", {"none", "cheeseman_bennett", "conyers"});
  if (name == "cheeseman_bennett") return dist::GroundEffectModel::kCheesemanBennett;
  if (name == "conyers") return dist::GroundEffectModel::kConyers;
  return dist::GroundEffectModel::kNone;
}

}  // namespace

std::vector<sim::DisturbanceSourceSpec> load_disturbances(const config::Node& list) {
  std::vector<sim::DisturbanceSourceSpec> out;
  std::vector<config::Node> name_nodes;
  for (const config::Node& e : list.elements()) {
    sim::DisturbanceSourceSpec spec = load_one(e);
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (out[i].name == spec.name) {
        e.child("name").fail("duplicate disturbance name '" + spec.name + "' (first used at " +
                             name_nodes[i].where() + ")");
      }
    }
    name_nodes.push_back(e.child("name"));
    out.push_back(std::move(spec));
  }
  return out;
}

GroundEffectConfig load_ground_effect(const config::Node& node, double prop_radius_m, double prop_spacing_m) {
  node.expect_keys(
      {"model", "rotor_height_above_com_m", "max_thrust_ratio", "prop_radius_m", "prop_spacing_m", "switches"});
  GroundEffectConfig out;
  dist::GroundEffectParams& p = out.params;
  p.model = model_at(node);
  p.rotor_height_above_com_m = number_or(node, "rotor_height_above_com_m", 0.0, kRotorHeightM);
  p.max_thrust_ratio = number_or(node, "max_thrust_ratio", std::numeric_limits<double>::infinity(), kMaxThrustRatio);
  p.prop_radius_m = number_or(node, "prop_radius_m", prop_radius_m, kPropRadiusM);
  p.prop_spacing_m = number_or(node, "prop_spacing_m", prop_spacing_m, kPropSpacingM);
  validate_at(node, p);

  if (const auto switches = node.optional_child("switches")) {
    for (const config::Node& s : switches->elements()) {
      s.expect_keys({"time_s", "model"});
      sim::GroundEffectSwitch sw;
      sw.time_s = number(s, "time_s", kTimeS);
      sw.model = model_at(s);
      // The runner applies switches in order as time passes; out-of-order or equal
      // times would make the file's meaning depend on list order, so they are errors.
      if (!out.switches.empty() && !(sw.time_s > out.switches.back().time_s)) {
        std::ostringstream msg;
        msg << "switch times must increase strictly: " << sw.time_s << " s after " << out.switches.back().time_s
            << " s";
        s.child("time_s").fail(msg.str());
      }
      out.switches.push_back(sw);
    }
  }
  return out;
}

std::string_view ground_effect_model_name(disturbance::GroundEffectModel model) {
  switch (model) {
    case disturbance::GroundEffectModel::kCheesemanBennett: return "cheeseman_bennett";
    case disturbance::GroundEffectModel::kConyers: return "conyers";
    case disturbance::GroundEffectModel::kNone: break;
  }
  return "none";
}

}  // namespace tf::scenario
