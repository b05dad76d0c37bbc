#pragma once
// Field-by-field access to every idl/trustfly.idl type, for the round-trip test: one
// visitor fills a sample from a seed, another compares what arrived with what was sent.
// Listing each field once here is what lets the test say "every field round-trips".
#include <cstdint>
#include <cstring>
#include <random>
#include <string>
#include <type_traits>

#include <dds/dds.h>

#include "trustfly.h"

namespace tf::dds::testing {

#define TF_FIELD(name) f(#name, a.name, b.name)
#define TF_STAMP_FIELDS \
  TF_FIELD(vehicle_id);  \
  TF_FIELD(step);        \
  TF_FIELD(sim_time_s);  \
  TF_FIELD(source_wall_time_ns)

template <class F>
void for_each_field(trustfly_VehicleState& a, trustfly_VehicleState& b, F&& f) {
  TF_STAMP_FIELDS;
  TF_FIELD(position_ned_m);
  TF_FIELD(velocity_ned_mps);
  TF_FIELD(q_ned_from_body_wxyz);
  TF_FIELD(R_ned_from_body_rowmajor);
  TF_FIELD(angular_velocity_body_radps);
  TF_FIELD(acceleration_ned_mps2);
  TF_FIELD(rotor_speed_radps);
  TF_FIELD(mass_kg);
  TF_FIELD(on_ground);
}
template <class F>
void for_each_field(trustfly_ActuatorCommand& a, trustfly_ActuatorCommand& b, F&& f) {
  TF_STAMP_FIELDS;
  TF_FIELD(thrust_N);
  TF_FIELD(torque_body_Nm);
  TF_FIELD(rotor_speed_cmd_radps);
  TF_FIELD(mode);
  TF_FIELD(controller_id);
}
template <class F>
void for_each_field(trustfly_WrenchComponent& a, trustfly_WrenchComponent& b, F&& f) {
  TF_FIELD(source);
  TF_FIELD(force_ned_N);
  TF_FIELD(torque_body_Nm);
}
template <class F>
void for_each_field(trustfly_DisturbanceWrench& a, trustfly_DisturbanceWrench& b, F&& f) {
  TF_STAMP_FIELDS;
  TF_FIELD(force_ned_N);
  TF_FIELD(torque_body_Nm);
  TF_FIELD(thrust_ratio);
  TF_FIELD(wind_velocity_ned_mps);
  TF_FIELD(ground_effect_model);
  TF_FIELD(components);
}
template <class F>
void for_each_field(trustfly_ReferenceSetpoint& a, trustfly_ReferenceSetpoint& b, F&& f) {
  TF_STAMP_FIELDS;
  TF_FIELD(mode);
  TF_FIELD(position_ned_m);
  TF_FIELD(velocity_ned_mps);
  TF_FIELD(acceleration_ned_mps2);
  TF_FIELD(jerk_ned_mps3);
  TF_FIELD(snap_ned_mps4);
  TF_FIELD(yaw_rad);
  TF_FIELD(yaw_rate_radps);
  TF_FIELD(yaw_accel_radps2);
  TF_FIELD(q_ned_from_desired_wxyz);
  TF_FIELD(angular_velocity_desired_radps);
  TF_FIELD(angular_accel_desired_radps2);
  TF_FIELD(thrust_N);
}
template <class F>
void for_each_field(trustfly_EsnWeightSnapshot& a, trustfly_EsnWeightSnapshot& b, F&& f) {
  TF_STAMP_FIELDS;
  TF_FIELD(version);
  TF_FIELD(trained_through_step);
  TF_FIELD(reservoir_fingerprint);
  TF_FIELD(feature_count);
  TF_FIELD(output_count);
  TF_FIELD(readout_weights_rowmajor);
  TF_FIELD(window_samples);
  TF_FIELD(train_residual_rms);
  TF_FIELD(condition_number);
  TF_FIELD(train_time_s);
}
template <class F>
void for_each_field(trustfly_ResidualEstimate& a, trustfly_ResidualEstimate& b, F&& f) {
  TF_STAMP_FIELDS;
  TF_FIELD(force_estimate_ned_N);
  TF_FIELD(torque_estimate_body_Nm);
  TF_FIELD(force_label_ned_N);
  TF_FIELD(torque_label_body_Nm);
  TF_FIELD(label_valid);
  TF_FIELD(snapshot_version);
}
template <class F>
void for_each_field(trustfly_ControllerStatus& a, trustfly_ControllerStatus& b, F&& f) {
  TF_STAMP_FIELDS;
  TF_FIELD(controller_id);
  TF_FIELD(mode);
  TF_FIELD(position_error_ned_m);
  TF_FIELD(velocity_error_ned_mps);
  TF_FIELD(attitude_error_rad);
  TF_FIELD(angular_velocity_error_body_radps);
  TF_FIELD(mass_estimate_kg);
  TF_FIELD(inertia_estimate_kgm2_rowmajor);
  TF_FIELD(thrust_saturated);
  TF_FIELD(torque_saturated);
  TF_FIELD(external_reference_active);
  TF_FIELD(deadline_misses);
  TF_FIELD(snapshot_version_applied);
  TF_FIELD(snapshots_applied);
  TF_FIELD(snapshots_rejected);
  TF_FIELD(last_reject_reason);
  TF_FIELD(loop_latency_p50_s);
  TF_FIELD(loop_latency_p99_s);
  TF_FIELD(loop_latency_max_s);
  TF_FIELD(setpoints_accepted);
  TF_FIELD(setpoints_rejected);
  TF_FIELD(setpoints_shaped);
  TF_FIELD(setpoints_rejected_by_reason);
  TF_FIELD(last_setpoint_reject_reason);
  TF_FIELD(reference_failsafe_active);
  TF_FIELD(commands_replaced);
  TF_FIELD(states_rejected);
  TF_FIELD(snapshots_foreign);
  TF_FIELD(learner_claims_foreign);
  TF_FIELD(wire_samples_refused);
  TF_FIELD(last_wire_refusal);
  TF_FIELD(reports_foreign);
}
template <class F>
void for_each_field(trustfly_ServiceHeartbeat& a, trustfly_ServiceHeartbeat& b, F&& f) {
  TF_STAMP_FIELDS;
  TF_FIELD(service_name);
  TF_FIELD(pid);
  TF_FIELD(state);
  TF_FIELD(uptime_s);
  TF_FIELD(detail);
}
template <class F>
void for_each_field(trustfly_GroundEffectSelection& a, trustfly_GroundEffectSelection& b, F&& f) {
  TF_STAMP_FIELDS;
  TF_FIELD(model);
}
template <class F>
void for_each_field(trustfly_ImuSample& a, trustfly_ImuSample& b, F&& f) {
  TF_FIELD(tick);
  TF_FIELD(angular_velocity_body_radps);
  TF_FIELD(specific_force_body_mps2);
}
template <class F>
void for_each_field(trustfly_AidingSample& a, trustfly_AidingSample& b, F&& f) {
  TF_FIELD(kind);
  TF_FIELD(sample_tick);
  TF_FIELD(delivery_tick);
  TF_FIELD(value);
  TF_FIELD(noise_std);
}
template <class F>
void for_each_field(trustfly_SensorSamples& a, trustfly_SensorSamples& b, F&& f) {
  TF_STAMP_FIELDS;
  TF_FIELD(imu);
  TF_FIELD(aiding);
  TF_FIELD(rotor_speed_radps);
  TF_FIELD(on_ground);
}
#undef TF_FIELD
#undef TF_STAMP_FIELDS

/// A bounded sequence of nested structs (its element type and IDL bound).
template <class T>
struct NestedSequence : std::false_type {};
template <>
struct NestedSequence<dds_sequence_trustfly_WrenchComponent> : std::true_type {
  using element = trustfly_WrenchComponent;
  static constexpr std::uint32_t bound = 8;
};
template <>
struct NestedSequence<dds_sequence_trustfly_ImuSample> : std::true_type {
  using element = trustfly_ImuSample;
  static constexpr std::uint32_t bound = 100;
};
template <>
struct NestedSequence<dds_sequence_trustfly_AidingSample> : std::true_type {
  using element = trustfly_AidingSample;
  static constexpr std::uint32_t bound = 32;
};

/// Fills every field with seeded pseudo-random content (full-range doubles, strings of
/// random length, sequences of random length).
class Filler {
 public:
  explicit Filler(std::uint64_t seed) : rng_(seed) {}

  template <class T>
  void operator()(const char*, T& x, T&) { fill(x); }

 private:
  template <class T>
  void fill(T& x) {
    if constexpr (std::is_same_v<T, bool>) {
      x = (rng_() & 1U) != 0;
    } else if constexpr (std::is_enum_v<T>) {
      x = static_cast<T>(rng_() % 3);  // every trustfly enum has at least 3 values
    } else if constexpr (std::is_floating_point_v<T>) {
      // Arbitrary bit patterns (sub-normals, huge, negative zero), but no NaN so that
      // a human can read a mismatch report.
      std::uint64_t bits = rng_();
      std::memcpy(&x, &bits, sizeof x);
      if (x != x) x = -0.0;
    } else if constexpr (std::is_integral_v<T>) {
      x = static_cast<T>(rng_());
    } else if constexpr (std::is_array_v<T> && std::is_same_v<std::remove_extent_t<T>, char>) {
      const std::size_t length = rng_() % std::extent_v<T>;  // leaves room for the NUL
      for (std::size_t i = 0; i < length; ++i) x[i] = static_cast<char>('a' + rng_() % 26);
      x[length] = '\0';
    } else if constexpr (std::is_array_v<T>) {
      for (auto& element : x) fill(element);
    } else if constexpr (std::is_same_v<T, dds_sequence_double>) {
      x._length = x._maximum = static_cast<std::uint32_t>(rng_() % 200);
      x._buffer = static_cast<double*>(dds_alloc(sizeof(double) * (x._length + 1)));
      x._release = true;
      for (std::uint32_t i = 0; i < x._length; ++i) fill(x._buffer[i]);
    } else if constexpr (NestedSequence<T>::value) {
      using E = typename NestedSequence<T>::element;
      x._length = x._maximum = static_cast<std::uint32_t>(1 + rng_() % NestedSequence<T>::bound);
      x._buffer = static_cast<E*>(dds_alloc(sizeof(E) * x._length));
      x._release = true;
      for (std::uint32_t i = 0; i < x._length; ++i) for_each_field(x._buffer[i], x._buffer[i], *this);
    } else {
      static_assert(sizeof(T) == 0, "no filler for this field type");
    }
  }
  std::mt19937_64 rng_;
};

/// Compares two samples exactly (bitwise for doubles); collects the first mismatch.
class Comparer {
 public:
  template <class T>
  void operator()(const char* name, T& a, T& b) {
    if (!mismatch_.empty()) return;
    if (!equal(a, b)) mismatch_ = name;
  }
  const std::string& mismatch() const { return mismatch_; }

 private:
  template <class T>
  bool equal(T& a, T& b) {
    if constexpr (std::is_floating_point_v<T>) {
      return std::memcmp(&a, &b, sizeof a) == 0;
    } else if constexpr (std::is_array_v<T> && std::is_same_v<std::remove_extent_t<T>, char>) {
      return std::strcmp(a, b) == 0;
    } else if constexpr (std::is_array_v<T>) {
      for (std::size_t i = 0; i < std::extent_v<T>; ++i)
        if (!equal(a[i], b[i])) return false;
      return true;
    } else if constexpr (std::is_same_v<T, dds_sequence_double>) {
      if (a._length != b._length) return false;
      for (std::uint32_t i = 0; i < a._length; ++i)
        if (!equal(a._buffer[i], b._buffer[i])) return false;
      return true;
    } else if constexpr (NestedSequence<T>::value) {
      if (a._length != b._length) return false;
      for (std::uint32_t i = 0; i < a._length; ++i) {
        Comparer inner;
        for_each_field(a._buffer[i], b._buffer[i], inner);
        if (!inner.mismatch().empty()) return false;
      }
      return true;
    } else {
      return a == b;
    }
  }
  std::string mismatch_;
};

}  // namespace tf::dds::testing
