#pragma once
// Metrics of one controller over several seeds, and their text and JSON forms (shared by
// `trustfly sim` and the distributed launcher so both print the same table).
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tf/core/json_text.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/sim/scenario.hpp"
#include "tf/sim/span_metrics.hpp"

namespace tf::sim {

struct ControllerSummary {
  std::string scenario;
  std::string controller;
  std::uint32_t seeds = 0;
  double duration_s = 0.0;
  std::array<double, 3> mae_m{};      ///< mean over seeds
  std::array<double, 3> mae_std_m{};  ///< sample standard deviation over seeds (0 for one seed)
  std::array<double, 3> rmse_m{};     ///< mean over seeds
  double max_error_m = 0.0;           ///< worst over seeds
  double final_error_m = 0.0;         ///< mean over seeds
  std::uint64_t steps = 0;            ///< control steps per run
  double wall_s = 0.0;                ///< summed over seeds
  double realtime_factor = 0.0;       ///< simulated seconds per wall second
  bool all_finite = true;
  /// Runs (seeds) that crashed, and the first of those crashes.
  std::uint32_t crashes = 0;
  std::optional<dynamics::Crash> first_crash;
};

/// "crashed at t = <s> s, impact <m/s> m/s" (the wording `trustfly sim` and up use).
std::string crash_text(const dynamics::Crash& crash);

/// The crash a crash_text() starts `text` with (as the plant's FINISHED heartbeat
/// carries it, rounded as printed), or nothing when `text` does not start with one.
std::optional<dynamics::Crash> parse_crash_text(std::string_view text);

/// Exit code of a command that flew these runs: 3 if a run diverged, else 4 if a run
/// crashed, else 0 (docs/usage.md, "Exit codes").
int flight_exit_code(const std::vector<ControllerSummary>& summaries);

ControllerSummary summarize(const ScenarioSpec& spec, const std::string& controller,
                            const std::vector<RunResult>& runs);

/// Aligned table, one row per controller, with the scenario's published results beside.
std::string format_table(const ScenarioSpec& spec, const std::vector<ControllerSummary>& summaries);

/// JSON list, one object per controller: "scenario", "controller", "seeds", "duration_s",
/// "mae_m", "mae_std_m", "rmse_m", "max_error_m", "steps", "wall_s", "final_error_m",
/// "realtime_factor", "all_finite" (false: a run diverged), "spans" (the scenario's
/// report_spans with this controller's MAE, from `spans`; [] without) and "published"
/// (the scenario's published results for this controller: "mae_m", "source"), "crashes" and
/// "crash" ({"time_s","impact_speed_mps","tilt_rad"} of the first crash, or null).
core::Json summary_json(const ScenarioSpec& spec, const std::vector<ControllerSummary>& summaries,
                        const std::vector<SpanMae>& spans = {});

/// summary_json as text (core::json_text).
std::string format_json(const ScenarioSpec& spec, const std::vector<ControllerSummary>& summaries,
                        const std::vector<SpanMae>& spans = {});

}  // namespace tf::sim
