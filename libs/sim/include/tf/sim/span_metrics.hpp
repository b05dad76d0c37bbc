#pragma once
// Tracking error per time span of a run (e.g. thesis 5.6.4 / Fig. 5.6: the FNN's
// training span 0-28 s, the in-distribution test spans 28-31 s and 39-50 s, the
// out-of-distribution span 31-39 s), for the scenario's `report_spans`.
#include <array>
#include <string>
#include <vector>

#include "tf/sim/embedded_run.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::sim {

struct SpanMae {
  std::string controller;
  /// Per span, MAE per NED axis, mean over seeds (rows with from_s <= t < to_s, 1 ns of slack).
  std::vector<std::array<double, 3>> mae_m;
};

SpanMae span_mae(const std::vector<ReportSpan>& spans, const std::string& controller,
                 const std::vector<RunResult>& runs);

/// One row per controller and span: "controller  span (from-to s, label)  x y z".
std::string format_span_table(const std::vector<ReportSpan>& spans, const std::vector<SpanMae>& rows);

}  // namespace tf::sim
