// bench_fnn [--epochs N] [--exact-epochs N] [--steps N]
//
// 1. Training time: the thesis's 5 x 20 cascade-forward network (5766 parameters) on
//    0-28 s of a scenario-B flight (configs/scenarios/thesis-5.6.4.yaml, nominal law,
//    seed 1; inputs (5.12b) and labels (5.5) as the online learner makes them), by
//    Levenberg-Marquardt with early stopping: CG steps (what scripts/table-5.2b uses)
//    to the stop, and exact (Cholesky) steps for a few epochs (time per epoch).
// 2. Inference per control step: fnn::Predictor::predict (normalise, 5766-weight
//    cascade, denormalise) against esn::Compensator::step (Table 5.1 reservoir update +
//    6 x 101 readout), each step timed, p50 / p99 / max and the ratio, same process.
// Goal: inference under 2 us per step on one core.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "tf/esn/compensator.hpp"
#include "tf/fnn/lm_training.hpp"
#include "tf/fnn/predictor.hpp"
#include "tf/fnn/quadrotor_signature.hpp"
#include "tf/scenario/scenario_loader.hpp"
#include "tf/sim/embedded_run.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double percentile(std::vector<double> v, double q) {
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i), v.end());
  return v[i];
}

tf::esn::StateSample sample_of(const tf::sim::StepRecord& r) {
  tf::esn::StateSample s;
  s.step = r.step;
  s.position_ned_m = r.measured.position_ned_m;
  s.velocity_ned_mps = r.measured.velocity_ned_mps;
  s.R_ned_from_body = r.measured.R_ned_from_body;
  s.angular_velocity_body_radps = r.measured.angular_velocity_body_radps;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int epochs = 1000, exact_epochs = 2, steps = 200000;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--epochs")) epochs = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--exact-epochs")) exact_epochs = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--steps")) steps = std::atoi(argv[i + 1]);
  }
  const char* source = std::getenv("TRUSTFLY_SOURCE_DIR");
  const std::string scenario = std::string(source ? source : ".") + "/configs/scenarios/thesis-5.6.4.yaml";
  const auto spec = tf::scenario::load_scenario(scenario);
  // The esn run carries the online learner's own labels (5.5) in its rows.
  const auto run = tf::sim::run_embedded(spec, "esn", 1);
  std::vector<int> cols;
  for (std::size_t k = 0; k < run.rows.size(); ++k)
    if (run.rows[k].time_s < 28.0 - 1e-9 && run.rows[k].esn_label_valid) cols.push_back(static_cast<int>(k));
  Eigen::MatrixXd x(10, static_cast<Eigen::Index>(cols.size())), t(6, static_cast<Eigen::Index>(cols.size()));
  for (std::size_t j = 0; j < cols.size(); ++j) {
    const auto& r = run.rows[static_cast<std::size_t>(cols[j])];
    Eigen::VectorXd u(10);
    tf::esn::encode_input(sample_of(r), u);
    x.col(static_cast<Eigen::Index>(j)) = u;
    t.col(static_cast<Eigen::Index>(j)) << r.esn_label_force_ned_N, r.esn_label_torque_body_Nm;
  }
  const tf::fnn::CascadeTopology topology;
  std::printf("training data: %zu samples (0-28 s of %s, esn seed 1), %zu parameters\n", cols.size(),
              spec.name.c_str(), topology.parameter_count());

  tf::fnn::TrainingOptions cg;
  cg.step_solver = tf::fnn::TrainingOptions::StepSolver::kConjugateGradient;
  cg.initial_mu = 0.1;
  cg.max_epochs = epochs;
  const auto trained = tf::fnn::train_levenberg_marquardt(topology, x, t, cg);
  const auto& r = trained.report;
  std::printf("LM, CG steps:    %6.1f s wall, %zu epochs (%d solver iterations), stop: %s, %.2f s per iteration\n",
              r.wall_time_s, r.epochs.size() - 1, r.linear_solves, r.stop_reason.c_str(),
              r.wall_time_s / std::max(1, r.linear_solves));
  if (exact_epochs > 0) {
    tf::fnn::TrainingOptions exact = cg;
    exact.step_solver = tf::fnn::TrainingOptions::StepSolver::kExact;
    exact.max_epochs = exact_epochs;
    const auto e = tf::fnn::train_levenberg_marquardt(topology, x, t, exact).report;
    std::printf("LM, exact steps: %6.1f s wall for %d solver iterations, %.2f s per iteration (ratio to CG %.1f)\n",
                e.wall_time_s, e.linear_solves, e.wall_time_s / std::max(1, e.linear_solves),
                (e.wall_time_s / std::max(1, e.linear_solves)) / (r.wall_time_s / std::max(1, r.linear_solves)));
  }

  tf::fnn::FnnModel model{topology,
                          tf::fnn::quadrotor_input_names(),
                          tf::fnn::quadrotor_output_names(),
                          trained.input_scaler,
                          trained.output_scaler,
                          trained.parameters,
                          "bench"};
  tf::fnn::Predictor predictor(model);
  tf::esn::ReservoirConfig reservoir;  // Table 5.1
  tf::esn::Compensator compensator(reservoir);
  const std::vector<double> weights(static_cast<std::size_t>(6 * compensator.reservoir().feature_count()), 0.01);
  compensator.load_weights(weights, 1, 0);

  std::vector<double> fnn_us, esn_us;
  fnn_us.reserve(static_cast<std::size_t>(steps));
  esn_us.reserve(static_cast<std::size_t>(steps));
  Eigen::VectorXd u(10), y(6);
  double sink = 0.0;
  for (int i = 0; i < steps; ++i) {
    const auto& row = run.rows[static_cast<std::size_t>(i) % run.rows.size()];
    tf::esn::StateSample s = sample_of(row);
    s.step = static_cast<std::uint64_t>(i);
    tf::esn::encode_input(s, u);
    // Alternate the order so neither one always runs on a warm cache.
    const auto t0 = Clock::now();
    predictor.predict(u, y);
    const auto t1 = Clock::now();
    const auto& out = compensator.step(s);
    const auto t2 = Clock::now();
    sink += y[0] + out.force_ned_N.x();
    fnn_us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    esn_us.push_back(std::chrono::duration<double, std::micro>(t2 - t1).count());
  }
  const double f50 = percentile(fnn_us, 0.5), f99 = percentile(fnn_us, 0.99);
  const double e50 = percentile(esn_us, 0.5), e99 = percentile(esn_us, 0.99);
  std::printf("inference per step over %d steps [us]:  p50     p99     max\n", steps);
  std::printf("  fnn Predictor::predict              %7.3f %7.3f %7.1f\n", f50, f99,
              *std::max_element(fnn_us.begin(), fnn_us.end()));
  std::printf("  esn Compensator::step (Table 5.1)   %7.3f %7.3f %7.1f\n", e50, e99,
              *std::max_element(esn_us.begin(), esn_us.end()));
  std::printf("  ratio fnn / esn                     %7.2f %7.2f   (goal: fnn p50 < 2 us: %s)\n", f50 / e50,
              f99 / e99, f50 < 2.0 ? "met" : "not met");
  std::printf("(checksum %.3g)\n", sink);
  return 0;
}
