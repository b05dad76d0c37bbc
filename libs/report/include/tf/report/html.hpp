#pragma once
// index.html of `trustfly report`: the metrics table, every figure with its caption, the
// figures that were skipped and why, and links to the CSV tables. A small inline script
// checks that every image loaded (non-zero natural size) and writes the result into
// <p id="image-check">, which the headless-browser test reads.
#include <string>
#include <vector>

#include "tf/report/figures.hpp"

namespace tf::report {

struct ReportPage {
  std::string title;
  std::string source_file;
  std::string metrics_table;      ///< as `trustfly sim` prints it
  std::vector<std::string> notes;  ///< facts about the log (reference source, vehicles skipped, ...)
};

std::string index_html(const ReportPage& page, const ReportPlan& plan);

/// The fleet page (a log with several vehicles): the per-vehicle error table, the fleet
/// metrics, the top view of every track and a link to each vehicle's own page.
struct FleetPage {
  std::string title;
  std::string source_file;
  std::string errors_table;   ///< one row per vehicle
  std::string fleet_metrics;  ///< sim::format_fleet_metrics
  std::vector<std::string> notes;
  struct VehicleLink {
    std::string href;  ///< "vehicle-2/index.html"
    std::string text;
  };
  std::vector<VehicleLink> vehicles;
};

std::string fleet_index_html(const FleetPage& page, const ReportPlan& plan);

/// Text with &, <, >, " escaped.
std::string html_escape(const std::string& text);

}  // namespace tf::report
