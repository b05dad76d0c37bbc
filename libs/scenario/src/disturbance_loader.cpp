#include "tf/scenario/disturbance_loader.hpp"

#include <cmath>
#include <initializer_list>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "tf/config/fields.hpp"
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

// The ranges of the disturbance and ground-effect keys are declared with their structs
// (tf/disturbance/scenario_ranges.hpp, ground_effect.hpp).

std::vector<std::string> keys_with_common(std::initializer_list<std::string_view> type_keys) {
  std::vector<std::string> keys = {"name", "type"};
  for (auto k : type_keys) keys.emplace_back(k);
  return keys;
}

/// The keys of `fields` with name and type (and `more`) allowed, read into p.
template <class Params>
void read_typed(const Node& n, params::Fields<Params> fields, Params& p,
                std::initializer_list<std::string_view> more = {}) {
  std::vector<std::string> keys = keys_with_common(more);
  config::add_field_keys<Params>(keys, fields);
  n.expect_keys(keys);
  config::read_fields<Params>(n, fields, p);
}

dist::ConstantWindParams parse_constant_wind(const Node& n) {
  dist::ConstantWindParams p;
  read_typed<dist::ConstantWindParams>(n, dist::kConstantWindFields, p);
  return p;
}

dist::PeriodicWindParams parse_periodic_wind(const Node& n) {
  dist::PeriodicWindParams p;
  read_typed<dist::PeriodicWindParams>(n, dist::kPeriodicWindFields, p);
  return p;
}

dist::StepGustParams parse_step_gust(const Node& n) {
  dist::StepGustParams p;
  read_typed<dist::StepGustParams>(n, dist::kStepGustFields, p, {"hold_time_s"});
  // A permanent step is spelled out ("forever") rather than implied by a missing key.
  const Node hold = n.child("hold_time_s");
  if (hold.yaml().IsScalar() && hold.yaml().Scalar() == "forever") {
    p.hold_time_s = std::numeric_limits<double>::infinity();
  } else {
    p.hold_time_s = config::number_in(hold, dist::ranges::kDurationS);
  }
  return p;
}

dist::DrydenParams parse_dryden(const Node& n) {
  dist::DrydenParams p;
  const std::string mode = n.choice_or("mode", "low_altitude", {"low_altitude", "fixed"});
  // The scale keys of the other mode would be silently ignored, so they are unknown keys.
  std::vector<std::string> keys = keys_with_common({"mode"});
  config::add_field_keys<dist::DrydenParams>(keys, dist::kDrydenFields);
  if (mode == "low_altitude") {
    config::add_field_keys<dist::DrydenParams>(keys, dist::kDrydenLowAltitudeFields);
    n.expect_keys(keys);
    p.mode = dist::DrydenScaleMode::kLowAltitude;
    config::read_fields<dist::DrydenParams>(n, dist::kDrydenLowAltitudeFields, p);
  } else {
    config::add_field_keys<dist::DrydenScales>(keys, dist::kDrydenFixedScaleFields);
    n.expect_keys(keys);
    p.mode = dist::DrydenScaleMode::kFixed;
    config::read_fields<dist::DrydenScales>(n, dist::kDrydenFixedScaleFields, p.fixed_scales);
  }
  config::read_fields<dist::DrydenParams>(n, dist::kDrydenFields, p);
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
  dist::ConstantWrenchParams p;
  read_typed<dist::ConstantWrenchParams>(n, dist::kConstantWrenchFields, p);
  require_one_of(n, "force_ned_N", "torque_body_Nm");
  return p;
}

/// {offset, amplitude, frequency_hz, phase_rad}; `fields` gives offset and amplitude the
/// unit and range of the enclosing key (N or N m).
dist::Sinusoid3 parse_sinusoid3(const Node& n, params::Fields<dist::Sinusoid3> fields) {
  n.expect_keys(config::field_keys<dist::Sinusoid3>(fields));
  dist::Sinusoid3 s;
  config::read_fields<dist::Sinusoid3>(n, fields, s);
  return s;
}

dist::SinusoidalWrenchParams parse_sinusoidal_wrench(const Node& n) {
  n.expect_keys(keys_with_common({"force_ned_N", "torque_body_Nm"}));
  require_one_of(n, "force_ned_N", "torque_body_Nm");
  dist::SinusoidalWrenchParams p;
  if (n.has("force_ned_N")) p.force_ned_N = parse_sinusoid3(n.child("force_ned_N"), dist::kSinusoidForceFields);
  if (n.has("torque_body_Nm")) {
    p.torque_body_Nm = parse_sinusoid3(n.child("torque_body_Nm"), dist::kSinusoidTorqueFields);
  }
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
      // (5.15): g(a, mu, sigma) = a exp(-(t - mu)^2 / (2 sigma^2)).
      pulse.expect_keys(config::field_keys<dist::GaussianPulse>(dist::kGaussianPulseFields));
      dist::GaussianPulse g;
      config::read_fields<dist::GaussianPulse>(pulse, dist::kGaussianPulseFields, g);
      p.pulses_ned[axis].push_back(g);
      ++count;
    }
  }
  if (count == 0) axes.fail("expected at least one pulse in x, y or z");
  return p;
}

template <class Source, class Params>
sim::DisturbanceSourceSpec make_spec(const Node& element, const std::string& type, Params params) {
  config::validate_at(element, params);  // cross-field checks (a zero wind direction)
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
  node.expect_keys(config::field_keys<dist::GroundEffectParams>(dist::kGroundEffectFields,
                                                                 {"model", "max_thrust_ratio", "switches"}));
  GroundEffectConfig out;
  dist::GroundEffectParams& p = out.params;
  p.model = model_at(node);
  p.prop_radius_m = prop_radius_m;
  p.prop_spacing_m = prop_spacing_m;
  config::read_fields<dist::GroundEffectParams>(node, dist::kGroundEffectFields, p);
  if (node.has("max_thrust_ratio"))
    p.max_thrust_ratio = config::number_in(node.child("max_thrust_ratio"), dist::kMaxThrustRatioRange);
  config::validate_at(node, p);

  if (const auto switches = node.optional_child("switches")) {
    for (const config::Node& s : switches->elements()) {
      s.expect_keys({"time_s", "model"});
      sim::GroundEffectSwitch sw;
      sw.time_s = config::number_in(s.child("time_s"), dist::ranges::kTimeS);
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
