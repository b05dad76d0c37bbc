#include "tf/sim/summary.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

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
  s.realtime_factor = s.wall_s > 0 ? spec.duration_s * n / s.wall_s : 0.0;
  return s;
}

std::string crash_text(const dynamics::Crash& crash) {
  char text[128];
  std::snprintf(text, sizeof text, "crashed at t = %.3f s, impact %.2f m/s (tilt %.0f deg)", crash.time_s,
                crash.impact_speed_mps, crash.tilt_rad * 180.0 / 3.141592653589793);
  return text;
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

namespace {
std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
      continue;
    }
    out += c;
  }
  return out + "\"";
}
std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
std::string json_array(const std::array<double, 3>& a) {
  return "[" + json_number(a[0]) + ", " + json_number(a[1]) + ", " + json_number(a[2]) + "]";
}
}  // namespace

std::string format_json(const std::vector<ControllerSummary>& summaries) {
  std::ostringstream out;
  out << "[\n";
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const auto& s = summaries[i];
    out << "  {\"scenario\": " << json_string(s.scenario) << ", \"controller\": " << json_string(s.controller)
        << ", \"seeds\": " << s.seeds << ", \"duration_s\": " << json_number(s.duration_s)
        << ", \"mae_m\": " << json_array(s.mae_m) << ", \"mae_std_m\": " << json_array(s.mae_std_m)
        << ", \"rmse_m\": " << json_array(s.rmse_m) << ", \"max_error_m\": " << json_number(s.max_error_m)
        << ", \"steps\": " << s.steps << ", \"wall_s\": " << json_number(s.wall_s)
        << ", \"crashes\": " << s.crashes << ", \"crash\": ";
    if (s.first_crash) {
      out << "{\"time_s\": " << json_number(s.first_crash->time_s)
          << ", \"impact_speed_mps\": " << json_number(s.first_crash->impact_speed_mps)
          << ", \"tilt_rad\": " << json_number(s.first_crash->tilt_rad) << "}";
    } else {
      out << "null";
    }
    out << "}"
        << (i + 1 < summaries.size() ? "," : "") << "\n";
  }
  out << "]\n";
  return out.str();
}

}  // namespace tf::sim
