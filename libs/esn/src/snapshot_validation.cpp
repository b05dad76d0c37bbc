#include "tf/esn/snapshot_validation.hpp"

#include <cmath>
#include <sstream>

#include "validation.hpp"

namespace tf::esn {

void SnapshotLimits::validate() const {
  if (!(max_weight_frobenius_norm > 0.0) || std::isnan(max_weight_frobenius_norm)) {
    detail::fail_range("limits.max_weight_frobenius_norm", "a value in (0, +inf]", max_weight_frobenius_norm);
  }
  if (!(max_age_s >= 0.0)) {
    detail::fail_range("limits.max_age_s", "a value in [0, +inf]", max_age_s);
  }
}

const char* to_string(SnapshotDecision decision) {
  switch (decision) {
    case SnapshotDecision::kAccept:
      return "accepted";
    case SnapshotDecision::kWrongFingerprint:
      return "wrong reservoir fingerprint";
    case SnapshotDecision::kWrongDimensions:
      return "wrong dimensions";
    case SnapshotDecision::kNonFiniteWeight:
      return "non-finite weight";
    case SnapshotDecision::kNormTooLarge:
      return "weight norm too large";
    case SnapshotDecision::kNotNewer:
      return "version not newer than the applied one";
    case SnapshotDecision::kStale:
      return "stale";
    case SnapshotDecision::kOversize:
      return "weight sequence longer than the local readout";
    case SnapshotDecision::kMalformed:
      return "malformed snapshot bytes";
  }
  return "unknown";
}

SnapshotVerdict validate_snapshot(const SnapshotView& snapshot, const LocalReadout& local,
                                  const SnapshotLimits& limits, const SnapshotAge& age) noexcept {
  SnapshotVerdict verdict;
  const auto reject = [&verdict](SnapshotDecision d, double value = std::nan(""), double limit = std::nan("")) {
    verdict.decision = d;
    verdict.value = value;
    verdict.limit = limit;
    return verdict;
  };
  if (snapshot.reservoir_fingerprint != local.reservoir_fingerprint) {
    return reject(SnapshotDecision::kWrongFingerprint);
  }
  const std::uint64_t expected_size =
      static_cast<std::uint64_t>(local.feature_count) * static_cast<std::uint64_t>(local.output_count);
  if (snapshot.feature_count != local.feature_count || snapshot.output_count != local.output_count ||
      snapshot.weights_rowmajor.size() != expected_size) {
    return reject(SnapshotDecision::kWrongDimensions);
  }
  double sum_sq = 0.0;
  for (const double w : snapshot.weights_rowmajor) {
    if (!std::isfinite(w)) {
      return reject(SnapshotDecision::kNonFiniteWeight);
    }
    sum_sq += w * w;
  }
  const double norm = std::sqrt(sum_sq);  // may overflow to +inf: then too large
  if (!(norm <= limits.max_weight_frobenius_norm)) {
    return reject(SnapshotDecision::kNormTooLarge, norm, limits.max_weight_frobenius_norm);
  }
  if (snapshot.version <= local.last_applied_version) {
    return reject(SnapshotDecision::kNotNewer, static_cast<double>(snapshot.version),
                  static_cast<double>(local.last_applied_version));
  }
  if (age.steps > limits.max_age_steps) {
    return reject(SnapshotDecision::kStale, static_cast<double>(age.steps), static_cast<double>(limits.max_age_steps));
  }
  if (!(age.seconds <= limits.max_age_s)) {  // NaN age is stale too
    return reject(SnapshotDecision::kStale, age.seconds, limits.max_age_s);
  }
  return verdict;
}

std::string describe(const SnapshotVerdict& verdict) {
  std::ostringstream text;
  text << verdict.reason();
  if (!std::isnan(verdict.value) || !std::isnan(verdict.limit)) {
    text << " (" << verdict.value << " vs limit " << verdict.limit << ")";
  }
  return text.str();
}

}  // namespace tf::esn
