// `trustfly model train --kind fnn`: the offline baseline of thesis 5.6.4. Labels (5.5)
// and inputs (5.12b) from the log through the ESN's own functions, a 5 x 20
// cascade-forward network trained by Levenberg-Marquardt with early stopping
// (libs/fnn), written as a versioned model file the `fnn` controller loads.
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <spdlog/spdlog.h>

#include "tf/runlog/training_log.hpp"
#include "model_train.hpp"
#include "residual_dataset.hpp"
#include "tf/fnn/lm_training.hpp"
#include "tf/fnn/model_file.hpp"
#include "tf/fnn/predictor.hpp"
#include "tf/fnn/quadrotor_signature.hpp"
#include "tf/scenario/scenario_loader.hpp"

namespace tf::cli {
namespace {

// T_s of the log from its step stamps; the labels (5.5) divide by it.
double logged_period_s(const runlog::TrainingLog& log) {
  for (std::size_t i = 1; i < log.samples.size(); ++i) {
    const auto& a = log.samples[i - 1];
    const auto& b = log.samples[i];
    if (b.step == a.step + 1) return b.time_s - a.time_s;
  }
  throw std::runtime_error(log.path + ": no two consecutive steps logged");
}

// RMS of (prediction - label) per output over the samples with t in [from, until).
std::array<double, 6> prediction_rms(fnn::Predictor& predictor, const ResidualDataset& data, double from_s,
                                     double until_s, std::size_t& count) {
  std::array<double, 6> sum{};
  count = 0;
  Eigen::VectorXd y(6);
  for (Eigen::Index i = 0; i < data.inputs.cols(); ++i) {
    const double t = data.times_s[static_cast<std::size_t>(i)];
    if (t < from_s - 1e-9 || t >= until_s - 1e-9) continue;  // the dataset's 1 ns slack
    predictor.predict(data.inputs.col(i), y);
    for (int j = 0; j < 6; ++j) sum[static_cast<std::size_t>(j)] += std::pow(y[j] - data.labels(j, i), 2);
    ++count;
  }
  for (double& s : sum) s = count > 0 ? std::sqrt(s / static_cast<double>(count)) : NAN;
  return sum;
}

}  // namespace

int train_fnn(const ModelTrainOptions& o) {
  if (!(o.train_until_s > o.train_from_s)) {
    throw std::invalid_argument("--train-until-s: expected > --train-from-s (" + std::to_string(o.train_from_s) +
                                "), got " + std::to_string(o.train_until_s));
  }
  const sim::ScenarioSpec spec = scenario::load_scenario(o.scenario_path);
  esn::NominalModel model;
  model.mass_kg = spec.vehicle.mass_kg;
  model.inertia_kgm2 = spec.vehicle.inertia_kgm2;
  model.gravity_mps2 = spec.vehicle.gravity_mps2;
  model.sample_time_s = spec.control_period_s;

  // Every log's training span, side by side (a mix of flights trains one network).
  std::vector<runlog::TrainingLog> logs;
  std::vector<ResidualDataset> spans;
  Eigen::Index sample_count = 0;
  for (const std::string& path : o.log_paths) {
    logs.push_back(runlog::read_training_log(path));
    const runlog::TrainingLog& log = logs.back();
    const double period_s = logged_period_s(log);
    if (std::abs(period_s - spec.control_period_s) > 1e-9 * spec.control_period_s) {
      throw std::runtime_error(path + ": logged step period " + std::to_string(period_s) +
                               " s does not match the scenario's control_period_s " +
                               std::to_string(spec.control_period_s) + " s (" + o.scenario_path + ")");
    }
    spans.push_back(make_residual_dataset(log, model, spec.vehicle, o.train_from_s, o.train_until_s));
    sample_count += spans.back().inputs.cols();
    spdlog::info("{}: {} states, {} commands of vehicle {}; {} labelled samples in [{}, {}) s ({} skipped)", path,
                 log.samples.size(), log.command_count, log.vehicle_id, spans.back().inputs.cols(), o.train_from_s,
                 o.train_until_s, spans.back().skipped);
  }
  if (sample_count < 20) {
    throw std::runtime_error("--log: only " + std::to_string(sample_count) + " labelled samples in [" +
                             std::to_string(o.train_from_s) + ", " + std::to_string(o.train_until_s) +
                             ") s; need at least 20");
  }
  ResidualDataset train;
  train.inputs.resize(spans.front().inputs.rows(), sample_count);
  train.labels.resize(spans.front().labels.rows(), sample_count);
  for (Eigen::Index at = 0; const ResidualDataset& d : spans) {
    train.inputs.middleCols(at, d.inputs.cols()) = d.inputs;
    train.labels.middleCols(at, d.labels.cols()) = d.labels;
    at += d.inputs.cols();
  }

  fnn::TrainingOptions training;
  training.seed = o.seed;
  training.max_epochs = o.max_epochs;
  training.max_fail = o.max_fail;
  training.threads = o.threads;
  training.initial_mu = o.initial_mu;
  training.verbose = o.verbose;
  training.step_solver =
      o.step_solver == "cg" ? fnn::TrainingOptions::StepSolver::kConjugateGradient : fnn::TrainingOptions::StepSolver::kExact;
  const fnn::CascadeTopology topology;  // thesis 5.6.4: 10 inputs, 5 x 20 tanh, 6 outputs
  spdlog::info("training a {}-input, {} x {} tanh, {}-output cascade-forward network ({} parameters) by "
               "Levenberg-Marquardt, split 70/15/15, max_fail {}",
               topology.input_count, topology.hidden_layer_count, topology.units_per_layer, topology.output_count,
               topology.parameter_count(), training.max_fail);
  const fnn::TrainedNetwork net = fnn::train_levenberg_marquardt(topology, train.inputs, train.labels, training);
  const auto& r = net.report;
  const auto& best = r.epochs[static_cast<std::size_t>(r.best_epoch)];

  fnn::FnnModel m;
  m.topology = topology;
  m.input_names = fnn::quadrotor_input_names();
  m.output_names = fnn::quadrotor_output_names();
  m.input_scaler = net.input_scaler;
  m.output_scaler = net.output_scaler;
  m.parameters = net.parameters;
  std::ostringstream provenance;
  provenance << "trustfly model train --kind fnn; log";
  for (std::size_t i = 0; i < logs.size(); ++i) {
    provenance << " " << o.log_paths[i] << " (vehicle " << logs[i].vehicle_id << ")";
  }
  provenance << ", scenario " << spec.name << ", t in [" << o.train_from_s << ", " << o.train_until_s << ") s, "
             << train.inputs.cols() << " samples (train " << r.train_count << ", validation " << r.validation_count
             << ", test " << r.test_count << "), seed " << o.seed << "; Levenberg-Marquardt (Ceres): "
             << r.epochs.size() - 1 << " epochs, best " << r.best_epoch << ", stop: " << r.stop_reason
             << "; normalised MSE train " << best.train_mse << ", validation " << best.validation_mse << ", test "
             << best.test_mse << "; " << r.wall_time_s << " s";
  m.provenance = provenance.str();
  fnn::write_model_file(o.out_path, m);

  // Prediction error against the labels, in the training span and after it (the test
  // period of 5.6.4; Fig. 5.6(b)).
  fnn::Predictor predictor(m);
  std::printf("model %s: %zu parameters, %zu epochs (best %d, %s), %.2f s training\n", o.out_path.c_str(),
              topology.parameter_count(), r.epochs.size() - 1, r.best_epoch, r.stop_reason.c_str(), r.wall_time_s);
  std::printf("normalised MSE at the best epoch: train %.3g, validation %.3g, test %.3g\n", best.train_mse,
              best.validation_mse, best.test_mse);
  std::printf("input ranges of the training span (mapminmax):\n");
  for (int i = 0; i < topology.input_count; ++i) {
    std::printf("  %-32s [%.6g, %.6g]\n", m.input_names[static_cast<std::size_t>(i)].c_str(), m.input_scaler.min()[i],
                m.input_scaler.max()[i]);
  }
  std::printf("prediction RMS vs labels (5.5)        f_n [N]  f_e [N]  f_d [N]  tau_x    tau_y    tau_z [N m]\n");
  std::vector<std::string> reported = o.log_paths;
  for (const std::string& path : o.evaluate_log_paths) {
    logs.push_back(runlog::read_training_log(path));
    reported.push_back(path + " (evaluated only)");
  }
  for (std::size_t k = 0; k < logs.size(); ++k) {
    const ResidualDataset all = make_residual_dataset(logs[k], model, spec.vehicle, -1e300, 1e300);
    if (reported.size() > 1) std::printf(" %s\n", reported[k].c_str());
    const double end_s = all.times_s.empty() ? o.train_until_s : all.times_s.back() + spec.control_period_s;
    for (const auto& [from, until, label] : {std::tuple{o.train_from_s, o.train_until_s, "training span"},
                                             std::tuple{o.train_until_s, end_s, "after it"}}) {
      std::size_t n = 0;
      const auto rms = prediction_rms(predictor, all, from, until, n);
      char span[64];
      std::snprintf(span, sizeof span, "%g-%g s %s (%zu)", from, until, label, n);
      std::printf("  %-36s %8.3f %8.3f %8.3f %8.4f %8.4f %8.4f\n", span, rms[0], rms[1], rms[2], rms[3], rms[4],
                  rms[5]);
    }
  }
  return 0;
}

}  // namespace tf::cli
