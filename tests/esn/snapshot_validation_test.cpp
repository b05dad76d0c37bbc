// validate_snapshot: one test per reject reason, the accept case and the order.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "tf/esn/snapshot_validation.hpp"

namespace tf::esn {
namespace {

class SnapshotValidation : public ::testing::Test {
 protected:
  SnapshotValidation() : weights_(2 * 3, 0.5) {
    snapshot_.version = 8;
    snapshot_.trained_through_step = 100;
    snapshot_.reservoir_fingerprint = 0xabcdef;
    snapshot_.feature_count = 3;
    snapshot_.output_count = 2;
    snapshot_.weights_rowmajor = weights_;
    local_.reservoir_fingerprint = 0xabcdef;
    local_.feature_count = 3;
    local_.output_count = 2;
    local_.last_applied_version = 7;
    limits_.max_weight_frobenius_norm = 10.0;
    limits_.max_age_steps = 5;
    limits_.max_age_s = 0.1;
    age_.steps = 5;
    age_.seconds = 0.1;
  }
  SnapshotDecision decide() const { return validate_snapshot(snapshot_, local_, limits_, age_).decision; }

  std::vector<double> weights_;
  SnapshotView snapshot_;
  LocalReadout local_;
  SnapshotLimits limits_;
  SnapshotAge age_;
};

TEST_F(SnapshotValidation, AcceptsAValidSnapshotAtTheLimits) {
  const SnapshotVerdict v = validate_snapshot(snapshot_, local_, limits_, age_);
  EXPECT_TRUE(v.accepted());
  EXPECT_STREQ(v.reason(), "accepted");
}

TEST_F(SnapshotValidation, WrongFingerprint) {
  snapshot_.reservoir_fingerprint ^= 1u << 20;
  EXPECT_EQ(decide(), SnapshotDecision::kWrongFingerprint);
  EXPECT_STREQ(to_string(decide()), "wrong reservoir fingerprint");
}

TEST_F(SnapshotValidation, WrongDimensions) {
  snapshot_.feature_count = 4;
  EXPECT_EQ(decide(), SnapshotDecision::kWrongDimensions);
  snapshot_.feature_count = 3;
  snapshot_.output_count = 3;
  EXPECT_EQ(decide(), SnapshotDecision::kWrongDimensions);
  snapshot_.output_count = 2;
  snapshot_.weights_rowmajor = std::span<const double>(weights_.data(), 5);  // counts fine, data short
  EXPECT_EQ(decide(), SnapshotDecision::kWrongDimensions);
}

TEST_F(SnapshotValidation, NonFiniteWeight) {
  weights_[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(decide(), SnapshotDecision::kNonFiniteWeight);
  weights_[4] = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(decide(), SnapshotDecision::kNonFiniteWeight);
}

TEST_F(SnapshotValidation, NormTooLarge) {
  weights_[0] = 10.0;  // |W|_F = sqrt(100 + 5 * 0.25) > 10
  const SnapshotVerdict v = validate_snapshot(snapshot_, local_, limits_, age_);
  EXPECT_EQ(v.decision, SnapshotDecision::kNormTooLarge);
  EXPECT_NEAR(v.value, std::sqrt(101.25), 1e-12);
  EXPECT_EQ(v.limit, 10.0);
  EXPECT_EQ(describe(v).rfind("weight norm too large (", 0), 0u);
  // Huge finite weights whose squares overflow are too large, not accepted.
  weights_[0] = 1e300;
  weights_[1] = 1e300;
  limits_.max_weight_frobenius_norm = std::numeric_limits<double>::max();
  EXPECT_EQ(decide(), SnapshotDecision::kNormTooLarge);
}

TEST_F(SnapshotValidation, NotNewer) {
  snapshot_.version = 7;
  EXPECT_EQ(decide(), SnapshotDecision::kNotNewer);
  snapshot_.version = 3;
  EXPECT_EQ(decide(), SnapshotDecision::kNotNewer);
  local_.last_applied_version = 0;
  snapshot_.version = 0;  // 0 means "no readout": never applied
  EXPECT_EQ(decide(), SnapshotDecision::kNotNewer);
}

TEST_F(SnapshotValidation, StaleInStepsOrSeconds) {
  age_.steps = 6;
  SnapshotVerdict v = validate_snapshot(snapshot_, local_, limits_, age_);
  EXPECT_EQ(v.decision, SnapshotDecision::kStale);
  EXPECT_EQ(v.value, 6.0);
  age_.steps = 0;
  age_.seconds = 0.11;
  v = validate_snapshot(snapshot_, local_, limits_, age_);
  EXPECT_EQ(v.decision, SnapshotDecision::kStale);
  EXPECT_EQ(v.limit, 0.1);
  age_.seconds = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(decide(), SnapshotDecision::kStale);
  age_.seconds = 0.0;
  limits_.max_age_s = std::numeric_limits<double>::infinity();
  age_.seconds = 1e9;
  EXPECT_EQ(decide(), SnapshotDecision::kAccept);
}

TEST_F(SnapshotValidation, ReportsTheFirstFailureInTheDocumentedOrder) {
  snapshot_.version = 1;       // not newer
  age_.steps = 100;            // stale
  weights_[0] = 1e3;           // norm too large
  EXPECT_EQ(decide(), SnapshotDecision::kNormTooLarge);
  weights_[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(decide(), SnapshotDecision::kNonFiniteWeight);
  snapshot_.feature_count = 9;
  EXPECT_EQ(decide(), SnapshotDecision::kWrongDimensions);
  snapshot_.reservoir_fingerprint = 1;
  EXPECT_EQ(decide(), SnapshotDecision::kWrongFingerprint);
}

TEST_F(SnapshotValidation, LimitsValidate) {
  EXPECT_NO_THROW(limits_.validate());
  limits_.max_weight_frobenius_norm = 0.0;
  EXPECT_THROW(limits_.validate(), std::invalid_argument);
  limits_.max_weight_frobenius_norm = 1.0;
  limits_.max_age_s = -1.0;
  EXPECT_THROW(limits_.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace tf::esn
