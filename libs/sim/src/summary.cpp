#include "tf/sim/summary.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

namespace tf::sim {

ControllerSummary summarize(const ScenarioSpec& spec, const std::string& controller,
                            const std::vector<RunResult>& runs) {
  ControllerSummary s;
  s.scenario = spec.name;
  s.controller = controller;
  s.seeds = static_cast<std::uint32_t>(runs.size());
  s.duration_s = spec.duration_s;
  s.steps = spec.step_count();
  if (runs.empty()) return s;
  const double n = static_cast<double>(runs.size());
  for (const auto& r : runs) {
    s.all_finite = s.all_finite && r.metrics.finite;
    for (std::size_t i = 0; i < 3; ++i) {
      s.mae_m[i] += r.metrics.mae_m[i] / n;
      s.rmse_m[i] += r.metrics.rmse_m[i] / n;
    }
    s.max_error_m = std::max(s.max_error_m, r.metrics.max_error_m);
    s.final_error_m += r.metrics.final_error_m / n;
    s.wall_s += r.wall_time_s;
    if (r.crash) {
      ++s.crashes;
      if (!s.first_crash) s.first_crash = r.crash;
    }
  }
  if (runs.size() > 1) {
    for (std::size_t i = 0; i < 3; ++i) {
      double sq = 0;
      for (const auto& r : runs) sq += (r.metrics.mae_m[i] - s.mae_m[i]) * (r.metrics.mae_m[i] - s.mae_m[i]);
      s.mae_std_m[i] = std::sqrt(sq / (n - 1));
    }
  }
  // Of the time flown: a run stopped early (fewer states than the scenario's) flew only
  // its states' span, and dividing the whole duration by its wall time overstates it.
  double flown_s = 0.0;
  for (const auto& r : runs) {
    const bool partial = r.metrics.samples > 0 && r.metrics.samples < spec.step_count() + 1;
    flown_s += partial ? static_cast<double>(r.metrics.samples - 1) * spec.control_period_s : spec.duration_s;
  }
  s.realtime_factor = s.wall_s > 0 ? flown_s / s.wall_s : 0.0;
  return s;
}

std::string crash_text(const dynamics::Crash& crash) {
  char text[128];
  std::snprintf(text, sizeof text, "crashed at t = %.3f s, impact %.2f m/s (tilt %.0f deg)", crash.time_s,
                crash.impact_speed_mps, crash.tilt_rad * 180.0 / std::numbers::pi);
  return text;
}

std::optional<dynamics::Crash> parse_crash_text(std::string_view text) {
  const std::string head(text.substr(0, 128));
  dynamics::Crash crash;
  double tilt_deg = 0.0;
  if (std::sscanf(head.c_str(), "crashed at t = %lf s, impact %lf m/s (tilt %lf deg)", &crash.time_s,
                  &crash.impact_speed_mps, &tilt_deg) != 3)
    return std::nullopt;
  crash.tilt_rad = tilt_deg * std::numbers::pi / 180.0;
  return crash;
}

int flight_exit_code(const std::vector<ControllerSummary>& summaries) {
  bool crashed = false;
  for (const auto& s : summaries) {
    if (!s.all_finite) return 3;
    crashed = crashed || s.crashes > 0;
  }
  return crashed ? 4 : 0;
}

std::string format_table(const ScenarioSpec& spec, const std::vector<ControllerSummary>& summaries) {
  std::ostringstream out;
  char line[512];
  out << "scenario " << spec.name << " (" << spec.source_file << "), " << spec.duration_s << " s, "
      << spec.step_count() << " control steps of " << spec.control_period_s << " s\n";
  std::snprintf(line, sizeof line, "%-12s %5s  %-28s %-28s %-28s %9s %9s %8s\n", "controller", "seeds",
                "MAE x / y / z [m]", "MAE std x / y / z [m]", "RMSE x / y / z [m]", "max [m]", "final [m]", "x real");
  out << line;
  for (const auto& s : summaries) {
    std::snprintf(line, sizeof line,
                  "%-12s %5u  %8.4f %8.4f %8.4f   %8.4f %8.4f %8.4f   %8.4f %8.4f %8.4f   %9.4f %9.4f %8.0f%s\n",
                  s.controller.c_str(), s.seeds, s.mae_m[0], s.mae_m[1], s.mae_m[2], s.mae_std_m[0], s.mae_std_m[1],
                  s.mae_std_m[2], s.rmse_m[0], s.rmse_m[1], s.rmse_m[2], s.max_error_m, s.final_error_m,
                  s.realtime_factor, s.all_finite ? "" : "  DIVERGED");
    out << line;
    if (s.first_crash) {
      out << "  " << s.controller << ": " << crash_text(*s.first_crash);
      if (s.seeds > 1) out << " (" << s.crashes << " of " << s.seeds << " seeds crashed)";
      out << "\n";
    }
  }
  if (!spec.published_results.empty()) {
    out << "published results for comparison:\n";
    for (const auto& p : spec.published_results) {
      std::snprintf(line, sizeof line, "%-12s        %8.4f %8.4f %8.4f   (%s)\n", p.controller.c_str(), p.mae_m[0],
                    p.mae_m[1], p.mae_m[2], p.source.c_str());
      out << line;
    }
  }
  return out.str();
}

core::Json summary_json(const ScenarioSpec& spec, const std::vector<ControllerSummary>& summaries,
                        const std::vector<SpanMae>& spans) {
  using core::Json;
  Json list = Json::array();
  for (const auto& s : summaries) {
    Json o = {{"scenario", s.scenario},
              {"controller", s.controller},
              {"seeds", s.seeds},
              {"duration_s", s.duration_s},
              {"mae_m", s.mae_m},
              {"mae_std_m", s.mae_std_m},
              {"rmse_m", s.rmse_m},
              {"max_error_m", s.max_error_m},
              {"steps", s.steps},
              {"wall_s", s.wall_s},
              {"final_error_m", s.final_error_m},
              {"realtime_factor", s.realtime_factor},
              {"all_finite", s.all_finite},
              {"crashes", s.crashes}};
    o["crash"] = s.first_crash ? Json{{"time_s", s.first_crash->time_s},
                                      {"impact_speed_mps", s.first_crash->impact_speed_mps},
                                      {"tilt_rad", s.first_crash->tilt_rad}}
                               : Json(nullptr);
    Json span_list = Json::array();
    for (const auto& row : spans) {
      if (row.controller != s.controller) continue;
      for (std::size_t i = 0; i < spec.report_spans.size() && i < row.mae_m.size(); ++i) {
        const auto& span = spec.report_spans[i];
        span_list.push_back({{"from_s", span.from_s}, {"to_s", span.to_s}, {"label", span.label},
                             {"mae_m", row.mae_m[i]}});
      }
    }
    o["spans"] = std::move(span_list);
    Json published = Json::array();
    for (const auto& p : spec.published_results)
      if (p.controller == s.controller) published.push_back({{"mae_m", p.mae_m}, {"source", p.source}});
    o["published"] = std::move(published);
    list.push_back(std::move(o));
  }
  return list;
}

std::string format_json(const ScenarioSpec& spec, const std::vector<ControllerSummary>& summaries,
                        const std::vector<SpanMae>& spans) {
  return core::json_text(summary_json(spec, summaries, spans));
}

}  // namespace tf::sim
