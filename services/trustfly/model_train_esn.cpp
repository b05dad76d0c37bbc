// `trustfly model train --kind esn-offline`: the ESN of the scenario (controllers.esn:
// reservoir, normalisation, washout, ridge lambda; the reservoir of run seed --seed)
// with its readout fitted once over [0, --train-until-s) of a log and frozen
// (esn::fit_frozen_readout: the online learner's own labels, washout and ridge), written
// as a readout file the `esn-offline` controller loads.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <stdexcept>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "tf/runlog/training_log.hpp"
#include "model_train.hpp"
#include "residual_dataset.hpp"
#include "tf/esn/compensator.hpp"
#include "tf/esn/frozen_readout.hpp"
#include "tf/scenario/scenario_loader.hpp"

namespace tf::cli {
namespace {

/// One row of the span table: the RMS of each wrench component over the span's `n`
/// squared errors `sum_sq`; a span with no samples (past the end of a short log) says so
/// instead of printing nan.
void print_span_rms(const std::string& span, const std::array<double, 6>& sum_sq, std::size_t n, double log_end_s) {
  const std::string name = fmt::format("{} ({})", span, n);
  if (n == 0) {
    std::printf("  %-44s no samples (the log ends at %g s)\n", name.c_str(), log_end_s);
    return;
  }
  std::array<double, 6> rms{};
  for (std::size_t c = 0; c < 6; ++c) rms[c] = std::sqrt(sum_sq[c] / static_cast<double>(n));
  std::printf("  %-44s %8.3f %8.3f %8.3f %8.4f %8.4f %8.4f\n", name.c_str(), rms[0], rms[1], rms[2], rms[3], rms[4],
              rms[5]);
}

/// A span's end as the table shows it: cut at the log's end when the span starts inside
/// the log (the open-ended span after training ends past it), as declared otherwise.
double shown_until(double from_s, double until_s, double log_end_s) {
  return from_s < log_end_s ? std::min(until_s, log_end_s) : until_s;
}

}  // namespace

int train_esn_offline(const ModelTrainOptions& o) {
  if (o.train_from_s != 0.0) {
    throw std::invalid_argument("--train-from-s: the frozen readout's reservoir runs from the start of the log, "
                                "so its span starts at 0; got " + std::to_string(o.train_from_s));
  }
  if (!(o.train_until_s > 0.0)) {
    throw std::invalid_argument("--train-until-s: expected > 0, got " + std::to_string(o.train_until_s));
  }
  const sim::ScenarioSpec spec = scenario::load_scenario(o.scenario_path);
  // The online ESN of run seed --seed: same reservoir, same labels' T_s.
  sim::LearningControllerParams p =
      sim::learning_params_for_run(spec.controllers, sim::ControllerContext{o.seed, spec.control_period_s});
  if (o.ridge_lambda) p.readout.ridge_lambda = *o.ridge_lambda;
  // One sequence per log (a mix of flights): each drives the reservoir from zero.
  std::vector<runlog::TrainingLog> logs;
  std::vector<std::vector<esn::RecordedStep>> sequences;
  for (const std::string& path : o.log_paths) {
    logs.push_back(runlog::read_training_log(path));
    sequences.push_back(recorded_steps(logs.back(), spec.vehicle, o.train_until_s));
  }
  const esn::LearnerConfig config{p.reservoir, p.readout, p.model};
  esn::FrozenReadoutFit fit =
      esn::fit_frozen_readout(config, std::span<const std::vector<esn::RecordedStep>>(sequences), 20);
  std::ostringstream provenance;
  provenance << "trustfly model train --kind esn-offline; log";
  for (std::size_t i = 0; i < logs.size(); ++i) {
    provenance << " " << o.log_paths[i] << " (vehicle " << logs[i].vehicle_id << ")";
  }
  provenance << ", scenario " << spec.name << ", t in [0, " << o.train_until_s << ") s, " << fit.model.trained_samples
             << " samples, reservoir of run seed " << o.seed << " (reservoir seed " << p.reservoir.seed
             << "), ridge lambda " << p.readout.ridge_lambda;
  fit.model.provenance = provenance.str();
  esn::write_frozen_readout_file(o.out_path, fit.model);
  spdlog::info("{} log(s): {} labelled samples in [0, {}) s, readout {} x {} fitted once", logs.size(),
               fit.model.trained_samples, o.train_until_s, fit.model.weights.rows(), fit.model.weights.cols());

  // Prediction error against the labels (5.5), in the span and after it: the model flown
  // open loop over the logged states (its reservoir driven from zero, as in flight), per log.
  std::printf("readout %s: %lld x %lld weights fitted once over %llu samples (lambda %g), reservoir seed %llu\n",
              o.out_path.c_str(), static_cast<long long>(fit.model.weights.rows()),
              static_cast<long long>(fit.model.weights.cols()),
              static_cast<unsigned long long>(fit.model.trained_samples), p.readout.ridge_lambda,
              static_cast<unsigned long long>(p.reservoir.seed));
  std::printf("prediction RMS vs labels (5.5)                f_n [N]  f_e [N]  f_d [N]  tau_x    tau_y    tau_z [N m]\n");
  std::printf("  %-44s %8.3f %8.3f %8.3f %8.4f %8.4f %8.4f\n", "fit residual (training span, every log)",
              fit.residual_rms_per_output[0], fit.residual_rms_per_output[1], fit.residual_rms_per_output[2],
              fit.residual_rms_per_output[3], fit.residual_rms_per_output[4], fit.residual_rms_per_output[5]);
  std::vector<std::string> reported = o.log_paths;
  for (const std::string& path : o.evaluate_log_paths) {
    logs.push_back(runlog::read_training_log(path));
    reported.push_back(path + " (evaluated only)");
  }
  for (std::size_t k = 0; k < logs.size(); ++k) {
    const runlog::TrainingLog& log = logs[k];
    if (reported.size() > 1) std::printf(" %s\n", reported[k].c_str());
    esn::Compensator compensator(fit.model.reservoir);
    compensator.load_weights({fit.model.weights.data(), static_cast<std::size_t>(fit.model.weights.size())}, 1,
                             fit.model.trained_through_step);
    const ResidualDataset all = make_residual_dataset(log, p.model, spec.vehicle, -1e300, 1e300);
    std::vector<esn::Wrench6> predictions;
    std::vector<std::uint64_t> predicted_steps;
    for (const runlog::TrainingSample& sample : log.samples) {
      const auto& y = compensator.step(sample.state);
      esn::Wrench6 w;
      w << y.force_ned_N, y.torque_body_Nm;
      predictions.push_back(w);
      predicted_steps.push_back(sample.step);
    }
    const double end_s = log.samples.empty() ? o.train_until_s : log.samples.back().time_s;
    // The training span, what follows it, and the scenario's report spans (Fig. 5.6's
    // in- and out-of-distribution parts of the test period).
    std::vector<std::tuple<double, double, std::string>> spans{{0.0, o.train_until_s, "training span, flown"},
                                                               {o.train_until_s, end_s + 1.0, "after it"}};
    for (const auto& r : spec.report_spans) spans.emplace_back(r.from_s, r.to_s, r.label);
    for (const auto& [from, until, label] : spans) {
      std::array<double, 6> sum{};
      std::size_t n = 0, j = 0;
      for (Eigen::Index i = 0; i < all.inputs.cols(); ++i) {
        const double t = all.times_s[static_cast<std::size_t>(i)];
        if (t < from - 1e-9 || t >= until - 1e-9) continue;
        const std::uint64_t step = all.steps[static_cast<std::size_t>(i)];
        while (j < predicted_steps.size() && predicted_steps[j] < step) ++j;
        if (j == predicted_steps.size() || predicted_steps[j] != step) continue;
        for (int c = 0; c < 6; ++c) sum[static_cast<std::size_t>(c)] += std::pow(predictions[j][c] - all.labels(c, i), 2);
        ++n;
      }
      print_span_rms(fmt::format("{:g}-{:g} s {}", from, shown_until(from, until, end_s), label), sum, n, end_s);
    }
    // Reference: the previous step's label as the estimate. That is what a model given the
    // measured acceleration and the applied wrench of the last interval can compute
    // exactly (the label (5.5) is m a - m g e3 - f_u), i.e. a one-step disturbance
    // observer; its error is only how far the disturbance moves in one step.
    for (const auto& [from, until, label] : spans) {
      std::array<double, 6> sum{};
      std::size_t n = 0;
      for (Eigen::Index i = 1; i < all.inputs.cols(); ++i) {
        const double t = all.times_s[static_cast<std::size_t>(i)];
        if (t < from - 1e-9 || t >= until - 1e-9) continue;
        if (all.steps[static_cast<std::size_t>(i)] != all.steps[static_cast<std::size_t>(i - 1)] + 1) continue;
        for (int c = 0; c < 6; ++c) sum[static_cast<std::size_t>(c)] += std::pow(all.labels(c, i - 1) - all.labels(c, i), 2);
        ++n;
      }
      print_span_rms(fmt::format("previous label, {:g}-{:g} s", from, shown_until(from, until, end_s)), sum, n, end_s);
    }
  }
  return 0;
}

}  // namespace tf::cli
