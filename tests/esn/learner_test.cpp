// Algorithm 2 end to end: the step at which training starts, the pairing of features and
// labels (checked against an independent re-run), and recovery of a constant +
// sinusoidal disturbance (thesis scenario A) on a synthetic flight.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ridge_reference.hpp"
#include "synthetic_flight.hpp"
#include "tf/esn/learner.hpp"

namespace tf::esn {
namespace {

LearnerConfig thesis_learner() {
  LearnerConfig c;
  c.model = test::thesis_vehicle();
  return c;
}

TEST(Learner, TrainsOnceTheBufferIsFullAfterTheWashout) {
  const LearnerConfig config = thesis_learner();
  const test::FlightLog log = test::fly_figure_eight(config.model, test::thesis_scenario_a(), 40);
  Learner learner(config);
  EXPECT_EQ(learner.feature_count(), 101);
  EXPECT_EQ(learner.version(), 0u);
  for (std::size_t k = 0; k < log.states.size(); ++k) {
    const LearnerStepResult& r = learner.step(log.states[k], k == 0 ? AppliedWrench{} : log.wrenches[k - 1]);
    EXPECT_TRUE(r.input_accepted);
    EXPECT_EQ(r.label.valid, k >= 1);
    // Sample k pairs label k-1 with the features of u[k-1], reservoir update number k;
    // those are past the washout (N_w = 5) from k = 6 on.
    EXPECT_EQ(r.sample_stored, k >= 6) << k;
    // 20 stored pairs at k = 25: training every step from then on (Algorithm 2, l. 28).
    EXPECT_EQ(r.trained, k >= 25) << k;
    EXPECT_EQ(r.version, k >= 25 ? k - 24 : 0u);
    EXPECT_EQ(r.prediction_valid, k >= 25);
    if (k >= 25) {
      EXPECT_EQ(learner.trained_through_step(), k - 1);
      EXPECT_EQ(learner.last_train_report().samples, 20);
      EXPECT_EQ(learner.last_train_report().form, RidgeForm::kDual);
    } else {
      EXPECT_EQ(r.prediction, Wrench6::Zero());
    }
  }
}

TEST(Learner, ReadoutEqualsRidgeOnIndependentlyRebuiltFeaturesAndLabels) {
  LearnerConfig config = thesis_learner();
  config.readout.window_samples = 30;
  config.readout.forgetting_factor = 0.97;
  const test::FlightLog log = test::fly_figure_eight(config.model, test::thesis_scenario_a(), 120);
  // Independent re-run: features after driving the reservoir with u[j], label of step j.
  DeepReservoir reservoir(config.reservoir);
  std::vector<Eigen::VectorXd> features;
  std::vector<Wrench6> labels;
  for (std::size_t j = 0; j + 1 < log.states.size(); ++j) {
    Eigen::VectorXd u(10);
    const StateSample& s = log.states[j];
    const Eigen::Matrix3d& R = s.R_ned_from_body;
    u << s.position_ned_m.z(), s.velocity_ned_mps, std::atan2(R(2, 1), R(2, 2)), -std::asin(R(2, 0)),
        std::atan2(R(1, 0), R(0, 0)), s.angular_velocity_body_radps;
    reservoir.update(u);
    features.push_back(reservoir.features());
    labels.push_back(make_label(config.model, log.states[j], log.states[j + 1], log.wrenches[j]));
  }
  Learner learner(config);
  for (std::size_t k = 0; k < log.states.size(); ++k) {
    learner.step(log.states[k], k == 0 ? AppliedWrench{} : log.wrenches[k - 1]);
    if (k < 40 || k % 10 != 0) {
      continue;
    }
    // After sample k the window holds pairs j = k-30 .. k-1.
    Eigen::MatrixXd X(101, 30);
    Eigen::MatrixXd Y(6, 30);
    Eigen::VectorXd w(30);
    for (int i = 0; i < 30; ++i) {
      const std::size_t j = k - 30 + static_cast<std::size_t>(i);
      X.col(i) = features[j];
      Y.col(i) = labels[j];
      w(i) = std::pow(0.97, 29 - i);
    }
    EXPECT_LE(test::relative_error(learner.weights(), test::ridge_by_qr(X, Y, w, 0.1)), 1e-9) << k;
    // Prediction for step k: the new readout times the features of u[k] (5.12).
    ASSERT_LT(k, features.size());
    EXPECT_LE((learner.reservoir().features() - features[k]).cwiseAbs().maxCoeff(), 1e-12);
    const Wrench6 expected = learner.weights() * features[k];
    EXPECT_LE((learner.last_result().prediction - expected).cwiseAbs().maxCoeff(), 1e-9);
  }
}

struct RecoveryErrors {
  double force_rms_N = 0.0;
  double torque_rms_Nm = 0.0;
  double force_scale_N = 0.0;
  double torque_scale_Nm = 0.0;
};

RecoveryErrors fly_and_learn(const LearnerConfig& config, const test::KnownDisturbance& d, int steps, int skip) {
  const test::FlightLog log = test::fly_figure_eight(config.model, d, steps);
  Learner learner(config);
  RecoveryErrors e;
  int n = 0;
  for (std::size_t k = 0; k < log.states.size(); ++k) {
    const LearnerStepResult& r = learner.step(log.states[k], k == 0 ? AppliedWrench{} : log.wrenches[k - 1]);
    if (static_cast<int>(k) < skip) {
      continue;
    }
    EXPECT_TRUE(r.prediction_valid);
    const Wrench6& truth = log.disturbances[k];  // held over [k, k+1]: what y[k] estimates
    e.force_rms_N += (r.prediction.head<3>() - truth.head<3>()).squaredNorm();
    e.torque_rms_Nm += (r.prediction.tail<3>() - truth.tail<3>()).squaredNorm();
    e.force_scale_N += truth.head<3>().squaredNorm();
    e.torque_scale_Nm += truth.tail<3>().squaredNorm();
    ++n;
  }
  e.force_rms_N = std::sqrt(e.force_rms_N / n);
  e.torque_rms_Nm = std::sqrt(e.torque_rms_Nm / n);
  e.force_scale_N = std::sqrt(e.force_scale_N / n);
  e.torque_scale_Nm = std::sqrt(e.torque_scale_Nm / n);
  return e;
}

TEST(Learner, RecoversConstantPlusSinusoidalDisturbance) {
  // Thesis scenario A: f_a = [5, 3, 0] N, tau_a = 2 sin(2 pi t) [1, -1, 0] N m, Table 5.1
  // network, N_b = 20, T_s = 0.02 s; one-step-ahead predictions scored after 2 s.
  const LearnerConfig config = thesis_learner();
  const RecoveryErrors e = fly_and_learn(config, test::thesis_scenario_a(), 1000, 100);
  std::printf("scenario A: force RMS error %.4f N (of %.3f), torque RMS error %.4f N m (of %.3f)\n", e.force_rms_N,
              e.force_scale_N, e.torque_rms_Nm, e.torque_scale_Nm);
  EXPECT_LT(e.force_rms_N, 0.05 * e.force_scale_N);
  EXPECT_LT(e.torque_rms_Nm, 0.1 * e.torque_scale_Nm);
}

TEST(Learner, RecoversASinusoidalForce) {
  test::KnownDisturbance d;
  d.force_constant_ned_N = Eigen::Vector3d(-2.0, 1.0, 0.5);
  d.force_amplitude_ned_N = Eigen::Vector3d(3.0, 0.0, 1.0);
  d.force_frequency_hz = 0.25;
  d.torque_constant_body_Nm = Eigen::Vector3d(0.3, 0.0, -0.2);
  const RecoveryErrors e = fly_and_learn(thesis_learner(), d, 1000, 100);
  std::printf("sinusoidal force: force RMS error %.4f N (of %.3f), torque RMS error %.4f N m (of %.3f)\n",
              e.force_rms_N, e.force_scale_N, e.torque_rms_Nm, e.torque_scale_Nm);
  EXPECT_LT(e.force_rms_N, 0.1 * e.force_scale_N);
  EXPECT_LT(e.torque_rms_Nm, 0.1 * e.torque_scale_Nm);
}

TEST(Learner, GapsAndNonFiniteSamplesAreNotTrainedOn) {
  const LearnerConfig config = thesis_learner();
  const test::FlightLog log = test::fly_figure_eight(config.model, test::thesis_scenario_a(), 60);
  Learner learner(config);
  for (std::size_t k = 0; k < 40; ++k) {
    learner.step(log.states[k], k == 0 ? AppliedWrench{} : log.wrenches[k - 1]);
  }
  const std::uint64_t version = learner.version();
  ASSERT_GT(version, 0u);
  // Sample 40 is lost: 41 cannot be labelled (no sample 40), so no new pair, no retrain.
  const LearnerStepResult& gap = learner.step(log.states[41], log.wrenches[40]);
  EXPECT_FALSE(gap.label.valid);
  EXPECT_FALSE(gap.sample_stored);
  EXPECT_FALSE(gap.trained);
  EXPECT_EQ(learner.version(), version);
  EXPECT_TRUE(learner.step(log.states[42], log.wrenches[41]).trained);
  // A non-finite sample is ignored entirely.
  StateSample bad = log.states[43];
  bad.angular_velocity_body_radps.y() = std::numeric_limits<double>::quiet_NaN();
  const std::uint64_t updates = learner.reservoir().updates_since_reset();
  const LearnerStepResult& r = learner.step(bad, log.wrenches[42]);
  EXPECT_FALSE(r.input_accepted);
  EXPECT_FALSE(r.trained);
  EXPECT_EQ(learner.reservoir().updates_since_reset(), updates);
  EXPECT_TRUE(learner.reservoir().features().allFinite());
  EXPECT_FALSE(learner.step(log.states[44], log.wrenches[43]).label.valid);
  EXPECT_TRUE(learner.step(log.states[45], log.wrenches[44]).trained);
  EXPECT_TRUE(learner.weights().allFinite());
}

TEST(Learner, ResetClearsTheReadoutButVersionsKeepIncreasing) {
  const LearnerConfig config = thesis_learner();
  const test::FlightLog log = test::fly_figure_eight(config.model, test::thesis_scenario_a(), 30);
  Learner learner(config);
  for (std::size_t k = 0; k < 30; ++k) {
    learner.step(log.states[k], k == 0 ? AppliedWrench{} : log.wrenches[k - 1]);
  }
  const std::uint64_t version = learner.version();
  ASSERT_GT(version, 0u);
  ASSERT_TRUE(learner.has_readout());
  learner.reset();
  EXPECT_FALSE(learner.has_readout());
  EXPECT_EQ(learner.predict(), Wrench6::Zero());
  EXPECT_EQ(learner.readout().window().size(), 0);
  EXPECT_EQ(learner.version(), version);
  for (std::size_t k = 0; k < 30; ++k) {
    learner.step(log.states[k], k == 0 ? AppliedWrench{} : log.wrenches[k - 1]);
  }
  EXPECT_EQ(learner.version(), 2 * version);
}

}  // namespace
}  // namespace tf::esn
