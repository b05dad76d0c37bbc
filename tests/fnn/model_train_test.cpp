// Offline training data from a log: the labels equal the online learner's (one copy of
// (5.5)), missing topics are named, and the fnn controller loads, checks and applies a
// model through the same compensation as the ESN.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include "residual_dataset.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/esn/compensator.hpp"
#include "tf/esn/frozen_readout.hpp"
#include "tf/fnn/lm_training.hpp"
#include "tf/fnn/model_file.hpp"
#include "tf/fnn/quadrotor_signature.hpp"
#include "tf/mcap/writer.hpp"
#include "tf/runlog/writer.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/sim/learning_controller.hpp"
#include "tf/sim/span_metrics.hpp"

namespace tf::cli {
namespace {

std::string source_dir() {
  const char* dir = std::getenv("TRUSTFLY_SOURCE_DIR");
  return dir ? dir : ".";
}

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("tf-fnn-train-" + std::to_string(::getpid()) + "-" + name);
}

esn::NominalModel nominal_of(const sim::ScenarioSpec& spec) {
  esn::NominalModel m;
  m.mass_kg = spec.vehicle.mass_kg;
  m.inertia_kgm2 = spec.vehicle.inertia_kgm2;
  m.gravity_mps2 = spec.vehicle.gravity_mps2;
  m.sample_time_s = spec.control_period_s;
  return m;
}

// An embedded flight of scenario B (thesis 5.6.4) for `duration_s`, logged in the
// logger's format by the run-log writer and read back by the run-log reader.
struct LoggedRun {
  sim::ScenarioSpec spec;
  sim::RunResult run;
  runlog::TrainingLog log;
};
LoggedRun logged_run(double duration_s, const std::string& controller, std::uint64_t seed, const std::string& file) {
  LoggedRun r;
  r.spec = scenario::load_scenario(source_dir() + "/configs/scenarios/thesis-5.6.4.yaml");
  r.spec.duration_s = duration_s;
  r.run = sim::run_embedded(r.spec, controller, seed);
  const auto path = temp(file);
  runlog::RunLogWriter writer(path, r.spec.vehicle_id, "fnn_train_test");
  writer.write_rows(r.run.rows, r.spec.control_period_s);
  writer.finish();
  r.log = runlog::read_training_log(path);
  std::filesystem::remove(path);
  return r;
}

TEST(ResidualDataset, LabelsAndInputsEqualTheOnlineLearners) {
  const auto [spec, run, log] = logged_run(4.0, "esn", 3, "esn.mcap");
  EXPECT_EQ(log.samples.size(), run.rows.size());
  EXPECT_EQ(log.command_count, run.rows.size() - 1);

  const ResidualDataset data = make_residual_dataset(log, nominal_of(spec), spec.vehicle, 0.0, 1e9);
  // Every step but the last has a label (the last has no successor).
  ASSERT_EQ(data.inputs.cols(), static_cast<Eigen::Index>(run.rows.size() - 1));
  double worst = 0.0;
  for (Eigen::Index i = 0; i < data.inputs.cols(); ++i) {
    const auto& row = run.rows[data.steps[static_cast<std::size_t>(i)]];
    ASSERT_TRUE(row.esn_label_valid) << "step " << row.step;
    esn::Wrench6 online;
    online << row.esn_label_force_ned_N, row.esn_label_torque_body_Nm;
    // Both through sim::applied_wrench of the commanded speeds and esn::LabelMaker: the
    // same bits.
    worst = std::max(worst, (data.labels.col(i) - online).cwiseAbs().maxCoeff());
    EXPECT_DOUBLE_EQ(data.inputs(0, i), row.measured.position_ned_m.z());
  }
  EXPECT_EQ(worst, 0.0);
  // The labels see the wind of (5.16): at t = 0 about 45.6 N north.
  EXPECT_NEAR(data.labels(0, 5), 45.6, 1.5);
}

TEST(ResidualDataset, SpanSelectsByTime) {
  const auto [spec, run, log] = logged_run(2.0, "nominal", 1, "span.mcap");
  const ResidualDataset d = make_residual_dataset(log, nominal_of(spec), spec.vehicle, 0.5, 1.0);
  ASSERT_EQ(d.inputs.cols(), 25);  // 0.50, 0.52, ..., 0.98 s
  EXPECT_NEAR(d.times_s.front(), 0.5, 1e-12);
  EXPECT_NEAR(d.times_s.back(), 0.98, 1e-12);
}

TEST(TrainingLog, MissingTopicIsNamed) {
  const auto path = temp("states-only.mcap");
  {
    mcap::Writer w(path);
    const auto ch = w.add_channel(0, "trustfly/state/measured", "cdr", {});
    trustfly_VehicleState s{};
    s.R_ned_from_body_rowmajor[0] = s.R_ned_from_body_rowmajor[4] = s.R_ned_from_body_rowmajor[8] = 1.0;
    w.write_message(ch, 1, 1, dds::encode(s));
    w.close();
  }
  try {
    runlog::read_training_log(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no messages on topic 'trustfly/actuator/command'"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// A model whose output is the constant `wrench` whatever the input: zero weights, the
// output bias alone (normalised to [-1, 1] over +-100).
fnn::FnnModel constant_model(const esn::Wrench6& wrench) {
  fnn::FnnModel m;
  m.input_names = fnn::quadrotor_input_names();
  m.output_names = fnn::quadrotor_output_names();
  m.input_scaler = fnn::MinMaxScaler(Eigen::VectorXd::Constant(10, -1), Eigen::VectorXd::Constant(10, 1));
  m.output_scaler = fnn::MinMaxScaler(Eigen::VectorXd::Constant(6, -100), Eigen::VectorXd::Constant(6, 100));
  m.parameters.assign(m.topology.parameter_count(), 0.0);
  const std::size_t bias = m.parameters.size() - 6;
  for (int i = 0; i < 6; ++i) m.parameters[bias + static_cast<std::size_t>(i)] = wrench[i] / 100.0;
  return m;
}

TEST(FnnController, AppliesTheModelThroughTheCompensation) {
  // Scenario A's constant [5, 3, 0] N: a model that knows it removes most of the
  // nominal law's steady x/y error (the sinusoidal torque it does not know remains).
  auto spec = scenario::load_scenario(source_dir() + "/configs/scenarios/thesis-5.6.3.yaml");
  spec.duration_s = 10.0;
  esn::Wrench6 w;
  w << 5, 3, 0, 0, 0, 0;
  const auto path = temp("constant.fnn");
  fnn::write_model_file(path, constant_model(w));
  spec.controllers.residual_model_path = path.string();
  const auto fnn_run = sim::run_embedded(spec, "fnn", 1);
  const auto nominal_run = sim::run_embedded(spec, "nominal", 1);
  std::filesystem::remove(path);
  for (const auto& r : fnn_run.rows) {
    EXPECT_NEAR(r.compensation_force_ned_N.x(), 5.0, 1e-12);
    EXPECT_NEAR(r.compensation_force_ned_N.y(), 3.0, 1e-12);
  }
  EXPECT_LT(fnn_run.metrics.mae_m[0], 0.5 * nominal_run.metrics.mae_m[0]);
  EXPECT_LT(fnn_run.metrics.mae_m[1], 0.5 * nominal_run.metrics.mae_m[1]);
}

TEST(FnnController, ClipsToTheEnvelope) {
  auto spec = scenario::load_scenario(source_dir() + "/configs/scenarios/thesis-5.6.3.yaml");
  spec.duration_s = 0.2;
  esn::Wrench6 w;
  w << 80, -80, 0, 0, 0, 30;  // far outside 14.5 N / 5.8 N m
  const auto path = temp("big.fnn");
  fnn::write_model_file(path, constant_model(w));
  spec.controllers.residual_model_path = path.string();
  const auto run = sim::run_embedded(spec, "fnn", 1);
  std::filesystem::remove(path);
  EXPECT_NEAR(run.rows.front().compensation_force_ned_N.x(), 14.5, 1e-12);
  EXPECT_NEAR(run.rows.front().compensation_force_ned_N.y(), -14.5, 1e-12);
  EXPECT_NEAR(run.rows.front().compensation_torque_body_Nm.z(), 5.8, 1e-12);
}

TEST(FnnController, RefusesAModelWithOtherInputs) {
  auto spec = scenario::load_scenario(source_dir() + "/configs/scenarios/thesis-5.6.3.yaml");
  fnn::FnnModel m = constant_model(esn::Wrench6::Zero());
  m.input_names[7] = "angular_velocity_x_ned_radps";
  const auto path = temp("foreign.fnn");
  fnn::write_model_file(path, m);
  try {
    spec.controllers.make_for_run("fnn", sim::ControllerContext{1, 0.02, false, path.string()});
    FAIL();
  } catch (const fnn::ModelFileError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() +
                                         ": input_names[7]: expected 'angular_velocity_x_body_radps', got "
                                         "'angular_velocity_x_ned_radps'");
  }
  std::filesystem::remove(path);
  // No model at all: a clear error too.
  EXPECT_THROW(spec.controllers.make_for_run("fnn", sim::ControllerContext{1, 0.02}), std::invalid_argument);
}

TEST(EsnOfflineController, FliesTheReadoutFittedOnceOnALoggedFlight) {
  // Fit on 0-2 s of a logged flight, then fly: the compensation at every step is the
  // frozen weights times the features of a reservoir driven by this flight's measured
  // states from zero (an independent Compensator replay), and reset() starts it afresh.
  const auto [spec, run, log] = logged_run(3.0, "esn", 2, "esn-offline.mcap");
  const auto steps = recorded_steps(log, spec.vehicle, 2.0);
  ASSERT_EQ(steps.size(), 101u);  // 0.00 .. 2.00 s: labels of 0.00 .. 1.98 s
  sim::LearningControllerParams p =
      sim::learning_params_for_run(spec.controllers, sim::ControllerContext{5, spec.control_period_s});
  const esn::FrozenReadoutFit fit = esn::fit_frozen_readout({p.reservoir, p.readout, p.model}, steps, 20);
  EXPECT_EQ(fit.model.trained_samples, 100u - static_cast<unsigned>(p.reservoir.washout_steps));
  const auto path = temp("fitted.readout");
  esn::write_frozen_readout_file(path, fit.model);
  sim::ScenarioSpec flown = spec;
  flown.duration_s = 1.0;
  flown.controllers.offline_readout_path = path.string();
  const auto a = sim::run_embedded(flown, "esn-offline", 1);
  const auto b = sim::run_embedded(flown, "esn-offline", 9);  // the model, not the seed, fixes the reservoir
  esn::Compensator replay(fit.model.reservoir);
  replay.load_weights({fit.model.weights.data(), static_cast<std::size_t>(fit.model.weights.size())}, 1, 0);
  const Eigen::Vector3d envelope = p.force_envelope_N;
  for (std::size_t k = 0; k + 1 < a.rows.size(); ++k) {
    const auto& y = replay.step(sim::esn_state_sample(k, a.rows[k].measured));
    const Eigen::Vector3d clipped = y.force_ned_N.cwiseMax(-envelope).cwiseMin(envelope);
    ASSERT_EQ(a.rows[k].compensation_force_ned_N, clipped) << "step " << k;
    ASSERT_EQ(a.rows[k].compensation_force_ned_N, b.rows[k].compensation_force_ned_N) << "step " << k;
  }
  // The wind at t = 0 is ~45.6 N north; a readout fitted on it says so from the start.
  EXPECT_GT(a.rows[2].compensation_force_ned_N.x(), 20.0);

  auto controller = flown.controllers.make_for_run("esn-offline", sim::ControllerContext{1, 0.02, false, "", path.string()});
  const control::ReferencePoint reference;
  const auto first = controller->update(a.rows[0].measured, reference, 0.02);
  controller->update(a.rows[1].measured, reference, 0.02);
  controller->reset();
  const auto again = controller->update(a.rows[0].measured, reference, 0.02);
  EXPECT_EQ(first.thrust_N, again.thrust_N);
  EXPECT_EQ(first.torque_body_Nm, again.torque_body_Nm);
  std::filesystem::remove(path);
}

TEST(EsnOfflineController, RefusesAFileThatIsNotAReadout) {
  auto spec = scenario::load_scenario(source_dir() + "/configs/scenarios/thesis-5.6.3.yaml");
  const auto path = temp("an-fnn.readout");
  fnn::write_model_file(path, constant_model(esn::Wrench6::Zero()));
  try {
    spec.controllers.make_for_run("esn-offline", sim::ControllerContext{1, 0.02, false, "", path.string()});
    FAIL();
  } catch (const esn::FrozenReadoutError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ": offset 0: magic: not a trustfly frozen ESN readout"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
  try {
    spec.controllers.make_for_run("esn-offline", sim::ControllerContext{1, 0.02});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--readout-model"), std::string::npos) << e.what();
  }
}

TEST(SpanMae, AveragesEachSpanAndEachSeed) {
  // Error e(t) = (t, -2t, 1) m at t = 0, 0.5, ..., 3.5 s (stamps as sums of 0.5 s);
  // the second seed has twice the error. Span [1, 3): t = 1, 1.5, 2, 2.5.
  std::vector<sim::RunResult> runs(2);
  for (int seed = 0; seed < 2; ++seed) {
    double t = 0.0;
    for (int k = 0; k < 8; ++k, t += 0.5) {
      sim::StepRecord r;
      r.time_s = t;
      r.truth.position_ned_m = (seed + 1.0) * Eigen::Vector3d(t, -2 * t, 1);
      runs[static_cast<std::size_t>(seed)].rows.push_back(r);
    }
  }
  const std::vector<sim::ReportSpan> spans{{1.0, 3.0, "a"}, {0.0, 0.5, "b"}};
  const sim::SpanMae m = sim::span_mae(spans, "x", runs);
  // Mean of |t| over the span is 1.75; seeds 1 and 2 average to 1.5 x that.
  EXPECT_NEAR(m.mae_m[0][0], 1.5 * 1.75, 1e-12);
  EXPECT_NEAR(m.mae_m[0][1], 1.5 * 3.5, 1e-12);
  EXPECT_NEAR(m.mae_m[0][2], 1.5, 1e-12);
  EXPECT_NEAR(m.mae_m[1][0], 0.0, 1e-12);  // only t = 0
  const std::string table = sim::format_span_table(spans, {m});
  EXPECT_NE(table.find("1-3 s a"), std::string::npos) << table;
}

}  // namespace
}  // namespace tf::cli
