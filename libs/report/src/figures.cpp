#include "tf/report/figures.hpp"

#include <algorithm>
#include <cctype>
#include <map>

#include <Eigen/SVD>

#include "tf/plot/table.hpp"

namespace tf::report {
namespace {

namespace fs = std::filesystem;
using plot::Figure;
using plot::Panel;
using plot::Series;
using plot::Table;

Series dashed(Series s) {
  s.dashed = true;
  return s;
}

Panel panel(std::string title, std::string x_label, std::string y_label, std::vector<Series> series) {
  Panel p;
  p.title = std::move(title);
  p.x_label = std::move(x_label);
  p.y_label = std::move(y_label);
  p.series = std::move(series);
  return p;
}

/// A source name as a column-name fragment (letters, digits, '_').
std::string column_safe(const std::string& name) {
  std::string out;
  for (char c : name) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return out.empty() ? "unnamed" : out;
}

/// Writes a table and remembers its name.
fs::path write_table(const Table& table, const fs::path& out_dir, const std::string& name, ReportPlan& plan) {
  const fs::path file = out_dir / name;
  table.write_csv(file);
  plan.tables.push_back(name);
  return file;
}

void trajectory_and_errors(const runlog::LoggedRun& run, const fs::path& out_dir, ReportPlan& plan) {
  if (run.reference == runlog::ReferenceSource::kNone) {
    for (const char* name : {"trajectory (2-D, 3-D)", "position error per axis"})
      plan.skipped.push_back({name, "the log has neither trustfly/reference/setpoint nor controller status with "
                                    "measured states, so there is no reference"});
    return;
  }
  Table t({"step", "time_s", "p_n_m", "p_e_m", "p_d_m", "up_m", "ref_n_m", "ref_e_m", "ref_d_m", "ref_up_m", "err_n_m",
           "err_e_m", "err_d_m"});
  for (const auto& r : run.rows) {
    const Eigen::Vector3d& p = r.truth.position_ned_m;
    const Eigen::Vector3d& ref = r.reference_position_ned_m;
    const Eigen::Vector3d e = p - ref;
    t.add_row({static_cast<double>(r.step), r.time_s, p[0], p[1], p[2], -p[2], ref[0], ref[1], ref[2], -ref[2], e[0], e[1], e[2]});
  }
  const fs::path file = write_table(t, out_dir, "trajectory.csv", plan);
  const std::string ref_note = run.reference == runlog::ReferenceSource::kSetpointTopic
                                   ? "reference from trustfly/reference/setpoint"
                                   : "reference rebuilt from controller status as p_measured - e_p";

  Figure top;
  top.title = "trajectory against reference";
  top.height_px = 1000;
  Panel plan_view = panel("top view (north up)", "east [m]", "north [m]",
                          {Series::of(t, file, "p_e_m", "p_n_m", "flown (truth)"),
                           dashed(Series::of(t, file, "ref_e_m", "ref_n_m", "reference"))});
  plan_view.equal_axes = true;
  top.panels.push_back(plan_view);
  top.panels.push_back(panel("altitude", "time [s]", "up = -down [m]",
                             {Series::of(t, file, "time_s", "up_m", "flown (truth)"),
                              dashed(Series::of(t, file, "time_s", "ref_up_m", "reference"))}));
  plan.figures.push_back({"trajectory_2d.png",
                          "Trajectory against reference: top view (east, north; equal axes) and altitude over time; " +
                              ref_note + ".",
                          top});

  Figure three;
  three.title = "trajectory against reference (3-D, NED plotted with up = -down)";
  three.height_px = 800;
  Panel p3;
  p3.three_d = true;
  p3.x_label = "north [m]";
  p3.y_label = "east [m]";
  p3.z_label = "up [m]";
  p3.series = {Series::of3(t, file, "p_n_m", "p_e_m", "up_m", "flown (truth)"),
               dashed(Series::of3(t, file, "ref_n_m", "ref_e_m", "ref_up_m", "reference"))};
  three.panels.push_back(p3);
  plan.figures.push_back({"trajectory_3d.png", "Trajectory against reference in 3-D (north, east, up).", three});

  Figure err;
  err.title = "position error p - p_ref (truth), per NED axis";
  err.height_px = 900;
  err.panels = {panel("north", "time [s]", "e_n [m]", {Series::of(t, file, "time_s", "err_n_m", "e_n")}),
                panel("east", "time [s]", "e_e [m]", {Series::of(t, file, "time_s", "err_e_m", "e_e")}),
                panel("down", "time [s]", "e_d [m]", {Series::of(t, file, "time_s", "err_d_m", "e_d")})};
  plan.figures.push_back({"position_error.png",
                          "Position error per axis (true position minus reference, NED); the metrics table is "
                          "computed from the same values.",
                          err});
}

void control_inputs(const runlog::LoggedRun& run, const fs::path& out_dir, ReportPlan& plan) {
  if (!run.has_command) {
    plan.skipped.push_back({"control inputs and rotor speeds", "no trustfly/actuator/command in the log"});
    return;
  }
  Table t({"time_s", "thrust_N", "tau_x_Nm", "tau_y_Nm", "tau_z_Nm", "cmd_w1_radps", "cmd_w2_radps", "cmd_w3_radps",
           "cmd_w4_radps", "w1_radps", "w2_radps", "w3_radps", "w4_radps"});
  // The last step's command is never applied (the run ends): leave it out, as the CSV does.
  for (std::size_t k = 0; k + 1 < run.rows.size(); ++k) {
    const auto& r = run.rows[k];
    const auto& c = r.command;
    t.add_row({r.time_s, c.thrust_torque.thrust_N, c.thrust_torque.torque_body_Nm[0], c.thrust_torque.torque_body_Nm[1],
               c.thrust_torque.torque_body_Nm[2], c.rotor_speed_cmd_radps[0], c.rotor_speed_cmd_radps[1],
               c.rotor_speed_cmd_radps[2], c.rotor_speed_cmd_radps[3], r.rotor_speed_radps[0], r.rotor_speed_radps[1],
               r.rotor_speed_radps[2], r.rotor_speed_radps[3]});
  }
  const fs::path file = write_table(t, out_dir, "control.csv", plan);
  Figure f;
  f.title = "control inputs and rotor speeds";
  f.height_px = 1000;
  f.panels.push_back(panel("collective thrust (along body -z)", "time [s]", "thrust [N]",
                           {Series::of(t, file, "time_s", "thrust_N", "thrust")}));
  f.panels.push_back(panel("body torques (FRD)", "time [s]", "torque [N m]",
                           {Series::of(t, file, "time_s", "tau_x_Nm", "tau_x"),
                            Series::of(t, file, "time_s", "tau_y_Nm", "tau_y"),
                            Series::of(t, file, "time_s", "tau_z_Nm", "tau_z")}));
  Panel rotors = panel("rotor speeds: commanded (dashed) and actual", "time [s]", "rotor speed [rad/s]", {});
  for (int i = 1; i <= 4; ++i) {
    const std::string n = std::to_string(i);
    rotors.series.push_back(Series::of(t, file, "time_s", "w" + n + "_radps", "rotor " + n));
    rotors.series.push_back(dashed(Series::of(t, file, "time_s", "cmd_w" + n + "_radps", "rotor " + n + " cmd")));
  }
  f.panels.push_back(rotors);
  plan.figures.push_back({"control.png",
                          "Control inputs (collective thrust, body torques) and rotor speeds, commanded against "
                          "actual (after the motor lag).",
                          f});
}

void esn_prediction(const runlog::LoggedRun& run, const fs::path& out_dir, ReportPlan& plan) {
  if (!run.has_residual) {
    plan.skipped.push_back({"ESN prediction against label (Fig. 5.4)",
                            "no trustfly/learner/residual in the log (the run has no learning controller)"});
    return;
  }
  Table t({"time_s", "pred_f_n_N", "pred_f_e_N", "pred_f_d_N", "pred_tau_x_Nm", "pred_tau_y_Nm", "pred_tau_z_Nm",
           "label_f_n_N", "label_f_e_N", "label_f_d_N", "label_tau_x_Nm", "label_tau_y_Nm", "label_tau_z_Nm"});
  for (const auto& r : run.rows) {
    if (!r.esn_label_valid) continue;  // compare only where the label (5.5) exists
    const auto& pf = r.esn_prediction_force_ned_N;
    const auto& pt = r.esn_prediction_torque_body_Nm;
    const auto& lf = r.esn_label_force_ned_N;
    const auto& lt = r.esn_label_torque_body_Nm;
    t.add_row({r.time_s, pf[0], pf[1], pf[2], pt[0], pt[1], pt[2], lf[0], lf[1], lf[2], lt[0], lt[1], lt[2]});
  }
  if (t.empty()) {
    plan.skipped.push_back({"ESN prediction against label (Fig. 5.4)", "no step of the log has a valid label"});
    return;
  }
  const fs::path file = write_table(t, out_dir, "esn_residual.csv", plan);
  Figure f;
  f.title = "ESN prediction y[k] (5.12) against the label (5.5)";
  f.height_px = 1500;
  const char* axes[] = {"f_n_N", "f_e_N", "f_d_N", "tau_x_Nm", "tau_y_Nm", "tau_z_Nm"};
  const char* labels[] = {"f_a north [N]", "f_a east [N]", "f_a down [N]", "tau_a x [N m]", "tau_a y [N m]",
                          "tau_a z [N m]"};
  for (int i = 0; i < 6; ++i) {
    const std::string a = axes[i];
    f.panels.push_back(panel("", "time [s]", labels[i],
                             {Series::of(t, file, "time_s", "label_" + a, "label"),
                              dashed(Series::of(t, file, "time_s", "pred_" + a, "ESN prediction"))}));
  }
  plan.figures.push_back({"esn_prediction.png",
                          "ESN prediction of the residual force (NED) and torque (body) against its label, per "
                          "component (thesis Fig. 5.4); " +
                              std::to_string(run.snapshots.size()) + " weight snapshot(s) in the log.",
                          f});
}

void estimates(const runlog::LoggedRun& run, const sim::ScenarioSpec* scenario, const fs::path& out_dir,
               ReportPlan& plan) {
  if (!run.has_status) {
    plan.skipped.push_back({"mass and inertia estimates (Fig. 4.4c)", "no trustfly/controller/status in the log"});
    return;
  }
  Table t({"time_s", "mass_est_kg", "true_mass_kg", "J_xx_est_kgm2", "J_yy_est_kgm2", "J_zz_est_kgm2",
           "J_error_norm_kgm2"});
  for (std::size_t k = 0; k < run.rows.size(); ++k) {
    const auto& r = run.rows[k];
    const auto& J = r.inertia_estimate_diag_kgm2;
    // |J_hat - J|_2, the spectral norm of Fig. 4.4(c) (a symmetric matrix: its largest |eigenvalue|).
    double error_norm = 0.0;
    if (scenario != nullptr) {
      const Eigen::Matrix3d error = run.logged[k].inertia_estimate_kgm2 - true_inertia_kgm2(*scenario, r.time_s);
      error_norm = Eigen::JacobiSVD<Eigen::Matrix3d>(error).singularValues()[0];
    }
    t.add_row({r.time_s, r.mass_estimate_kg, r.true_mass_kg, J[0], J[1], J[2], error_norm});
  }
  const fs::path file = write_table(t, out_dir, "estimates.csv", plan);
  Figure f;
  f.title = "mass and inertia estimates of the controller";
  f.height_px = scenario != nullptr ? 1100 : 800;
  f.panels.push_back(panel("mass", "time [s]", "mass [kg]",
                           {Series::of(t, file, "time_s", "mass_est_kg", "estimate m_hat"),
                            dashed(Series::of(t, file, "time_s", "true_mass_kg", "true (plant)"))}));
  f.panels.push_back(panel("inertia (diagonal of the estimate)", "time [s]", "J [kg m^2]",
                           {Series::of(t, file, "time_s", "J_xx_est_kgm2", "J_hat_xx"),
                            Series::of(t, file, "time_s", "J_yy_est_kgm2", "J_hat_yy"),
                            Series::of(t, file, "time_s", "J_zz_est_kgm2", "J_hat_zz")}));
  if (scenario != nullptr)
    f.panels.push_back(panel("inertia estimation error", "time [s]", "|J_hat - J|_2 [kg m^2]",
                             {Series::of(t, file, "time_s", "J_error_norm_kgm2", "|J_hat - J|_2")}));
  plan.figures.push_back(
      {"estimates.png",
       std::string("Mass estimate against the plant's mass and inertia estimates (thesis Fig. 4.4c)") +
           (scenario != nullptr ? ", with the inertia estimation error against the scenario's true inertia schedule"
                                : "; no scenario metadata, so no true inertia and no estimation error") +
           ". A non-adaptive law reports its fixed nominal values.",
       f});
}

void disturbance(const runlog::LoggedRun& run, const fs::path& out_dir, ReportPlan& plan) {
  if (!run.has_disturbance) {
    plan.skipped.push_back({"disturbance components", "no trustfly/disturbance/wrench in the log"});
    return;
  }
  std::vector<std::string> sources;  // in order of first appearance
  for (const auto& logged : run.logged)
    if (logged.wrench)
      for (const auto& c : logged.wrench->components)
        if (std::find(sources.begin(), sources.end(), c.source) == sources.end()) sources.push_back(c.source);
  std::vector<std::string> columns{"time_s",     "total_f_n_N",    "total_f_e_N",    "total_f_d_N",
                                   "total_tau_x_Nm", "total_tau_y_Nm", "total_tau_z_Nm", "thrust_ratio",
                                   "wind_n_mps", "wind_e_mps",     "wind_d_mps"};
  std::vector<std::string> safe;
  for (const auto& s : sources) {
    std::string base = column_safe(s);
    while (std::find(safe.begin(), safe.end(), base) != safe.end()) base += "_";
    safe.push_back(base);
    for (const char* suffix : {"_f_n_N", "_f_e_N", "_f_d_N", "_tau_norm_Nm"}) columns.push_back(base + suffix);
  }
  Table t(columns);
  for (std::size_t k = 0; k + 1 < run.rows.size(); ++k) {  // the last wrench is never applied
    const auto& d = run.rows[k].disturbance;
    std::vector<double> row{run.rows[k].time_s,       d.force_ned_N[0],          d.force_ned_N[1],
                            d.force_ned_N[2],         d.torque_body_Nm[0],       d.torque_body_Nm[1],
                            d.torque_body_Nm[2],      d.thrust_ratio,            d.wind_velocity_ned_mps[0],
                            d.wind_velocity_ned_mps[1], d.wind_velocity_ned_mps[2]};
    for (const auto& s : sources) {
      static const std::vector<sim::WrenchComponent> kNoComponents;
      const auto& step = run.logged[k].wrench ? run.logged[k].wrench->components : kNoComponents;
      const auto it = std::find_if(step.begin(), step.end(), [&](const auto& c) { return c.source == s; });
      if (it == step.end()) {
        row.insert(row.end(), {0.0, 0.0, 0.0, 0.0});
      } else {
        row.insert(row.end(), {it->force_ned_N[0], it->force_ned_N[1], it->force_ned_N[2], it->torque_body_Nm.norm()});
      }
    }
    t.add_row(row);
  }
  const fs::path file = write_table(t, out_dir, "disturbance.csv", plan);
  Figure f;
  f.title = "disturbance wrench: total and per source";
  f.height_px = 1500;
  const char* axis_names[] = {"north", "east", "down"};
  const char* axis_cols[] = {"_f_n_N", "_f_e_N", "_f_d_N"};
  for (int a = 0; a < 3; ++a) {
    Panel p = panel(std::string("force, ") + axis_names[a], "time [s]", "force [N]",
                    {Series::of(t, file, "time_s", std::string("total") + axis_cols[a], "total f_a")});
    for (std::size_t i = 0; i < sources.size(); ++i)
      p.series.push_back(dashed(Series::of(t, file, "time_s", safe[i] + axis_cols[a], sources[i])));
    f.panels.push_back(p);
  }
  Panel torque = panel("torque (body): total components and per-source norm", "time [s]", "torque [N m]",
                       {Series::of(t, file, "time_s", "total_tau_x_Nm", "total tau_x"),
                        Series::of(t, file, "time_s", "total_tau_y_Nm", "total tau_y"),
                        Series::of(t, file, "time_s", "total_tau_z_Nm", "total tau_z")});
  for (std::size_t i = 0; i < sources.size(); ++i)
    torque.series.push_back(dashed(Series::of(t, file, "time_s", safe[i] + "_tau_norm_Nm", "|" + sources[i] + "|")));
  f.panels.push_back(torque);
  f.panels.push_back(panel("air velocity (drives drag) and ground-effect thrust ratio", "time [s]",
                           "wind [m/s], ratio [-]",
                           {Series::of(t, file, "time_s", "wind_n_mps", "wind north"),
                            Series::of(t, file, "time_s", "wind_e_mps", "wind east"),
                            Series::of(t, file, "time_s", "wind_d_mps", "wind down"),
                            dashed(Series::of(t, file, "time_s", "thrust_ratio", "T_IGE / T_OGE"))}));
  std::string caption = "Disturbance components: lumped force f_a (NED) per axis, total and per source; torque "
                        "tau_a (body); wind and ground-effect ratio. Sources: ";
  for (std::size_t i = 0; i < sources.size(); ++i) caption += (i ? ", " : "") + sources[i];
  if (sources.empty()) caption += "none";
  plan.figures.push_back({"disturbance.png", caption + ".", f});
}

void esp(const std::optional<esn::EspReport>& report, const std::string& why_not, const fs::path& out_dir,
         ReportPlan& plan) {
  if (!report) {
    plan.skipped.push_back({"ESP index per layer (5.13)", why_not});
    return;
  }
  Table t({"layer", "esp_index", "spectral_radius"});
  for (std::size_t l = 0; l < report->index_per_layer.size(); ++l)
    t.add_row({static_cast<double>(l + 1), report->index_per_layer[l], report->spectral_radius_per_layer[l]});
  const fs::path file = write_table(t, out_dir, "esp_index.csv", plan);
  Figure f;
  f.title = "echo state property index per layer";
  f.height_px = 700;
  Panel a = panel("ESPI (5.13): mean distance from the zero-state run after the washout", "layer", "ESPI",
                  {Series::of(t, file, "layer", "esp_index", "ESPI")});
  a.series[0].style = "linespoints";
  Panel b = panel("spectral radius of W (5.4)", "layer", "rho(W)",
                  {Series::of(t, file, "layer", "spectral_radius", "rho")});
  b.series[0].style = "linespoints";
  f.panels = {a, b};
  plan.figures.push_back({"esp_index.png",
                          "ESP index per layer over " + std::to_string(report->initial_conditions) +
                              " random initial states, " + std::to_string(report->steps) + " logged inputs, washout " +
                              std::to_string(report->washout_steps) + " (a small index: the reservoir forgets its "
                              "initial state).",
                          f});
}

}  // namespace

Eigen::Matrix3d true_inertia_kgm2(const sim::ScenarioSpec& scenario, double time_s) {
  Eigen::Matrix3d J = scenario.vehicle.inertia_kgm2;
  for (const auto& change : scenario.plant.mass_schedule)
    if (change.time_s <= time_s + 1e-9 && change.inertia_kgm2) J = *change.inertia_kgm2;
  return J;
}

// The scenario's report_spans (e.g. 5.6.4's FNN training span and the in- and
// out-of-distribution parts of its test period) shaded on every plot over time, as
// Fig. 5.6 marks them. A span that holds another ("whole test period") is left to the
// table: shading it too would cover its parts twice.
void mark_report_spans(const std::vector<sim::ReportSpan>& spans, ReportPlan& plan) {
  std::vector<plot::Band> bands;
  for (const auto& s : spans) {
    const bool holds_another = std::any_of(spans.begin(), spans.end(), [&](const sim::ReportSpan& o) {
      return &o != &s && o.from_s >= s.from_s && o.to_s <= s.to_s && (o.from_s > s.from_s || o.to_s < s.to_s);
    });
    if (!holds_another) bands.push_back({s.from_s, s.to_s, s.label});
  }
  for (auto& f : plan.figures)
    for (auto& panel : f.figure.panels)
      if (!panel.three_d && panel.x_label.rfind("time", 0) == 0) panel.bands = bands;
}

ReportPlan plan_report(const runlog::LoggedRun& run, const std::optional<esn::EspReport>& esp_report,
                       const std::string& esp_why_not, const sim::ScenarioSpec* scenario, const fs::path& out_dir) {
  ReportPlan plan;
  trajectory_and_errors(run, out_dir, plan);
  control_inputs(run, out_dir, plan);
  esn_prediction(run, out_dir, plan);
  estimates(run, scenario, out_dir, plan);
  disturbance(run, out_dir, plan);
  esp(esp_report, esp_why_not, out_dir, plan);
  if (scenario) mark_report_spans(scenario->report_spans, plan);
  return plan;
}

}  // namespace tf::report
