#pragma once
// Which switches between the learned compensation and the base law get a log line.
//
// A learner that keeps missing its report deadline by a hair makes the controller switch
// off and on many times a second; a line for each buries everything else in the log. The
// first switch always gets its line, later ones at most one per `min_interval_s` of
// flight time (the step, not the wall clock, so a lockstep run logs the same lines every
// time), and a line says how many switches it stands for. The heartbeat and the status
// still carry every switch.
#include <cstdint>
#include <string>

namespace tf::controller {

class FallbackLog {
 public:
  FallbackLog(double control_period_s, double min_interval_s)
      : min_interval_steps_(static_cast<std::uint64_t>(min_interval_s / control_period_s)) {}

  /// A switch at `step`: whether to log it. Returns false and counts it when a line was
  /// written less than the interval ago.
  bool switched(std::uint64_t step) {
    if (logged_any_ && step < last_logged_step_ + min_interval_steps_) {
      ++unlogged_;
      return false;
    }
    logged_any_ = true;
    last_logged_step_ = step;
    return true;
  }

  /// " (N switches since the last line not logged)" when switches were skipped since the
  /// last line, else ""; resets the count.
  std::string skipped_suffix() {
    if (unlogged_ == 0) return "";
    const std::string text = " (" + std::to_string(unlogged_) + " switch(es) since the previous line not logged)";
    unlogged_ = 0;
    return text;
  }

  std::uint64_t unlogged() const { return unlogged_; }

 private:
  std::uint64_t min_interval_steps_;
  std::uint64_t last_logged_step_ = 0;
  bool logged_any_ = false;
  std::uint64_t unlogged_ = 0;
};

}  // namespace tf::controller
