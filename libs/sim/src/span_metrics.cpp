#include "tf/sim/span_metrics.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace tf::sim {

SpanMae span_mae(const std::vector<ReportSpan>& spans, const std::string& controller,
                 const std::vector<RunResult>& runs) {
  SpanMae out;
  out.controller = controller;
  out.mae_m.assign(spans.size(), {0.0, 0.0, 0.0});
  for (std::size_t s = 0; s < spans.size(); ++s) {
    for (const auto& run : runs) {
      std::array<double, 3> sum{};
      std::size_t n = 0;
      for (const auto& r : run.rows) {
        // Stamps are sums of T_s: a nanosecond of slack puts 27.99999999999 s into 28-31 s.
        constexpr double kSlack_s = 1e-9;
        if (r.time_s < spans[s].from_s - kSlack_s || r.time_s >= spans[s].to_s - kSlack_s) continue;
        const Eigen::Vector3d e = r.truth.position_ned_m - r.reference_position_ned_m;
        for (int i = 0; i < 3; ++i) sum[static_cast<std::size_t>(i)] += std::abs(e[i]);
        ++n;
      }
      for (std::size_t i = 0; i < 3; ++i) {
        out.mae_m[s][i] += n > 0 ? sum[i] / static_cast<double>(n) / static_cast<double>(runs.size())
                                 : std::numeric_limits<double>::quiet_NaN();
      }
    }
  }
  return out;
}

std::string format_span_table(const std::vector<ReportSpan>& spans, const std::vector<SpanMae>& rows) {
  std::string text = "MAE per span [m] (mean over seeds)\n";
  char line[256];
  std::snprintf(line, sizeof line, "%-14s %-36s %9s %9s %9s\n", "controller", "span", "x", "y", "z");
  text += line;
  for (const auto& row : rows) {
    for (std::size_t s = 0; s < spans.size(); ++s) {
      char span[96];
      std::snprintf(span, sizeof span, "%g-%g s %s", spans[s].from_s, spans[s].to_s, spans[s].label.c_str());
      std::snprintf(line, sizeof line, "%-14s %-36s %9.4f %9.4f %9.4f\n", row.controller.c_str(), span,
                    row.mae_m[s][0], row.mae_m[s][1], row.mae_m[s][2]);
      text += line;
    }
  }
  return text;
}

}  // namespace tf::sim
