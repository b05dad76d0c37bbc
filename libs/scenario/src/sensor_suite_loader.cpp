#include "tf/scenario/sensor_suite_loader.hpp"

#include "tf/scenario/loaders.hpp"

namespace tf::scenario {
namespace {

Eigen::Vector3d vec3_or(const config::Node& node, std::string_view key, const Eigen::Vector3d& fallback) {
  if (!node.has(key)) return fallback;
  const auto v = node.numbers(key, 3);
  return {v[0], v[1], v[2]};
}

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

void override_imu(const config::Node& m, sensors::ImuParams& imu) {
  m.expect_keys({"preset", "sample_rate_hz", "gyro_noise_density_radps_per_sqrt_hz",
                 "gyro_bias_random_walk_radps_per_sqrt_s", "gyro_turn_on_bias_std_radps",
                 "accel_noise_density_mps2_per_sqrt_hz", "accel_bias_random_walk_mps2_per_sqrt_s",
                 "accel_turn_on_bias_std_mps2"});
  imu.sample_rate_hz = m.number_or("sample_rate_hz", imu.sample_rate_hz, 10, 1e5);
  imu.gyro_noise_density_radps_per_sqrt_hz =
      m.number_or("gyro_noise_density_radps_per_sqrt_hz", imu.gyro_noise_density_radps_per_sqrt_hz, 0, 1);
  imu.gyro_bias_random_walk_radps_per_sqrt_s =
      m.number_or("gyro_bias_random_walk_radps_per_sqrt_s", imu.gyro_bias_random_walk_radps_per_sqrt_s, 0, 1);
  imu.gyro_turn_on_bias_std_radps = m.number_or("gyro_turn_on_bias_std_radps", imu.gyro_turn_on_bias_std_radps, 0, 1);
  imu.accel_noise_density_mps2_per_sqrt_hz =
      m.number_or("accel_noise_density_mps2_per_sqrt_hz", imu.accel_noise_density_mps2_per_sqrt_hz, 0, 10);
  imu.accel_bias_random_walk_mps2_per_sqrt_s =
      m.number_or("accel_bias_random_walk_mps2_per_sqrt_s", imu.accel_bias_random_walk_mps2_per_sqrt_s, 0, 10);
  imu.accel_turn_on_bias_std_mps2 = m.number_or("accel_turn_on_bias_std_mps2", imu.accel_turn_on_bias_std_mps2, 0, 10);
}

void override_position(const config::Node& m, sensors::PositionSourceParams& p) {
  m.expect_keys({"preset", "rate_hz", "latency_s", "position_noise_std_m", "provides_velocity",
                 "velocity_noise_std_mps", "dropouts"});
  p.rate_hz = m.number_or("rate_hz", p.rate_hz, 1e-3, 1e5);
  p.latency_s = m.number_or("latency_s", p.latency_s, 0, 1);
  p.position_noise_std_m = vec3_or(m, "position_noise_std_m", p.position_noise_std_m);
  p.provides_velocity = m.get_or<bool>("provides_velocity", p.provides_velocity);
  p.velocity_noise_std_mps = vec3_or(m, "velocity_noise_std_mps", p.velocity_noise_std_mps);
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
  m.expect_keys({"preset", "rate_hz", "noise_std_m", "bias_random_walk_m_per_sqrt_s", "turn_on_bias_std_m"});
  p.rate_hz = m.number_or("rate_hz", p.rate_hz, 1e-3, 1e5);
  p.noise_std_m = m.number_or("noise_std_m", p.noise_std_m, 0, 100);
  p.bias_random_walk_m_per_sqrt_s = m.number_or("bias_random_walk_m_per_sqrt_s", p.bias_random_walk_m_per_sqrt_s, 0, 10);
  p.turn_on_bias_std_m = m.number_or("turn_on_bias_std_m", p.turn_on_bias_std_m, 0, 1e3);
}

void override_yaw(const config::Node& m, sensors::YawSourceParams& p) {
  m.expect_keys({"preset", "rate_hz", "noise_std_rad"});
  p.rate_hz = m.number_or("rate_hz", p.rate_hz, 1e-3, 1e5);
  p.noise_std_rad = m.number_or("noise_std_rad", p.noise_std_rad, 0, 1);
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
  node.expect_keys({"initial_position_std_m", "initial_velocity_std_mps", "initial_tilt_std_rad", "initial_yaw_std_rad"});
  estimation::InitialUncertainty u;
  // Lower bounds keep the initial covariance positive definite.
  u.position_m = node.number_or("initial_position_std_m", u.position_m, 1e-6, 100);
  u.velocity_mps = node.number_or("initial_velocity_std_mps", u.velocity_mps, 1e-6, 100);
  u.tilt_rad = node.number_or("initial_tilt_std_rad", u.tilt_rad, 1e-6, 0.5);
  u.yaw_rad = node.number_or("initial_yaw_std_rad", u.yaw_rad, 1e-6, 3.0);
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
