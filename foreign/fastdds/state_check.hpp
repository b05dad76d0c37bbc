#pragma once
// Checks each vehicle state a foreign subscriber receives: every number finite, values
// physically plausible, the step counter strictly increasing (samples may be missing on
// a best-effort subscription, but never repeated or out of order).
#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace tf::foreign {

/// The fields of trustfly::VehicleState the check reads (copied out of the generated type,
/// so the check itself needs no DDS).
struct StateView {
  std::uint64_t step = 0;
  double sim_time_s = 0.0;
  std::array<double, 3> position_ned_m{};
  std::array<double, 3> velocity_ned_mps{};
  std::array<double, 4> q_ned_from_body_wxyz{};
  std::array<double, 9> R_ned_from_body_rowmajor{};
  std::array<double, 3> angular_velocity_body_radps{};
  std::array<double, 4> rotor_speed_radps{};
  double mass_kg = 0.0;
};

struct PlausibilityLimits {
  double max_abs_position_m = 1000.0;
  double max_speed_mps = 50.0;
  double max_angular_rate_radps = 100.0;
  double max_rotor_speed_radps = 5000.0;
  double quaternion_norm_tolerance = 1e-6;
  double rotation_orthonormality_tolerance = 1e-6;
  double max_mass_kg = 100.0;
};

class StateChecker {
 public:
  explicit StateChecker(PlausibilityLimits limits = {}) : limits_(limits) {}

  /// Checks one sample; returns what is wrong with it, or nullopt.
  std::optional<std::string> check(const StateView& state);

  std::uint64_t samples() const noexcept { return samples_; }
  std::uint64_t violations() const noexcept { return violations_; }
  std::uint64_t first_step() const noexcept { return first_step_; }
  std::uint64_t last_step() const noexcept { return last_step_; }
  /// Steps skipped between received samples (best effort may drop some).
  std::uint64_t gaps() const noexcept { return gaps_; }

 private:
  std::optional<std::string> problem(const StateView& state) const;

  PlausibilityLimits limits_;
  std::uint64_t samples_ = 0;
  std::uint64_t violations_ = 0;
  std::uint64_t first_step_ = 0;
  std::uint64_t last_step_ = 0;
  std::uint64_t gaps_ = 0;
  double last_sim_time_s_ = 0.0;
};

}  // namespace tf::foreign
