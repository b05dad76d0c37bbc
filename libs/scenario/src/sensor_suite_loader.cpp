#include "tf/scenario/sensor_suite_loader.hpp"

#include <initializer_list>
#include <string_view>

#include "tf/config/fields.hpp"
#include "tf/scenario/loaders.hpp"

namespace tf::scenario {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// A preset name, `none` (when allowed), or a mapping with an optional `preset` whose
/// other keys override it. Returns false for `none`.
template <class Params, class Preset>
bool preset_or_mapping(const config::Node& node, const std::vector<std::string>& names, bool none_allowed,
                       Preset preset, Params& out, const config::Node** mapping) {
  const std::string expected = "one of " + joined(names) + (none_allowed ? ", none" : "") + " or a mapping";
  auto pick = [&](const config::Node& at, const std::string& name) {
    for (const auto& n : names) {
      if (n == name) {
        out = preset(name);
        return;
      }
    }
    at.fail("expected " + expected + ", got '" + name + "'");
  };
  *mapping = nullptr;
  if (!node.is_map()) {
    const auto name = node.as<std::string>();
    if (none_allowed && name == "none") return false;
    pick(node, name);
    return true;
  }
  if (const auto p = node.optional_child("preset")) pick(*p, p->as<std::string>());
  *mapping = &node;
  return true;
}

/// The keys present in the mapping `m` replace the preset's (or the defaults') values.
template <class Params>
void override_fields(const config::Node& m, params::Fields<Params> fields, Params& p,
                     std::initializer_list<std::string_view> other_keys = {}) {
  m.expect_keys(config::field_keys<Params>(fields, other_keys));
  config::read_fields<Params>(m, fields, p);
}

void override_imu(const config::Node& m, sensors::ImuParams& imu) {
  override_fields<sensors::ImuParams>(m, sensors::kImuFields, imu, {"preset"});
}

void override_position(const config::Node& m, sensors::PositionSourceParams& p) {
  override_fields<sensors::PositionSourceParams>(m, sensors::kPositionSourceFields, p, {"preset", "dropouts"});
  if (const auto list = m.optional_child("dropouts")) {
    p.dropouts.clear();
    for (const auto& e : list->elements()) {
      e.expect_keys({"from_s", "to_s"});
      sensors::Dropout d;
      d.from_s = e.number("from_s", 0, 1e6);
      d.to_s = e.number("to_s", 0, 1e6);
      if (!(d.to_s > d.from_s)) e.child("to_s").fail("expected to_s > from_s");
      p.dropouts.push_back(d);
    }
  }
}

void override_barometer(const config::Node& m, sensors::BarometerParams& p) {
  override_fields<sensors::BarometerParams>(m, sensors::kBarometerFields, p, {"preset"});
}

void override_yaw(const config::Node& m, sensors::YawSourceParams& p) {
  override_fields<sensors::YawSourceParams>(m, sensors::kYawSourceFields, p, {"preset"});
}

/// One aiding sensor: preset / none / mapping, overrides, then its validate() at its node.
template <class Params, class Preset, class Override, class Validate>
bool load_aiding(const config::Node& node, const std::vector<std::string>& names, Preset preset, Override override_fn,
                 Validate validate, Params& p) {
  const config::Node* m = nullptr;
  if (!preset_or_mapping(node, names, true, preset, p, &m)) return false;
  if (m != nullptr) override_fn(*m, p);
  validated_at(node, [&] { validate(p); });
  return true;
}

}  // namespace

sensors::SensorSuiteParams load_sensor_suite(const config::Node& node) {
  node.expect_keys({"imu", "position", "barometer", "yaw"});
  sensors::SensorSuiteParams s;
  const config::Node imu = node.child("imu");
  const config::Node* m = nullptr;
  preset_or_mapping(imu, sensors::imu_preset_names(), false, sensors::imu_preset, s.imu, &m);
  if (m != nullptr) override_imu(*m, s.imu);
  validated_at(imu, [&] { s.imu.validate(); });
  const double f = s.imu.sample_rate_hz;
  if (const auto n = node.optional_child("position")) {
    s.has_position = load_aiding(*n, sensors::position_preset_names(), sensors::position_preset, override_position,
                                 [f](const sensors::PositionSourceParams& p) { p.validate(f); }, s.position);
  }
  if (const auto n = node.optional_child("barometer")) {
    s.has_barometer = load_aiding(*n, sensors::barometer_preset_names(), sensors::barometer_preset,
                                  override_barometer, [f](const sensors::BarometerParams& p) { p.validate(f); },
                                  s.barometer);
  }
  if (const auto n = node.optional_child("yaw")) {
    s.has_yaw = load_aiding(*n, sensors::yaw_preset_names(), sensors::yaw_preset, override_yaw,
                            [f](const sensors::YawSourceParams& p) { p.validate(f); }, s.yaw);
  }
  validated_at(node, [&] { s.validate(); });
  return s;
}

estimation::InitialUncertainty load_estimator_initial(const config::Node& node) {
  using estimation::InitialUncertainty;
  node.expect_keys(config::field_keys<InitialUncertainty>(estimation::kInitialUncertaintyFields));
  InitialUncertainty u;
  config::read_fields<InitialUncertainty>(node, estimation::kInitialUncertaintyFields, u);
  config::validate_at(node, u);
  return u;
}

sim::StateSource load_state_source(const config::Node& node) {
  const auto name = node.as<std::string>();
  if (name == "measured") return sim::StateSource::kMeasured;
  if (name == "truth") return sim::StateSource::kTruth;
  if (name == "estimated") return sim::StateSource::kEstimated;
  node.fail("expected truth, measured or estimated, got '" + name + "'");
}

}  // namespace tf::scenario
