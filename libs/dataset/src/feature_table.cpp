#include "tf/dataset/feature_table.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tf/math/so3.hpp"
#include "tf/params/checks.hpp"

namespace tf::dataset {

FeatureTable FeatureTable::slice(std::size_t begin, std::size_t end) const {
  if (begin > end || end > rows()) throw std::out_of_range("FeatureTable::slice: rows out of range");
  FeatureTable t;
  t.feature_names = feature_names;
  t.label_names = label_names;
  t.time_s.assign(time_s.begin() + static_cast<std::ptrdiff_t>(begin), time_s.begin() + static_cast<std::ptrdiff_t>(end));
  const auto f = static_cast<std::ptrdiff_t>(feature_count());
  const auto l = static_cast<std::ptrdiff_t>(label_count());
  const auto b = static_cast<std::ptrdiff_t>(begin);
  const auto e = static_cast<std::ptrdiff_t>(end);
  t.features.assign(features.begin() + b * f, features.begin() + e * f);
  t.labels.assign(labels.begin() + b * l, labels.begin() + e * l);
  return t;
}

void FeatureTable::validate() const {
  if (features.size() != rows() * feature_count() || labels.size() != rows() * label_count())
    throw std::invalid_argument("FeatureTable: column counts and value counts disagree");
  for (std::size_t i = 0; i < features.size(); ++i)
    if (!std::isfinite(features[i]))
      throw std::invalid_argument("FeatureTable: feature '" + feature_names[i % feature_count()] + "' of row " +
                                  std::to_string(i / feature_count()) + " is not finite");
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (!std::isfinite(labels[i]))
      throw std::invalid_argument("FeatureTable: label of row " + std::to_string(i / label_count()) + " is not finite");
}

void FeatureOptions::validate(double control_period_s) const {
  params::require_open_closed("FeatureOptions.sample_period_s", sample_period_s, 0.0, 10.0);
  params::require_closed("FeatureOptions.settle_s", settle_s, 0.0, 1e5);
  const double ratio = sample_period_s / control_period_s;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 || ratio < 1.0)
    params::fail_range("FeatureOptions.sample_period_s", "a whole multiple of the control period", sample_period_s);
}

std::vector<std::string> feature_names(bool altitude_feature, bool rotor_speed_feature) {
  std::vector<std::string> n = {"vdot_n_mps2", "vdot_e_mps2", "vdot_d_mps2", "wdot_x_radps2", "wdot_y_radps2",
                                "wdot_z_radps2", "v_n_mps", "v_e_mps", "v_d_mps", "w_x_radps", "w_y_radps",
                                "w_z_radps", "roll_rad", "pitch_rad", "sin_yaw", "cos_yaw"};
  if (altitude_feature) n.emplace_back("altitude_m");
  if (rotor_speed_feature)
    for (const char* r : {"rotor1_sq", "rotor2_sq", "rotor3_sq", "rotor4_sq"}) n.emplace_back(r);
  return n;
}

FeatureTable build_feature_table(const std::vector<sim::StepRecord>& rows, const dynamics::VehicleParams& vehicle,
                                 double control_period_s, const FeatureOptions& options) {
  options.validate(control_period_s);
  FeatureTable t;
  t.feature_names = feature_names(options.altitude_feature, options.rotor_speed_feature);
  const bool measured = options.source == FeatureOptions::Source::kMeasured;
  t.label_names = {"u1", "u2", "u3", "u4"};
  const auto stride = static_cast<std::size_t>(std::llround(options.sample_period_s / control_period_s));
  const auto first = static_cast<std::size_t>(std::ceil(options.settle_s / control_period_s - 1e-9));
  const double w_max = vehicle.rotor.max_speed_radps;
  // The last row carries no command, so a sample needs a successor row.
  for (std::size_t k = first; k + 1 < rows.size(); k += stride) {
    const auto& now = measured ? rows[k].measured : rows[k].truth;
    const auto& next = measured ? rows[k + 1].measured : rows[k + 1].truth;
    const Eigen::Vector3d vdot = (next.velocity_ned_mps - now.velocity_ned_mps) / control_period_s;
    const Eigen::Vector3d wdot =
        (next.angular_velocity_body_radps - now.angular_velocity_body_radps) / control_period_s;
    const Eigen::Vector3d euler = math::euler_zyx_from_rotation(now.R_ned_from_body);
    t.time_s.push_back(rows[k].time_s);
    for (int i = 0; i < 3; ++i) t.features.push_back(vdot[i]);
    for (int i = 0; i < 3; ++i) t.features.push_back(wdot[i]);
    for (int i = 0; i < 3; ++i) t.features.push_back(now.velocity_ned_mps[i]);
    for (int i = 0; i < 3; ++i) t.features.push_back(now.angular_velocity_body_radps[i]);
    t.features.push_back(euler[0]);
    t.features.push_back(euler[1]);
    t.features.push_back(std::sin(euler[2]));
    t.features.push_back(std::cos(euler[2]));
    if (options.altitude_feature) t.features.push_back(-now.position_ned_m.z());
    if (options.rotor_speed_feature)
      for (std::size_t i = 0; i < 4; ++i) {
        const double ratio = rows[k].rotor_speed_radps[i] / w_max;
        t.features.push_back(ratio * ratio);
      }
    for (std::size_t i = 0; i < 4; ++i) {
      const double ratio = rows[k].command.rotor_speed_cmd_radps[i] / w_max;
      t.labels.push_back(std::clamp(ratio * ratio, 0.0, 1.0));
    }
  }
  t.validate();
  return t;
}

}  // namespace tf::dataset
