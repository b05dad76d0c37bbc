#include "tf/disturbance/disturbance_set.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include "validation.hpp"

namespace tf::disturbance {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

DisturbanceSet::DisturbanceSet(const GroundEffectParams& ground_effect)
    : ground_effect_(ground_effect) {}

void DisturbanceSet::add(std::string name, std::unique_ptr<DisturbanceSource> source) {
  if (name.empty()) throw std::invalid_argument("DisturbanceSet::add: name must be non-empty");
  if (!source) throw std::invalid_argument("DisturbanceSet::add: source '" + name + "' is null");
  for (const std::string& existing : names_) {
    if (existing == name) {
      throw std::invalid_argument("DisturbanceSet::add: duplicate source name '" + name + "'");
    }
  }
  names_.push_back(std::move(name));
  sources_.push_back(std::move(source));
}

DisturbanceSource* DisturbanceSet::find(const std::string& name) {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return sources_[i].get();
  }
  return nullptr;
}

void DisturbanceSet::evaluate(double time_s, const dynamics::RigidBodyState& state,
                              DisturbanceSample& out) const {
  out.total = dynamics::DisturbanceInput{};
  out.components.resize(sources_.size());
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    SourceContribution& c = out.components[i];
    if (c.name != names_[i]) c.name = names_[i];
    c.output = sources_[i]->evaluate(time_s, state);
    out.total.force_ned_N += c.output.force_ned_N;
    out.total.torque_body_Nm += c.output.torque_body_Nm;
    out.total.wind_velocity_ned_mps += c.output.wind_velocity_ned_mps;
  }
  out.height_above_ground_m = ground_effect_.height_above_ground_m(state);
  out.ground_effect_model = ground_effect_.model();
  out.total.thrust_ratio = ground_effect_.thrust_ratio(state);
}

DisturbanceSample DisturbanceSet::evaluate(double time_s,
                                           const dynamics::RigidBodyState& state) const {
  DisturbanceSample out;
  evaluate(time_s, state, out);
  return out;
}

void DisturbanceSet::advance(double dt_s, const dynamics::RigidBodyState& state) {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    detail::fail("DisturbanceSet::advance dt_s", "finite and > 0", dt_s);
  }
  for (auto& source : sources_) source->advance(dt_s, state);
}

void DisturbanceSet::step(double time_s, double dt_s, const dynamics::RigidBodyState& state,
                          DisturbanceSample& out) {
  evaluate(time_s, state, out);
  advance(dt_s, state);
}

void DisturbanceSet::reseed(std::uint64_t seed) {
  for (std::size_t i = 0; i < sources_.size(); ++i) {
    sources_[i]->reseed(splitmix64(seed + i));
  }
}

}  // namespace tf::disturbance
