#pragma once
// A set of named disturbance sources plus a ground-effect model, composed into the
// tf::dynamics::DisturbanceInput the plant consumes, with every component reported
// separately (for the wrench topic).
//
// Use per control period [t, t + dt):
//   set.evaluate(t, true_state, sample);   // inputs held over the period
//   set.advance(dt, true_state);           // stateful sources (Dryden) move on
// or set.step(t, dt, true_state, sample), which does both in that order.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tf/disturbance/ground_effect.hpp"
#include "tf/disturbance/source.hpp"
#include "tf/dynamics/types.hpp"

namespace tf::disturbance {

/// One source's contribution, named.
struct SourceContribution {
  std::string name;
  SourceOutput output;
};

struct DisturbanceSample {
  /// Sum of all forces, torques and wind velocities, and the ground-effect ratio.
  dynamics::DisturbanceInput total;
  /// One entry per source, in the order they were added.
  std::vector<SourceContribution> components;
  /// Ground-effect inputs, for logging: rotor height above ground Z, m, and the model.
  double height_above_ground_m = 0.0;
  GroundEffectModel ground_effect_model = GroundEffectModel::kNone;
};

class DisturbanceSet {
 public:
  explicit DisturbanceSet(const GroundEffectParams& ground_effect = {});

  /// Adds a source under a unique, non-empty name; throws std::invalid_argument on a
  /// duplicate or empty name or a null source.
  void add(std::string name, std::unique_ptr<DisturbanceSource> source);
  [[nodiscard]] std::size_t size() const { return sources_.size(); }
  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  /// Returns nullptr if no source has that name.
  [[nodiscard]] DisturbanceSource* find(const std::string& name);

  /// Run-time switch (0 none, 1 Cheeseman-Bennett, 2 Conyers).
  void set_ground_effect_model(GroundEffectModel model) { ground_effect_.set_model(model); }
  void set_ground_effect_model_id(int model_id) { ground_effect_.set_model_id(model_id); }
  [[nodiscard]] const GroundEffect& ground_effect() const { return ground_effect_; }

  /// Fills `out` for sim time `time_s` and the true state. Reuses out's storage, so a
  /// caller that keeps one DisturbanceSample does not allocate per step.
  void evaluate(double time_s, const dynamics::RigidBodyState& state,
                DisturbanceSample& out) const;
  [[nodiscard]] DisturbanceSample evaluate(double time_s,
                                           const dynamics::RigidBodyState& state) const;
  /// Advances every stateful source by dt_s > 0.
  void advance(double dt_s, const dynamics::RigidBodyState& state);
  /// evaluate(time_s) then advance(dt_s).
  void step(double time_s, double dt_s, const dynamics::RigidBodyState& state,
            DisturbanceSample& out);

  /// Reseeds every source: source i gets splitmix64(seed + i), so one seed fixes the
  /// whole set while the sources' streams stay independent.
  void reseed(std::uint64_t seed);

 private:
  GroundEffect ground_effect_;
  std::vector<std::string> names_;
  std::vector<std::unique_ptr<DisturbanceSource>> sources_;
};

/// SplitMix64 finaliser, used to derive independent per-source seeds.
[[nodiscard]] std::uint64_t splitmix64(std::uint64_t x);

}  // namespace tf::disturbance
