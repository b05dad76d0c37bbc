#pragma once
// Should the controller apply a readout snapshot it received from the learner? A pure,
// allocation-free function of the snapshot, the controller's own reservoir and limits.
// Checks, in this order (the first failure is reported):
//   1. the reservoir fingerprint equals the local one (same configuration, seed and
//      weight bits, so the features the weights expect are the ones computed locally);
//   2. feature and output counts equal the local ones and the weight span has
//      output_count * feature_count entries;
//   3. every weight is finite;
//   4. the Frobenius norm of W_out is at most the limit (a diverged solve is refused);
//   5. the version is newer than the last applied one (versions start at 1, so a
//      version 0 snapshot is never applied);
//   6. the snapshot is not older than the age limits (steps and seconds).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>

namespace tf::esn {

/// The fields of an EsnWeightSnapshot that matter for applying it.
struct SnapshotView {
  std::uint64_t version = 0;
  std::uint64_t trained_through_step = 0;
  std::uint64_t reservoir_fingerprint = 0;
  std::uint32_t feature_count = 0;
  std::uint32_t output_count = 0;
  /// output_count x feature_count, row-major.
  std::span<const double> weights_rowmajor;
};

/// What the receiving side knows about itself.
struct LocalReadout {
  std::uint64_t reservoir_fingerprint = 0;
  std::uint32_t feature_count = 0;
  std::uint32_t output_count = 0;
  /// Version of the snapshot in use; 0 = none applied yet.
  std::uint64_t last_applied_version = 0;
};

struct SnapshotLimits {
  /// |W_out|_F must not exceed this.
  double max_weight_frobenius_norm = 1e6;
  /// Largest accepted age in steps (receiver's current step - trained_through_step).
  std::uint64_t max_age_steps = 100;
  /// Largest accepted age in seconds; +infinity disables the check.
  double max_age_s = 1.0;

  /// Throws std::invalid_argument("<field>: expected <range>, got <value>").
  void validate() const;
};

/// How old the snapshot is, measured by the receiver.
struct SnapshotAge {
  std::uint64_t steps = 0;
  double seconds = 0.0;
};

enum class SnapshotDecision : std::uint8_t {
  kAccept,
  kWrongFingerprint,
  kWrongDimensions,
  kNonFiniteWeight,
  kNormTooLarge,
  kNotNewer,
  kStale,
  // Refused by the receiver from the serialised bytes, before decoding (never returned
  // by validate_snapshot): the weight sequence is longer than the local readout, or the
  // bytes are not a complete EsnWeightSnapshot (tf/bridge/snapshot_cdr.hpp).
  kOversize,
  kMalformed,
};
/// How many SnapshotDecision values there are (for per-reason counters).
inline constexpr std::size_t kSnapshotDecisionCount = 9;

/// Short fixed text for logs and status messages ("accepted", "wrong reservoir
/// fingerprint", ...). Never allocates.
const char* to_string(SnapshotDecision decision);

struct SnapshotVerdict {
  SnapshotDecision decision = SnapshotDecision::kAccept;
  /// The quantity that failed and its limit: kNormTooLarge (norm vs max norm),
  /// kNotNewer (version vs last applied version), kStale (age in steps, or in seconds
  /// when the step age was fine); NaN otherwise.
  double value = std::numeric_limits<double>::quiet_NaN();
  double limit = std::numeric_limits<double>::quiet_NaN();

  bool accepted() const { return decision == SnapshotDecision::kAccept; }
  const char* reason() const { return to_string(decision); }
};

/// Pure and allocation-free; does not validate `limits` (call limits.validate() once).
SnapshotVerdict validate_snapshot(const SnapshotView& snapshot, const LocalReadout& local,
                                  const SnapshotLimits& limits, const SnapshotAge& age) noexcept;

/// "weight norm too large (3.2e+07 > 1e+06)"-style text; allocates, for logs.
std::string describe(const SnapshotVerdict& verdict);

}  // namespace tf::esn
