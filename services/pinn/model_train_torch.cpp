// `trustfly model train --kind dnn|pinn --data TABLE.csv [options]` (trustfly execs
// `trustfly-pinn model train ...`): trains the vanilla DNN or the PINN of thesis Ch. 3 on
// a (3.1) table written by `trustfly dataset`, reports |dy| and the CCE slope differences
// dm on the chronological test split, and writes
//   OUT/epochs.csv       per epoch: lambda, MSE, L_LM per axis, seconds
//   OUT/predictions.csv  test rows: time, labels, predictions
//   OUT/cce.png          3-sigma CCE plot of the test split (Fig. 3.8), via gnuplot
#include "model_train_torch.hpp"

#include <memory>

#include "pinn_commands.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cce_plot.hpp"
#include "tf/dataset/table_csv.hpp"
#include "tf/pinn/metrics.hpp"
#include "tf/pinn/table_3_3.hpp"
#include "tf/pinn/trainer.hpp"
#include "tf/scenario/loaders.hpp"

namespace tf::cli {

int run_model_train_torch(const std::string& kind, const std::vector<std::string>& args) {
  CLI::App app{"trustfly model train --kind " + kind + ": " +
                   (kind == "pinn" ? "physics-informed network (Algorithm 1, (3.3), (3.4))" : "vanilla DNN (3.1)"),
               "trustfly model train --kind " + kind};
  std::string data, out;
  std::string vehicle_file = "configs/vehicles/airsim-quad.yaml";
  std::string lambda_kind = "cyclical";
  double train_fraction = 0.6, test_fraction = 0.2;
  pinn::TrainOptions o;
  o.kind = kind == "pinn" ? pinn::ModelKind::kPinn : pinn::ModelKind::kDnn;
  bool plot = true;
  std::string lr_schedule = "constant";
  app.add_option("--data", data, "feature/label table (trustfly dataset DIR/<name>.csv)")->required()->check(CLI::ExistingFile);
  app.add_option("--vehicle", vehicle_file, "vehicle file of the data (CCE axis scaling)")->check(CLI::ExistingFile)->capture_default_str();
  app.add_option("--out", out, "output directory (epochs.csv, predictions.csv, cce.png)");
  app.add_option("--epochs", o.epochs, "epochs T")->capture_default_str();
  app.add_option("--seed", o.seed, "seed of the initialisation and the batch order")->capture_default_str();
  app.add_option("--batch", o.batch_size, "batch size N_b")->capture_default_str();
  app.add_option("--lr", o.learning_rate, "Adam learning rate")->capture_default_str();
  app.add_option("--weight-decay", o.weight_decay, "Adam weight decay")->capture_default_str();
  app.add_option("--lr-schedule", lr_schedule, "learning rate over the epochs: constant | cosine (decay to 0)")
      ->check(CLI::IsMember({"constant", "cosine"}))
      ->capture_default_str();
  app.add_option("--eval-every", o.monitor_every,
                 "learning curve: every N epochs evaluate |dy| on the training and test splits (epochs.csv; 0: never)")
      ->capture_default_str();
  app.add_option("--layers", o.network.hidden_layers, "hidden layers N_l")->capture_default_str();
  app.add_option("--width", o.network.width, "neurons per hidden layer")->capture_default_str();
  app.add_flag("--bn", o.network.batch_norm, "batch normalisation in every hidden layer");
  app.add_option("--train-fraction", train_fraction, "leading share of rows for training")->capture_default_str();
  app.add_option("--test-fraction", test_fraction, "trailing share of rows for testing")->capture_default_str();
  app.add_flag("!--no-plot", plot, "skip the gnuplot CCE plot");
  if (o.kind == pinn::ModelKind::kPinn) {
    app.add_option("--lambda", lambda_kind, "lambda_LM schedule")->check(CLI::IsMember({"cyclical", "constant"}))->capture_default_str();
    app.add_option("--lambda-max", o.lambda.lambda_max, "lambda_max (the constant value with --lambda constant)")->capture_default_str();
    app.add_option("--cycles", o.lambda.cycles, "M, cycles of (3.4)")->capture_default_str();
    app.add_option("--ratio", o.lambda.hold_ratio, "R, share of a cycle at lambda_max")->capture_default_str();
    app.add_option("--sharpness", o.lm_sharpness, "s in tanh(s d) of Algorithm 1 (1 = thesis)")->capture_default_str();
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  o.lambda.kind = lambda_kind == "constant" ? pinn::LambdaSchedule::Kind::kConstant : pinn::LambdaSchedule::Kind::kCyclical;
  o.lambda.epochs = o.epochs;
  o.learning_rate_schedule =
      lr_schedule == "cosine" ? pinn::LearningRateSchedule::kCosine : pinn::LearningRateSchedule::kConstant;

  const auto table = dataset::read_table_csv(data);
  // The CCE axes are scaled with the vehicle's rotor and inertia (metrics.hpp).
  const auto vehicle = scenario::load_vehicle_file(vehicle_file);
  const auto split = pinn::chronological_split(table, train_fraction, test_fraction);
  std::printf("model train --kind %s: %s, %zu training rows, %zu test rows, %zu features, %u x %u%s, %u epochs, seed %llu\n",
              kind.c_str(), data.c_str(), split.train.rows(), split.test.rows(), table.feature_count(),
              o.network.hidden_layers, o.network.width, o.network.batch_norm ? " +BN" : "", o.epochs,
              static_cast<unsigned long long>(o.seed));
  o.monitor = &split.test;
  const auto model = pinn::train_model(split.train, o);
  const auto train_e = pinn::evaluate(split.train, model.predict(split.train), pinn::AxisScale::from_vehicle(vehicle));
  const auto predictions = model.predict(split.test);
  const auto e = pinn::evaluate(split.test, predictions, pinn::AxisScale::from_vehicle(vehicle));
  double seconds = 0.0;
  std::vector<double> epoch_s;
  for (const auto& l : model.log()) {
    seconds += l.cpu_seconds;
    epoch_s.push_back(l.cpu_seconds);
  }
  std::sort(epoch_s.begin(), epoch_s.end());
  std::printf("final training MSE %.4e (standardised), train |dy| %.4e, test |dy| %.4e, rmse %.4e\n",
              model.log().back().mse, train_e.mean_abs_error, e.mean_abs_error, e.rmse);
  for (std::size_t a = 0; a < 3; ++a)
    std::printf("  %-5s CCE angle label %7.3f deg, prediction %7.3f deg, dm %.3f deg\n", pinn::kAxisNames[a],
                e.axes[a].label.angle_deg, e.axes[a].prediction.angle_deg, e.axes[a].dm_deg);
  std::printf("training %.2f s CPU, per epoch median %.4f s CPU\n", seconds, epoch_s[epoch_s.size() / 2]);
  if (!out.empty()) {
    std::filesystem::create_directories(out);
    std::ofstream epochs(std::filesystem::path(out) / "epochs.csv");
    epochs << "epoch,lambda,lr,mse,lm_roll,lm_pitch,lm_yaw,wall_s,cpu_s,train_dy,test_dy\n";
    for (const auto& l : model.log())
      epochs << l.epoch << ',' << l.lambda << ',' << l.learning_rate << ',' << l.mse << ',' << l.lm[0] << ',' << l.lm[1]
             << ',' << l.lm[2] << ',' << l.seconds << ',' << l.cpu_seconds << ',' << l.train_mean_abs_error << ','
             << l.monitor_mean_abs_error << '\n';
    std::ofstream pred(std::filesystem::path(out) / "predictions.csv");
    pred.precision(10);
    pred << "time_s,u1,u2,u3,u4,u1_hat,u2_hat,u3_hat,u4_hat\n";
    for (std::size_t r = 0; r < split.test.rows(); ++r) {
      pred << split.test.time_s[r];
      for (std::size_t j = 0; j < 4; ++j) pred << ',' << split.test.label(r, j);
      for (std::size_t j = 0; j < 4; ++j) pred << ',' << predictions[r * 4 + j];
      pred << '\n';
    }
    if (plot) {
      const auto stem = (std::filesystem::path(out) / "cce").string();
      if (!write_cce_plot(stem, "3-sigma CCE, test split, " + kind, split.test, predictions, kind, vehicle))
        std::fprintf(stderr, "trustfly: warning: gnuplot failed; see %s.gnuplot.log (script kept)\n", stem.c_str());
    }
    std::printf("wrote %s/{epochs.csv,predictions.csv%s}\n", out.c_str(), plot ? ",cce.png" : "");
  }
  return 0;
}

void register_model_train(CLI::App& app, Action& action) {
  auto kind = std::make_shared<std::string>();
  auto* model = app.add_subcommand("model", "train the Ch. 3 inverse-dynamics networks");
  model->require_subcommand(1);
  auto* train = model->add_subcommand("train", "train a DNN or PINN (trustfly model train --kind pinn --help)");
  train->add_option("--kind", *kind, "dnn | pinn (thesis Ch. 3 inverse dynamics)")
      ->required()
      ->check(CLI::IsMember({"dnn", "pinn"}));
  train->allow_extras();
  train->set_help_flag();  // --help goes to the kind's own parser
  train->callback([&action, kind, train] {
    auto extras = train->remaining();
    action = [kind, extras] { return run_model_train_torch(*kind, extras); };
  });
}

}  // namespace tf::cli
