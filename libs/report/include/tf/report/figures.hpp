#pragma once
// The figures of `trustfly report`: writes the CSV tables of a logged run into the
// output directory and describes each PNG as a plot::Figure over them. Figures whose
// topics are missing from the log are listed as skipped, with the reason.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tf/esn/esp_index.hpp"
#include "tf/plot/gnuplot.hpp"
#include "tf/runlog/reader.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::report {

struct ReportFigure {
  std::string png;  ///< file name in the output directory
  std::string caption;
  plot::Figure figure;
};

struct SkippedFigure {
  std::string name;
  std::string reason;
};

struct ReportPlan {
  std::vector<ReportFigure> figures;
  std::vector<SkippedFigure> skipped;
  std::vector<std::string> tables;  ///< CSV file names written
};

/// Writes the tables and returns the figures to render. `esp` is the ESP index report
/// when there is one; `esp_why_not` says why not otherwise. `scenario` (rebuilt from the
/// log's metadata, or nullptr) gives the plant's true inertia over time, for the
/// inertia estimation error of Fig. 4.4(c).
ReportPlan plan_report(const runlog::LoggedRun& run, const std::optional<esn::EspReport>& esp,
                       const std::string& esp_why_not, const sim::ScenarioSpec* scenario,
                       const std::filesystem::path& out_dir);

/// The plant's inertia at time t: the vehicle's, with every scheduled change at or
/// before t applied (as dynamics::Plant applies them, within 1 ns).
Eigen::Matrix3d true_inertia_kgm2(const sim::ScenarioSpec& scenario, double time_s);

}  // namespace tf::report
