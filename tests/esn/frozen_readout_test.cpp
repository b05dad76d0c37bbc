// The frozen (offline) ESN readout: the one fit equals ridge regression on independently
// rebuilt features and labels of the whole span, fitting is deterministic per reservoir
// seed, the file round-trips bit for bit, and a damaged or mismatched file is refused
// with the field named.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "ridge_reference.hpp"
#include "synthetic_flight.hpp"
#include "tf/esn/deep_reservoir.hpp"
#include "tf/esn/frozen_readout.hpp"
#include "tf/params/byte_codec.hpp"

namespace tf::esn {
namespace {

LearnerConfig thesis_learner(std::uint64_t seed) {
  LearnerConfig c;
  c.model = test::thesis_vehicle();
  c.reservoir.seed = seed;
  c.reservoir.washout_steps = 2;
  c.reservoir.input_offset = Eigen::VectorXd::Zero(10);
  c.reservoir.input_offset[0] = -5.0;
  c.reservoir.input_scale = Eigen::VectorXd::Ones(10);
  c.reservoir.input_scale.segment<3>(4).setConstant(3.0);
  return c;
}

std::vector<RecordedStep> recorded(const test::FlightLog& log) {
  std::vector<RecordedStep> steps(log.states.size());
  for (std::size_t k = 0; k < log.states.size(); ++k) {
    steps[k].state = log.states[k];
    if (k > 0) steps[k].applied_over_previous_interval = log.wrenches[k - 1];
  }
  return steps;
}

test::FlightLog scenario_a_flight(int steps) {
  return test::fly_figure_eight(test::thesis_vehicle(), test::thesis_scenario_a(), steps);
}

std::string error_of(const std::vector<std::byte>& bytes) {
  try {
    decode_frozen_readout(bytes, "model.readout");
  } catch (const FrozenReadoutError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Rewrites the checksum after an edit, so that the check behind it is the one that fires.
void reseal(std::vector<std::byte>& bytes) {
  const std::uint64_t h = params::fnv1a64(bytes.data(), bytes.size() - 8);
  std::memcpy(bytes.data() + bytes.size() - 8, &h, 8);
}

TEST(FrozenReadout, OneFitEqualsRidgeOverEveryLabelledSampleOfTheSpan) {
  const LearnerConfig config = thesis_learner(7);
  const test::FlightLog log = scenario_a_flight(300);
  const FrozenReadoutFit fit = fit_frozen_readout(config, recorded(log));
  // Independent rebuild: features after u[j] for j past the washout (update j+1 > N_w),
  // label of step j from states j, j+1.
  DeepReservoir reservoir(config.reservoir);
  Eigen::MatrixXd X(101, 0), Y(6, 0);
  std::vector<Eigen::VectorXd> xs;
  std::vector<Wrench6> ys;
  for (std::size_t j = 0; j + 1 < log.states.size(); ++j) {
    Eigen::VectorXd u(10);
    encode_input(log.states[j], u);
    reservoir.update(u);
    if (!reservoir.washed_out()) continue;
    xs.push_back(reservoir.features());
    ys.push_back(make_label(config.model, log.states[j], log.states[j + 1], log.wrenches[j]));
  }
  X.resize(101, static_cast<Eigen::Index>(xs.size()));
  Y.resize(6, static_cast<Eigen::Index>(xs.size()));
  for (std::size_t i = 0; i < xs.size(); ++i) {
    X.col(static_cast<Eigen::Index>(i)) = xs[i];
    Y.col(static_cast<Eigen::Index>(i)) = ys[i];
  }
  EXPECT_EQ(fit.model.trained_samples, xs.size());
  EXPECT_EQ(fit.model.trained_through_step, log.states.size() - 2);
  const ReadoutMatrix expected = test::ridge_by_qr(X, Y, Eigen::VectorXd::Ones(X.cols()), config.readout.ridge_lambda);
  EXPECT_LT(test::relative_error(fit.model.weights, expected), 1e-8);
  EXPECT_EQ(fit.model.reservoir_fingerprint, reservoir.fingerprint());
  // Scenario A's constant force is learnt: the fit's residual is small in N.
  EXPECT_LT(fit.residual_rms_per_output[0], 0.5);
  EXPECT_LT(fit.residual_rms_per_output[1], 0.5);
}

// A mix of flights: each drives the reservoir from zero with its own washout, no label
// spans the boundary, and the one solve is ridge over the samples of both.
TEST(FrozenReadout, AMixOfFlightsIsOneRidgeOverEachFlightFromAZeroReservoir) {
  const LearnerConfig config = thesis_learner(7);
  const test::FlightLog a = scenario_a_flight(120);
  const test::FlightLog b = test::fly_figure_eight(test::thesis_vehicle(), test::thesis_scenario_a(), 90);
  const std::vector<std::vector<RecordedStep>> mix{recorded(a), recorded(b)};
  const FrozenReadoutFit fit = fit_frozen_readout(config, std::span<const std::vector<RecordedStep>>(mix));
  std::vector<Eigen::VectorXd> xs;
  std::vector<Wrench6> ys;
  for (const test::FlightLog* log : {&a, &b}) {
    DeepReservoir reservoir(config.reservoir);  // from zero, as in flight
    for (std::size_t j = 0; j + 1 < log->states.size(); ++j) {
      Eigen::VectorXd u(10);
      encode_input(log->states[j], u);
      reservoir.update(u);
      if (!reservoir.washed_out()) continue;
      xs.push_back(reservoir.features());
      ys.push_back(make_label(config.model, log->states[j], log->states[j + 1], log->wrenches[j]));
    }
  }
  Eigen::MatrixXd X(101, static_cast<Eigen::Index>(xs.size())), Y(6, static_cast<Eigen::Index>(xs.size()));
  for (std::size_t i = 0; i < xs.size(); ++i) {
    X.col(static_cast<Eigen::Index>(i)) = xs[i];
    Y.col(static_cast<Eigen::Index>(i)) = ys[i];
  }
  EXPECT_EQ(fit.model.trained_samples, xs.size());
  EXPECT_EQ(fit.model.trained_samples, fit_frozen_readout(config, recorded(a)).model.trained_samples +
                                           fit_frozen_readout(config, recorded(b)).model.trained_samples);
  const ReadoutMatrix expected = test::ridge_by_qr(X, Y, Eigen::VectorXd::Ones(X.cols()), config.readout.ridge_lambda);
  EXPECT_LT(test::relative_error(fit.model.weights, expected), 1e-8);
}

TEST(FrozenReadout, FittingIsDeterministicPerReservoirSeed) {
  const test::FlightLog log = scenario_a_flight(200);
  const FrozenReadoutFit a = fit_frozen_readout(thesis_learner(3), recorded(log));
  const FrozenReadoutFit b = fit_frozen_readout(thesis_learner(3), recorded(log));
  const FrozenReadoutFit c = fit_frozen_readout(thesis_learner(4), recorded(log));
  EXPECT_EQ(encode_frozen_readout(a.model), encode_frozen_readout(b.model));
  EXPECT_NE(a.model.reservoir_fingerprint, c.model.reservoir_fingerprint);
  EXPECT_GT((a.model.weights - c.model.weights).norm(), 0.0);
}

TEST(FrozenReadout, TooFewSamplesAreRefused) {
  const test::FlightLog log = scenario_a_flight(10);
  // 10 states: 9 labels, of which the washout (N_w = 2) leaves 7.
  EXPECT_EQ(fit_frozen_readout(thesis_learner(1), recorded(log)).model.trained_samples, 7u);
  EXPECT_THROW(fit_frozen_readout(thesis_learner(1), recorded(log), 20), std::invalid_argument);
}

TEST(FrozenReadout, FileRoundTripsBitForBit) {
  const test::FlightLog log = scenario_a_flight(120);
  FrozenReadout model = fit_frozen_readout(thesis_learner(5), recorded(log)).model;
  model.provenance = "test flight, 0-2.4 s";
  const std::string path = testing::TempDir() + "/frozen_readout_round_trip.readout";
  write_frozen_readout_file(path, model);
  const FrozenReadout back = read_frozen_readout_file(path);
  EXPECT_EQ(encode_frozen_readout(back), encode_frozen_readout(model));
  EXPECT_EQ(back.reservoir.seed, 5u);
  EXPECT_EQ(back.reservoir.washout_steps, 2);
  EXPECT_EQ(back.reservoir.input_scale, model.reservoir.input_scale);
  EXPECT_EQ(back.reservoir_fingerprint, model.reservoir_fingerprint);
  EXPECT_EQ(std::memcmp(back.weights.data(), model.weights.data(), sizeof(double) * model.weights.size()), 0);
  EXPECT_EQ(back.provenance, model.provenance);
  EXPECT_EQ(back.trained_samples, model.trained_samples);
}

TEST(FrozenReadout, DamagedOrMismatchedFilesAreRefusedNamingTheField) {
  const test::FlightLog log = scenario_a_flight(60);
  const FrozenReadout model = fit_frozen_readout(thesis_learner(2), recorded(log)).model;
  const std::vector<std::byte> good = encode_frozen_readout(model);
  EXPECT_EQ(error_of(good), "(accepted)");

  auto bad = good;
  bad[0] = std::byte{'X'};
  EXPECT_NE(error_of(bad).find("model.readout: offset 0: magic"), std::string::npos) << error_of(bad);

  bad = good;
  bad[8] = std::byte{2};
  EXPECT_NE(error_of(bad).find("offset 8: format version: expected 1, got 2"), std::string::npos) << error_of(bad);

  // The reservoir seed (after the magic, version, 3 counts, 4 doubles and washout) edited
  // and the checksum resealed: the weights no longer belong to the reservoir it draws.
  bad = good;
  const std::size_t seed_at = 8 + 4 + 3 * 4 + 4 * 8 + 4;
  bad[seed_at] = static_cast<std::byte>(static_cast<unsigned>(bad[seed_at]) ^ 1u);
  reseal(bad);
  EXPECT_NE(error_of(bad).find("reservoir fingerprint"), std::string::npos) << error_of(bad);
  EXPECT_NE(error_of(bad).find("belong to another reservoir"), std::string::npos) << error_of(bad);

  // A spectral radius outside the reservoir's range.
  bad = good;
  const double radius = -0.5;
  std::memcpy(bad.data() + 8 + 4 + 3 * 4 + 2 * 8, &radius, 8);
  reseal(bad);
  EXPECT_NE(error_of(bad).find("reservoir: "), std::string::npos) << error_of(bad);
  EXPECT_NE(error_of(bad).find("spectral_radius"), std::string::npos) << error_of(bad);

  // A weight flipped without resealing: the checksum.
  bad = good;
  bad[good.size() / 2] = static_cast<std::byte>(static_cast<unsigned>(bad[good.size() / 2]) ^ 0x10u);
  EXPECT_NE(error_of(bad).find("checksum"), std::string::npos) << error_of(bad);

  bad = good;
  bad.resize(good.size() - 3);
  EXPECT_NE(error_of(bad).find("file ends"), std::string::npos) << error_of(bad);

  bad = good;
  bad.push_back(std::byte{0});
  EXPECT_NE(error_of(bad).find("trailing bytes"), std::string::npos) << error_of(bad);

  // An FNN model file (another magic) is not a readout.
  std::vector<std::byte> fnn(good.size(), std::byte{0});
  std::memcpy(fnn.data(), "TFFNNMDL", 8);
  EXPECT_NE(error_of(fnn).find("not a trustfly frozen ESN readout"), std::string::npos) << error_of(fnn);

  // Writing refuses a model whose weights do not fit its reservoir.
  FrozenReadout wrong = model;
  wrong.weights.conservativeResize(6, 50);
  EXPECT_THROW(encode_frozen_readout(wrong), FrozenReadoutError);
  EXPECT_THROW(read_frozen_readout_file(testing::TempDir() + "/no-such.readout"), FrozenReadoutError);
}

}  // namespace
}  // namespace tf::esn
