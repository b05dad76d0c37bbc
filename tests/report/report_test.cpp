// `trustfly report`: on a `trustfly sim --out` log it prints the metrics `trustfly sim`
// printed for the same run (same libs/sim code on the decoded rows), writes every plot as
// a PNG and an index.html that shows them; a run without an ESN skips the ESN plots
// with a note; a damaged log fails naming the file and the offset.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "cli_support.hpp"

namespace {

using namespace tf::testing;

constexpr const char* kScenario = "configs/scenarios/thesis-5.6.3.yaml";

/// The metric fields of a format_json line (everything but wall_s, which is wall time).
std::string metric_fields(const std::string& json) {
  const auto from = json.find("\"mae_m\"");
  const auto to = json.find("\"wall_s\"");
  if (from == std::string::npos || to == std::string::npos) return "<no metrics in: " + json + ">";
  return json.substr(from, to - from);
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

struct SimAndReport {
  std::filesystem::path run_dir, report_dir;
  CommandResult sim, report;
};

SimAndReport sim_and_report(const std::string& name, const std::string& controller, const std::string& duration) {
  SimAndReport r;
  r.run_dir = test_dir(name + "-run");
  r.report_dir = test_dir(name + "-report");
  r.sim = run_command(trustfly() + " sim " + source_path(kScenario) + " --controller " + controller +
                      " --seeds 1 --duration " + duration + " --json --out " + r.run_dir.string());
  r.report = run_command(trustfly() + " report " + (r.run_dir / "run.mcap").string() + " --json --out " +
                         r.report_dir.string());
  return r;
}

TEST(Report, EsnRunGivesTheSimMetricsAndEveryPlot) {
  const auto r = sim_and_report("esn", "esn", "3");
  ASSERT_EQ(r.sim.exit_code, 0) << r.sim.output;
  ASSERT_EQ(r.report.exit_code, 0) << r.report.output;
  EXPECT_EQ(metric_fields(r.report.output), metric_fields(r.sim.output));
  EXPECT_NE(r.report.output.find("\"controller\": \"esn\""), std::string::npos) << r.report.output;

  const std::string html = read_file(r.report_dir / "index.html");
  for (const char* png : {"trajectory_2d.png", "trajectory_3d.png", "position_error.png", "control.png",
                          "esn_prediction.png", "estimates.png", "disturbance.png", "esp_index.png"}) {
    const auto file = r.report_dir / png;
    ASSERT_TRUE(std::filesystem::exists(file)) << png;
    EXPECT_GT(std::filesystem::file_size(file), 2000u) << png;
    EXPECT_NE(html.find(std::string("<img src=\"") + png + "\""), std::string::npos) << png;
  }
  EXPECT_EQ(count_of(html, "<figcaption>"), 8u);
  EXPECT_EQ(html.find("Not plotted"), std::string::npos) << "an ESN run should have every plot";
  // The table inside the page is the one `trustfly sim` prints (the "x real" column aside).
  const std::string table = read_file(r.report_dir / "summary.txt");
  EXPECT_NE(table.find("scenario thesis-5.6.3 ("), std::string::npos) << table;
  const auto sim_table = read_file(r.run_dir / "summary.txt");
  const std::regex last_column(" +[0-9]+\n");
  EXPECT_EQ(std::regex_replace(table, last_column, "\n"), std::regex_replace(sim_table, last_column, "\n"));

  // ESP index (5.13) per layer of the rebuilt reservoir: finite, one row per layer.
  const Csv esp = read_csv(r.report_dir / "esp_index.csv");
  ASSERT_GE(esp.rows.size(), 1u);
  for (std::size_t l = 0; l < esp.rows.size(); ++l) {
    EXPECT_EQ(esp.at(l, "layer"), static_cast<double>(l + 1));
    EXPECT_GE(esp.at(l, "esp_index"), 0.0);
    EXPECT_TRUE(std::isfinite(esp.at(l, "esp_index")));
  }
  // The error table is p - p_ref of the sim's own CSV, row by row.
  const Csv sim_csv = read_csv(r.run_dir / "esn_seed1.csv");
  const Csv traj = read_csv(r.report_dir / "trajectory.csv");
  ASSERT_EQ(traj.rows.size(), sim_csv.rows.size());
  for (std::size_t k = 0; k < traj.rows.size(); k += 17) {
    EXPECT_EQ(traj.at(k, "err_n_m"), sim_csv.at(k, "err_n_m"));
    EXPECT_EQ(traj.at(k, "err_d_m"), sim_csv.at(k, "err_d_m"));
  }
  // Fig. 5.4 pairs the prediction y[k] with the label of the same step k (which the log
  // carries in the report of k+1): as the run record does.
  const Csv esn = read_csv(r.report_dir / "esn_residual.csv");
  std::size_t labelled = 0;
  for (std::size_t k = 0; k < sim_csv.rows.size(); ++k) labelled += sim_csv.at(k, "esn_label_valid") != 0.0;
  ASSERT_EQ(esn.rows.size(), labelled);
  for (std::size_t i = 0, k = 0; i < esn.rows.size(); ++i, ++k) {
    while (sim_csv.at(k, "esn_label_valid") == 0.0) ++k;
    EXPECT_EQ(esn.at(i, "time_s"), sim_csv.at(k, "time_s"));
    EXPECT_EQ(esn.at(i, "pred_f_n_N"), sim_csv.at(k, "esn_pred_f_n_N"));
    EXPECT_EQ(esn.at(i, "label_f_n_N"), sim_csv.at(k, "esn_label_f_n_N"));
    EXPECT_EQ(esn.at(i, "label_tau_y_Nm"), sim_csv.at(k, "esn_label_tau_y_Nm"));
  }
  std::filesystem::remove_all(r.run_dir);
  std::filesystem::remove_all(r.report_dir);
}

TEST(Report, AScenarioNamingItsVehicleByAnAbsolutePathIsReported) {
  // The scenario, copied out of the tree, names its vehicle by an absolute path: the run
  // records the vehicle's text, and the report rebuilds the scenario from the log alone.
  const auto dir = test_dir("absolute");
  std::string yaml = read_file(source_path(kScenario));
  const std::string line = "\nvehicle: thesis-ch5\n";
  ASSERT_NE(yaml.find(line), std::string::npos);
  yaml.replace(yaml.find(line), line.size(), "\nvehicle: " + source_path("configs/vehicles/thesis-ch5.yaml") + "\n");
  const auto scenario = dir / "elsewhere.yaml";
  std::ofstream(scenario) << yaml;
  const auto sim = run_command(trustfly() + " sim " + scenario.string() +
                               " --controller nominal --seeds 1 --duration 1 --json --out " + (dir / "run").string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const auto report = run_command(trustfly() + " report " + (dir / "run" / "run.mcap").string() + " --json --out " +
                                  (dir / "report").string());
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_EQ(metric_fields(report.output), metric_fields(sim.output));
  EXPECT_EQ(read_file(dir / "report" / "scenario" / "recorded-vehicle.yaml"),
            read_file(source_path("configs/vehicles/thesis-ch5.yaml")));
  std::filesystem::remove_all(dir);
}

TEST(Report, ANominalRunSkipsTheEsnPlotsWithANote) {
  const auto r = sim_and_report("nominal", "nominal", "1");
  ASSERT_EQ(r.sim.exit_code, 0) << r.sim.output;
  ASSERT_EQ(r.report.exit_code, 0) << r.report.output;
  EXPECT_EQ(metric_fields(r.report.output), metric_fields(r.sim.output));
  const std::string html = read_file(r.report_dir / "index.html");
  EXPECT_NE(html.find("Not plotted"), std::string::npos);
  EXPECT_NE(html.find("ESN prediction against label (Fig. 5.4)</b>: no trustfly/learner/residual"), std::string::npos)
      << html;
  EXPECT_NE(html.find("ESP index per layer (5.13)</b>: controller 'nominal' has no ESN"), std::string::npos) << html;
  EXPECT_FALSE(std::filesystem::exists(r.report_dir / "esn_prediction.png"));
  EXPECT_TRUE(std::filesystem::exists(r.report_dir / "position_error.png"));
  std::filesystem::remove_all(r.run_dir);
  std::filesystem::remove_all(r.report_dir);
}

TEST(Report, ScenarioSpansAreTabulatedAndShadedOnThePlotsOverTime) {
  // 5.6.4 names the FNN's training span and the in- and out-of-distribution parts of its
  // test period (report_spans): the report's table has their MAE as `trustfly sim`
  // prints it, and every plot over time shades the spans that hold no other span.
  const auto run_dir = test_dir("spans-run");
  const auto report_dir = test_dir("spans-report");
  const auto sim = run_command(trustfly() + " sim " + source_path("configs/scenarios/thesis-5.6.4.yaml") +
                               " --controller nominal --seeds 1 --duration 40 --out " + run_dir.string());
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  const auto r = run_command(trustfly() + " report " + (run_dir / "run.mcap").string() + " --out " +
                             report_dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto sim_spans = sim.output.find("test, out-of-distribution");
  ASSERT_NE(sim_spans, std::string::npos) << sim.output;
  const auto line_of = [](const std::string& text, std::size_t at) {
    const auto from = text.rfind('\n', at) + 1;
    return text.substr(from, text.find('\n', at) - from);
  };
  const auto report_spans = r.output.find("test, out-of-distribution");
  ASSERT_NE(report_spans, std::string::npos) << r.output;
  EXPECT_EQ(line_of(r.output, report_spans), line_of(sim.output, sim_spans));
  const std::string errors_script = read_file(report_dir / "position_error.gp");
  EXPECT_NE(errors_script.find("set object 1 rect from 0, graph 0 to 28, graph 1 behind"), std::string::npos)
      << errors_script;
  EXPECT_NE(errors_script.find("set object 3 rect from 31, graph 0 to 39, graph 1 behind"), std::string::npos);
  EXPECT_NE(errors_script.find("'test, out-of-distribution' at 35, graph 0.96"), std::string::npos);
  EXPECT_EQ(errors_script.find("whole test period"), std::string::npos) << "the span holding the others is shaded";
  // No band on the 3-D trajectory.
  EXPECT_EQ(read_file(report_dir / "trajectory_3d.gp").find("set object"), std::string::npos);
  std::filesystem::remove_all(run_dir);
  std::filesystem::remove_all(report_dir);
}

TEST(Report, InertiaErrorFollowsTheScenarioSchedule) {
  // Helix (4.6.3): J jumps to diag(0.0030, 0.0037, 0.0051) at 10 s; the nominal law keeps
  // J_hat = 1e-4 diag(0.5829, 0.7169, 1), so |J_hat - J|_2 is 0 before and, both being
  // diagonal, max_i |J_hat_ii - J_ii| = 0.0051 - 0.0001 after.
  const auto run_dir = test_dir("helix-run");
  const auto report_dir = test_dir("helix-report");
  ASSERT_EQ(run_command(trustfly() + " sim " + source_path("configs/scenarios/thesis-4.6.3-helix.yaml") +
                        " --controller nominal --seeds 1 --duration 10.5 --out " + run_dir.string())
                .exit_code,
            0);
  const auto r = run_command(trustfly() + " report " + (run_dir / "run.mcap").string() + " --out " +
                             report_dir.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Csv csv = read_csv(report_dir / "estimates.csv");
  ASSERT_EQ(csv.rows.size(), 5251u);
  for (std::size_t k = 0; k < csv.rows.size(); k += 50) {
    const double t = csv.at(k, "time_s");
    if (std::abs(t - 10.0) < 1e-6) continue;
    EXPECT_NEAR(csv.at(k, "J_error_norm_kgm2"), t < 10.0 ? 0.0 : 0.0051 - 0.0001, 1e-15) << "t = " << t;
  }
  std::filesystem::remove_all(run_dir);
  std::filesystem::remove_all(report_dir);
}

TEST(Report, ADamagedLogFailsNamingTheFileAndOffset) {
  const auto dir = test_dir("bad");
  ASSERT_EQ(run_command(trustfly() + " sim " + source_path(kScenario) + " --seeds 1 --duration 0.5 --out " +
                        dir.string()).exit_code,
            0);
  const std::string bytes = read_file(dir / "run.mcap");
  const auto cut = dir / "cut.mcap";
  {
    std::ofstream out(cut, std::ios::binary);
    out << bytes.substr(0, bytes.size() / 2);
  }
  const auto r = run_command(trustfly() + " report " + cut.string() + " --out " + (dir / "r").string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(cut.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("offset"), std::string::npos) << r.output;

  const auto missing = run_command(trustfly() + " report " + (dir / "nope.mcap").string() + " --out " +
                                   (dir / "r2").string());
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("nope.mcap"), std::string::npos) << missing.output;
  std::filesystem::remove_all(dir);
}

}  // namespace
