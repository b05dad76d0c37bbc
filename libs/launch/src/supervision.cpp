#include "tf/launch/supervision.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "tf/deploy/executables.hpp"
#include "tf/deploy/start_order.hpp"

namespace tf::launch {
namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

Action log(Action::Level level, std::string text) {
  Action a;
  a.kind = Action::Kind::kLog;
  a.level = level;
  a.text = std::move(text);
  return a;
}

bool says_ready(BeatState s) {
  return s == BeatState::kReady || s == BeatState::kRunning || s == BeatState::kFinished;
}

}  // namespace

const char* to_string(BeatState state) {
  switch (state) {
    case BeatState::kStarting: return "STARTING";
    case BeatState::kReady: return "READY";
    case BeatState::kRunning: return "RUNNING";
    case BeatState::kStopping: return "STOPPING";
    case BeatState::kFinished: return "FINISHED";
    case BeatState::kFailed: return "FAILED";
  }
  return "?";
}

const char* to_string(Life life) {
  switch (life) {
    case Life::kWaiting: return "waiting";
    case Life::kStarting: return "starting";
    case Life::kReady: return "ready";
    case Life::kRunning: return "running";
    case Life::kFrozen: return "frozen";
    case Life::kRestartPending: return "restart pending";
    case Life::kFinished: return "finished";
    case Life::kFailed: return "failed";
  }
  return "?";
}

const char* to_string(Outcome o) {
  return o == Outcome::kFinished ? "finished" : o == Outcome::kFailed ? "failed" : "stopped";
}

Plan make_plan(const deploy::Manifest& m) {
  Plan plan;
  plan.order = deploy::start_order(m);  // checks every `after:` name
  for (const auto& s : m.services) {
    Plan::Service p;
    p.name = s.name;
    p.executable = s.executable;
    for (const auto& dep : s.after) p.after.push_back(static_cast<std::size_t>(m.find(dep) - m.services.data()));
    p.ready_when_started = s.ready == deploy::Readiness::kStarted;
    p.ready_timeout_s = s.ready_timeout_s;
    p.silence_timeout_s = s.silence_timeout_s;
    p.restart = s.restart;
    p.plant = s.executable == deploy::kPlantExecutable;
    plan.services.push_back(std::move(p));
  }
  plan.foreign_roles = m.foreign_roles;
  plan.foreign_timeout_s = m.foreign_timeout_s;
  plan.stop_timeout_s = m.stop_timeout_s;
  plan.domain_id = m.domain_id;
  return plan;
}

Supervision::Supervision(Plan plan)
    : plan_(std::move(plan)), tracked_(plan_.services.size()), foreign_found_(plan_.foreign_roles.size(), false) {}

bool Supervision::has_plant() const {
  return std::any_of(plan_.services.begin(), plan_.services.end(), [](const Plan::Service& s) { return s.plant; });
}

std::vector<std::size_t> Supervision::stop_order() const { return {plan_.order.rbegin(), plan_.order.rend()}; }

Actions Supervision::begin(double now_s) {
  Actions out;
  if (plan_.foreign_roles.empty()) {
    phase_ = Phase::kRunning;
    return tick(now_s);
  }
  for (const auto& r : plan_.foreign_roles) out.push_back(log(Action::Level::kInfo, "waiting for a foreign writer of '" + r + "'"));
  foreign_give_up_s_ = now_s + plan_.foreign_timeout_s;
  return out;
}

void Supervision::foreign_writer_seen(const std::string& topic) {
  for (std::size_t i = 0; i < plan_.foreign_roles.size(); ++i)
    if (plan_.foreign_roles[i] == topic) foreign_found_[i] = true;
}

void Supervision::fail(std::string why) {
  if (!failure_.empty()) return;  // keep the first cause
  outcome_ = Outcome::kFailed;
  failure_ = std::move(why);
}

Actions Supervision::stop_all() {
  phase_ = Phase::kStopping;
  Action a;
  a.kind = Action::Kind::kStopAll;
  return {a};
}

void Supervision::finish(double now_s) {
  outcome_ = Outcome::kFinished;
  phase_ = Phase::kDraining;  // the others end by themselves after the last step
  drain_give_up_s_ = now_s + plan_.stop_timeout_s;
}

Actions Supervision::stop_signal(int signo, const std::string& signal_name) {
  if (phase_ == Phase::kStopping) return {};
  if (phase_ != Phase::kDraining) {  // a finished run stays finished
    outcome_ = Outcome::kStopped;
    stop_signo_ = signo;
    failure_ = "stopped by SIG" + signal_name;
  }
  return stop_all();
}

Actions Supervision::started(std::size_t i, int pid, double now_s) {
  Tracked& t = tracked_.at(i);
  t.status.pids.push_back(pid);
  t.alive = true;
  t.started_s = now_s;
  t.beat.reset();
  t.said_finished_s.reset();
  t.status.life = plan_.services[i].ready_when_started ? Life::kReady : Life::kStarting;
  return {};
}

Actions Supervision::start_failed(std::size_t i, const std::string& why) {
  tracked_.at(i).status.life = Life::kFailed;
  fail(why);
  return phase_ == Phase::kStopping ? Actions{} : stop_all();
}

void Supervision::heartbeat(std::size_t i, int pid, BeatState state, const std::string& detail, double received_s) {
  Tracked& t = tracked_.at(i);
  if (!t.alive || t.status.pids.empty() || t.status.pids.back() != pid) return;  // an earlier run's
  t.beat = Beat{pid, state, detail, received_s};
}

bool Supervision::ready_for_dependents(std::size_t i) const {
  const Life l = tracked_[i].status.life;
  return l == Life::kReady || l == Life::kRunning || l == Life::kFinished;
}

bool Supervision::any_alive() const {
  return std::any_of(tracked_.begin(), tracked_.end(), [](const Tracked& t) { return t.alive; });
}

Actions Supervision::exited(std::size_t i, const ProcessExit& e, double now_s) {
  Tracked& t = tracked_.at(i);
  const Plan::Service& s = plan_.services[i];
  t.status.last_exit = e.describe;
  t.alive = false;
  if (phase_ == Phase::kRunning) return exited_while_running(i, e, now_s);
  t.status.life = e.success ? Life::kFinished : Life::kFailed;
  // Draining: the run finished and the services should end by themselves, cleanly.
  if (phase_ == Phase::kDraining && !e.success)
    fail("service '" + s.name + "' (pid " + std::to_string(e.pid) + ") " + e.describe +
         " after the plant ended the scenario");
  return {log(Action::Level::kInfo, s.name + " (pid " + std::to_string(e.pid) + ") " + e.describe)};
}

Actions Supervision::exited_while_running(std::size_t i, const ProcessExit& e, double now_s) {
  Tracked& t = tracked_[i];
  const Plan::Service& s = plan_.services[i];
  const bool before_ready = t.status.life == Life::kStarting;
  const std::string killed_for = std::exchange(t.killed_for, {});
  const std::string who = s.name + " (pid " + std::to_string(e.pid) + ")";
  Actions out;
  if (e.success) {
    t.status.life = Life::kFinished;
    if (!s.plant) return {log(Action::Level::kInfo, who + " finished")};
    out.push_back(log(Action::Level::kInfo, who + " ended the scenario"));
    // A fleet's run ends when every vehicle's plant has.
    bool all = true;
    for (std::size_t p = 0; p < plan_.services.size(); ++p)
      all = all && (!plan_.services[p].plant || tracked_[p].status.life == Life::kFinished);
    if (all) finish(now_s);
    return out;
  }
  const auto& r = s.restart;
  const std::string by_us = killed_for.empty() ? "" : " by the launcher: " + killed_for;
  if (r.policy == deploy::RestartPolicy::kOnFailure && t.status.restarts < r.max_restarts) {
    ++t.status.restarts;
    t.status.life = Life::kRestartPending;
    t.restart_at_s = now_s + r.backoff_s;
    return {log(Action::Level::kWarn, who + " " + e.describe + by_us + ": restarting it in " + seconds(r.backoff_s) +
                                          " (restart " + std::to_string(t.status.restarts) + " of " +
                                          std::to_string(r.max_restarts) + ")")};
  }
  t.status.life = Life::kFailed;
  fail("service '" + s.name + "' (" + s.executable + ", pid " + std::to_string(e.pid) + ") " + e.describe + by_us +
       (before_ready ? " before it was ready (its last lines are above)" : "") +
       (r.policy == deploy::RestartPolicy::kOnFailure ? " after " + std::to_string(t.status.restarts) + " restart(s)"
                                                      : ""));
  return stop_all();
}

void Supervision::ready_from_beats(Actions& out, double now_s) {
  for (std::size_t i : plan_.order) {
    Tracked& t = tracked_[i];
    const Plan::Service& s = plan_.services[i];
    if (!t.alive) continue;
    const std::optional<Beat>& hb = t.beat;
    if (t.status.life == Life::kStarting) {
      if (hb && says_ready(hb->state)) {
        t.status.life = Life::kReady;
        out.push_back(log(Action::Level::kInfo, s.name + " is ready (heartbeat " + to_string(hb->state) + " after " +
                                                    seconds(now_s - t.started_s) +
                                                    (hb->detail.empty() ? "" : ": " + hb->detail) + ")"));
      } else if (now_s - t.started_s > s.ready_timeout_s) {
        fail("service '" + s.name + "' (pid " + std::to_string(t.status.pids.back()) + ") was not ready within " +
             seconds(s.ready_timeout_s) + " (ready_timeout_s): " +
             (hb ? std::string("its last heartbeat says ") + to_string(hb->state) +
                       (hb->detail.empty() ? "" : " ('" + hb->detail + "')")
                 : "no heartbeat from its pid on DDS domain " + std::to_string(plan_.domain_id)));
        return;
      }
    }
    if (t.status.life == Life::kReady && hb && (hb->state == BeatState::kRunning || hb->state == BeatState::kFinished))
      t.status.life = Life::kRunning;
  }
}

void Supervision::start_ready(Actions& out, double now_s) {
  for (std::size_t i : plan_.order) {
    Tracked& t = tracked_[i];
    const bool gates_open = std::all_of(plan_.services[i].after.begin(), plan_.services[i].after.end(),
                                        [&](std::size_t d) { return ready_for_dependents(d); });
    if ((t.status.life == Life::kWaiting && gates_open) ||
        (t.status.life == Life::kRestartPending && now_s >= t.restart_at_s)) {
      t.status.life = Life::kStarting;  // until started(): asked once
      t.started_s = now_s;
      Action a;
      a.kind = Action::Kind::kStart;
      a.service = i;
      out.push_back(a);
    }
  }
}

// A ready service that still runs but whose heartbeat thread has gone quiet is frozen as
// a whole (SIGSTOP, a stall of its DDS stack, starvation): kill it, so that its restart
// policy or the run's failure follows as for a crash. Services that said FINISHED or
// FAILED are on their way out and are left to exit.
void Supervision::kill_silent(Actions& out, double now_s) {
  for (std::size_t i = 0; i < tracked_.size(); ++i) {
    Tracked& t = tracked_[i];
    const Plan::Service& s = plan_.services[i];
    if ((t.status.life != Life::kReady && t.status.life != Life::kRunning) || !t.alive || s.silence_timeout_s <= 0.0)
      continue;
    if (!t.beat || t.beat->state == BeatState::kFinished || t.beat->state == BeatState::kFailed) continue;
    const double silent_s = now_s - t.beat->received_s;
    if (silent_s < s.silence_timeout_s) continue;
    t.killed_for = "no heartbeat for " + seconds(silent_s) + " (silence_timeout_s " + seconds(s.silence_timeout_s) +
                   "): frozen";
    t.status.life = Life::kFrozen;
    out.push_back(log(Action::Level::kError, s.name + " (pid " + std::to_string(t.status.pids.back()) + "): " +
                                                 t.killed_for + "; killing it"));
    Action kill;
    kill.kind = Action::Kind::kKill;
    kill.service = i;
    out.push_back(kill);
  }
}

// The plants' end of the run. A plant that said FINISHED normally exits within a few
// seconds (it waits for its last states to be acknowledged); one that hangs after saying
// it does not hold the run: once every plant has ended or said FINISHED that long ago,
// the run is over.
bool Supervision::plants_done(Actions& out, double now_s) {
  const double grace_s = plan_.stop_timeout_s + 5.0;
  bool all = true, any_hung = false;
  for (std::size_t i = 0; i < tracked_.size(); ++i) {
    if (!plan_.services[i].plant) continue;
    Tracked& t = tracked_[i];
    if (t.alive && t.beat && (t.beat->state == BeatState::kRunning || t.beat->state == BeatState::kFinished) &&
        !t.said_running) {
      out.push_back(log(Action::Level::kInfo, plan_.services[i].name + " is running: the scenario started"));
      t.said_running = true;
    }
    if (t.alive && t.status.life == Life::kRunning && t.beat && t.beat->state == BeatState::kFinished &&
        !t.said_finished_s)
      t.said_finished_s = now_s;
    if (t.status.life == Life::kFinished) continue;
    if (t.alive && t.said_finished_s && now_s - *t.said_finished_s > grace_s) {
      any_hung = true;
      continue;
    }
    all = false;
  }
  if (!all || !any_hung) return false;
  for (std::size_t i = 0; i < tracked_.size(); ++i)
    if (plan_.services[i].plant && tracked_[i].alive)
      out.push_back(log(Action::Level::kWarn, plan_.services[i].name + " said FINISHED but has not exited; stopping it"));
  return true;
}

Actions Supervision::tick(double now_s) {
  Actions out;
  switch (phase_) {
    case Phase::kStopping:
      return out;
    case Phase::kForeignWait: {
      const auto missing = std::find(foreign_found_.begin(), foreign_found_.end(), false);
      if (missing == foreign_found_.end()) {
        phase_ = Phase::kRunning;
        break;
      }
      if (now_s >= foreign_give_up_s_) {
        const std::string& role = plan_.foreign_roles[static_cast<std::size_t>(missing - foreign_found_.begin())];
        fail("no writer of the foreign role '" + role + "' was discovered on DDS domain " +
             std::to_string(plan_.domain_id) + " within " + seconds(plan_.foreign_timeout_s) +
             " (foreign_timeout_s): start the participant that publishes it, on the same domain and network");
        return stop_all();
      }
      return out;
    }
    case Phase::kDraining:
      if (!any_alive() || now_s >= drain_give_up_s_) return stop_all();
      return out;
    case Phase::kRunning:
      break;
  }
  ready_from_beats(out, now_s);
  if (!failure_.empty()) {
    for (auto& a : stop_all()) out.push_back(std::move(a));
    return out;
  }
  start_ready(out, now_s);
  kill_silent(out, now_s);
  if (has_plant()) {
    if (plants_done(out, now_s)) finish(now_s);
  } else if (std::all_of(tracked_.begin(), tracked_.end(),
                         [](const Tracked& t) { return t.status.life == Life::kFinished; })) {
    finish(now_s);
  }
  return out;
}

}  // namespace tf::launch
