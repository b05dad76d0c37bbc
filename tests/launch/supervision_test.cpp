// The launcher's state machine (tf/launch/supervision.hpp) driven by event sequences, no
// process and no clock: what `trustfly up` decides when a service crashes, freezes, never
// becomes ready, when a foreign role never appears, when the run ends (one plant or a
// fleet's) and on a stop signal.
#include <gtest/gtest.h>

#include <algorithm>

#include "tf/launch/supervision.hpp"

using tf::launch::Action;
using tf::launch::Actions;
using tf::launch::BeatState;
using tf::launch::Life;
using tf::launch::Outcome;
using tf::launch::Supervision;

namespace {

tf::deploy::ServiceSpec service(const std::string& name, const std::string& executable,
                                std::vector<std::string> after = {}) {
  tf::deploy::ServiceSpec s;
  s.name = name;
  s.executable = executable;
  s.after = std::move(after);
  return s;
}

// The default set's shape: the plant after the disturbance and the controller.
tf::deploy::Manifest default_set() {
  tf::deploy::Manifest m;
  m.domain_id = 7;
  m.services = {service("controller", "trustfly-controller"), service("disturbance", "trustfly-disturbance"),
                service("plant", "trustfly-plant", {"disturbance", "controller"})};
  return m;
}

std::size_t index(const Supervision& s, const std::string& name) {
  const auto& v = s.plan().services;
  return static_cast<std::size_t>(
      std::find_if(v.begin(), v.end(), [&](const auto& x) { return x.name == name; }) - v.begin());
}

std::vector<std::size_t> starts(const Actions& actions) {
  std::vector<std::size_t> out;
  for (const auto& a : actions)
    if (a.kind == Action::Kind::kStart) out.push_back(a.service);
  return out;
}

bool has(const Actions& actions, Action::Kind kind) {
  return std::any_of(actions.begin(), actions.end(), [&](const Action& a) { return a.kind == kind; });
}

bool logged(const Actions& actions, const std::string& part) {
  return std::any_of(actions.begin(), actions.end(),
                     [&](const Action& a) { return a.kind == Action::Kind::kLog && a.text.find(part) != std::string::npos; });
}

// Carries out every kStart as the launcher would, with pids 100, 101, ...: the services
// named in `actions` are running afterwards.
struct Driver {
  Supervision machine;
  int next_pid = 100;
  double now_s = 0.0;

  explicit Driver(const tf::deploy::Manifest& m) : machine(tf::launch::make_plan(m)) {}

  Actions carry_out(Actions actions) {
    Actions all = actions;
    for (const auto& a : actions) {
      if (a.kind != Action::Kind::kStart) continue;
      for (auto& b : machine.started(a.service, next_pid++, now_s)) all.push_back(b);
    }
    return all;
  }
  Actions tick(double dt_s = 0.01) {
    now_s += dt_s;
    return carry_out(machine.tick(now_s));
  }
  int pid(const std::string& name) const { return machine.status(index(machine, name)).pids.back(); }
  void beat(const std::string& name, BeatState state, const std::string& detail = "") {
    machine.heartbeat(index(machine, name), pid(name), state, detail, now_s);
  }
  Actions exit(const std::string& name, bool success, const std::string& how) {
    return carry_out(machine.exited(index(machine, name), {pid(name), success, how}, now_s));
  }
  Life life(const std::string& name) const { return machine.status(index(machine, name)).life; }
  // Brings every service of the default set to running, the plant RUNNING.
  void run_up() {
    carry_out(machine.begin(now_s));
    tick();
    beat("controller", BeatState::kReady);
    beat("disturbance", BeatState::kReady);
    tick();
    tick();
    beat("plant", BeatState::kRunning);
    tick();
  }
};

}  // namespace

TEST(Supervision, StartsEachServiceOnlyOnceTheOnesItComesAfterAreReady) {
  Driver d(default_set());
  const Actions first = d.carry_out(d.machine.begin(0.0));
  // Both of the plant's dependencies at once, in manifest order; the plant waits.
  EXPECT_EQ(starts(first), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(d.life("plant"), Life::kWaiting);
  d.beat("controller", BeatState::kReady);
  EXPECT_TRUE(starts(d.tick()).empty()) << "the disturbance is not ready yet";
  d.beat("disturbance", BeatState::kStarting);
  EXPECT_TRUE(starts(d.tick()).empty()) << "STARTING is not ready";
  d.beat("disturbance", BeatState::kReady, "waiting for peers");
  const Actions ready = d.tick();
  EXPECT_TRUE(logged(ready, "disturbance is ready (heartbeat READY after ")) ;
  EXPECT_TRUE(logged(ready, ": waiting for peers)"));
  // On the tick its last gate opened.
  EXPECT_EQ(starts(ready), (std::vector<std::size_t>{index(d.machine, "plant")}));
  EXPECT_EQ(d.life("plant"), Life::kStarting);
  EXPECT_TRUE(starts(d.tick()).empty()) << "asked once";
}

TEST(Supervision, HeartbeatOfAnEarlierProcessDoesNotMakeItReady) {
  Driver d(default_set());
  d.carry_out(d.machine.begin(0.0));
  d.machine.heartbeat(index(d.machine, "controller"), 99, BeatState::kReady, "", d.now_s);
  d.tick();
  EXPECT_EQ(d.life("controller"), Life::kStarting);
}

TEST(Supervision, CrashOfARequiredServiceFailsTheRunNamingIt) {
  Driver d(default_set());
  d.run_up();
  ASSERT_EQ(d.life("plant"), Life::kRunning);
  const int pid = d.pid("controller");
  const Actions a = d.exit("controller", false, "was killed by signal 11 (SIGSEGV)");
  EXPECT_TRUE(has(a, Action::Kind::kStopAll));
  EXPECT_TRUE(d.machine.over());
  EXPECT_EQ(d.machine.outcome(), Outcome::kFailed);
  EXPECT_EQ(d.machine.failure(), "service 'controller' (trustfly-controller, pid " + std::to_string(pid) +
                                     ") was killed by signal 11 (SIGSEGV)");
  EXPECT_EQ(d.life("controller"), Life::kFailed);
}

TEST(Supervision, CrashBeforeReadySaysSo) {
  Driver d(default_set());
  d.carry_out(d.machine.begin(0.0));
  d.exit("controller", false, "exited with code 2");
  EXPECT_NE(d.machine.failure().find("exited with code 2 before it was ready"), std::string::npos)
      << d.machine.failure();
}

TEST(Supervision, FailedServiceWithARestartPolicyStartsAgainAfterItsBackoff) {
  auto m = default_set();
  m.services[1].restart = {tf::deploy::RestartPolicy::kOnFailure, 1.0, 1};
  Driver d(m);
  d.run_up();
  const Actions a = d.exit("disturbance", false, "exited with code 1");
  EXPECT_FALSE(d.machine.over());
  EXPECT_TRUE(logged(a, "restarting it in 1.0 s (restart 1 of 1)"));
  EXPECT_EQ(d.life("disturbance"), Life::kRestartPending);
  EXPECT_TRUE(starts(d.tick(0.5)).empty());
  EXPECT_EQ(starts(d.tick(0.6)), (std::vector<std::size_t>{index(d.machine, "disturbance")}));
  EXPECT_EQ(d.machine.status(index(d.machine, "disturbance")).pids.size(), 2u);
  // No restart left: the next failure ends the run, saying how many it had.
  d.exit("disturbance", false, "exited with code 1");
  EXPECT_TRUE(d.machine.over());
  EXPECT_NE(d.machine.failure().find("after 1 restart(s)"), std::string::npos) << d.machine.failure();
}

TEST(Supervision, FrozenHeartbeatIsKilledAndItsExitFailsTheRun) {
  Driver d(default_set());
  d.run_up();
  const std::size_t plant = index(d.machine, "plant");
  // Beats keep it alive; silence for the plant's silence_timeout_s (5 s) does not.
  for (int k = 0; k < 40; ++k) {
    for (const char* name : {"controller", "disturbance", "plant"}) d.beat(name, BeatState::kRunning);
    ASSERT_FALSE(has(d.tick(0.5), Action::Kind::kKill));
  }
  Actions a;
  for (int k = 0; k < 60 && !has(a, Action::Kind::kKill); ++k) {
    d.beat("controller", BeatState::kRunning);
    d.beat("disturbance", BeatState::kRunning);
    a = d.tick(0.1);
  }
  ASSERT_TRUE(has(a, Action::Kind::kKill));
  const auto kill = std::find_if(a.begin(), a.end(), [](const Action& x) { return x.kind == Action::Kind::kKill; });
  EXPECT_EQ(kill->service, plant);
  EXPECT_TRUE(logged(a, "plant (pid " + std::to_string(d.pid("plant")) + "): no heartbeat for 5.0 s"));
  EXPECT_EQ(d.life("plant"), Life::kFrozen);
  EXPECT_FALSE(has(d.tick(), Action::Kind::kKill)) << "killed once";
  d.exit("plant", false, "was killed by signal 9 (SIGKILL)");
  EXPECT_EQ(d.machine.outcome(), Outcome::kFailed);
  EXPECT_NE(d.machine.failure().find("was killed by signal 9 (SIGKILL) by the launcher: no heartbeat for 5.0 s "
                                     "(silence_timeout_s 5.0 s): frozen"),
            std::string::npos)
      << d.machine.failure();
}

TEST(Supervision, ServiceNeverReadyTimesOutWithItsLastHeartbeat) {
  auto m = default_set();
  m.services[0].ready_timeout_s = 2.0;
  Driver d(m);
  d.carry_out(d.machine.begin(0.0));
  d.beat("controller", BeatState::kStarting, "waiting for the learner");
  for (int k = 0; k < 25 && !d.machine.over(); ++k) d.tick(0.1);
  ASSERT_TRUE(d.machine.over());
  EXPECT_NE(d.machine.failure().find("service 'controller' (pid 100) was not ready within 2.0 s (ready_timeout_s): "
                                     "its last heartbeat says STARTING ('waiting for the learner')"),
            std::string::npos)
      << d.machine.failure();
}

TEST(Supervision, ForeignRoleNeverAppearingTimesOutNamingIt) {
  auto m = default_set();
  m.foreign_roles = {"trustfly/reference/setpoint", "trustfly/learner/snapshot"};
  m.foreign_timeout_s = 3.0;
  Driver d(m);
  const Actions a = d.carry_out(d.machine.begin(0.0));
  EXPECT_TRUE(starts(a).empty()) << "nothing starts before every foreign writer is there";
  EXPECT_TRUE(logged(a, "waiting for a foreign writer of 'trustfly/learner/snapshot'"));
  d.machine.foreign_writer_seen("trustfly/reference/setpoint");
  for (int k = 0; k < 29; ++k) ASSERT_TRUE(d.tick(0.1).empty());
  const Actions end = d.tick(0.2);
  EXPECT_TRUE(has(end, Action::Kind::kStopAll));
  EXPECT_EQ(d.machine.outcome(), Outcome::kFailed);
  EXPECT_EQ(d.machine.failure(), "no writer of the foreign role 'trustfly/learner/snapshot' was discovered on DDS "
                                 "domain 7 within 3.0 s (foreign_timeout_s): start the participant that publishes it, "
                                 "on the same domain and network");
}

TEST(Supervision, ForeignRolesFoundStartTheSet) {
  auto m = default_set();
  m.foreign_roles = {"trustfly/learner/snapshot"};
  Driver d(m);
  d.carry_out(d.machine.begin(0.0));
  d.machine.foreign_writer_seen("trustfly/learner/snapshot");
  EXPECT_EQ(starts(d.tick()).size(), 2u);
}

TEST(Supervision, CleanFinishWaitsForTheOthersThenStops) {
  Driver d(default_set());
  d.run_up();
  d.beat("plant", BeatState::kFinished, "scenario finished: 500 steps");
  d.tick();
  const Actions a = d.exit("plant", true, "exited with code 0");
  EXPECT_TRUE(logged(a, "plant (pid " + std::to_string(d.pid("plant")) + ") ended the scenario"));
  EXPECT_EQ(d.machine.phase(), Supervision::Phase::kDraining);
  EXPECT_EQ(d.machine.outcome(), Outcome::kFinished);
  EXPECT_FALSE(has(d.tick(), Action::Kind::kStopAll)) << "the others get the stop timeout to end by themselves";
  d.exit("controller", true, "exited with code 0");
  d.exit("disturbance", true, "exited with code 0");
  EXPECT_TRUE(has(d.tick(), Action::Kind::kStopAll));
  EXPECT_EQ(d.machine.outcome(), Outcome::kFinished);
  EXPECT_TRUE(d.machine.failure().empty());
  EXPECT_EQ(d.machine.stop_order().front(), index(d.machine, "plant"));
}

TEST(Supervision, ServiceFailingAfterTheScenarioEndedFailsTheRun) {
  Driver d(default_set());
  d.run_up();
  d.exit("plant", true, "exited with code 0");
  d.exit("controller", false, "exited with code 1");
  EXPECT_EQ(d.machine.outcome(), Outcome::kFailed);
  EXPECT_NE(d.machine.failure().find("exited with code 1 after the plant ended the scenario"), std::string::npos);
}

TEST(Supervision, DrainingEndsAtTheStopTimeout) {
  Driver d(default_set());
  d.run_up();
  d.exit("plant", true, "exited with code 0");
  EXPECT_FALSE(has(d.tick(4.9), Action::Kind::kStopAll));
  EXPECT_TRUE(has(d.tick(0.2), Action::Kind::kStopAll));
  // What the stop brings in is recorded, not a failure: we stopped them.
  d.exit("controller", false, "was killed by signal 15 (SIGTERM)");
  EXPECT_EQ(d.machine.outcome(), Outcome::kFinished);
}

TEST(Supervision, PlantThatSaidFinishedButHangsEndsTheRunAnyway) {
  Driver d(default_set());
  d.run_up();
  d.beat("plant", BeatState::kFinished);
  d.tick();
  Actions a;
  for (int k = 0; k < 200 && d.machine.phase() == Supervision::Phase::kRunning; ++k) a = d.tick(0.1);
  EXPECT_EQ(d.machine.phase(), Supervision::Phase::kDraining);
  EXPECT_GT(d.now_s, 10.0);  // stop_timeout_s + 5 s
  EXPECT_TRUE(logged(a, "plant said FINISHED but has not exited; stopping it"));
  EXPECT_EQ(d.machine.outcome(), Outcome::kFinished);
}

TEST(Supervision, StopSignalStopsTheRun) {
  Driver d(default_set());
  d.run_up();
  const Actions a = d.machine.stop_signal(15, "TERM");
  EXPECT_TRUE(has(a, Action::Kind::kStopAll));
  EXPECT_EQ(d.machine.outcome(), Outcome::kStopped);
  EXPECT_EQ(d.machine.failure(), "stopped by SIGTERM");
  EXPECT_EQ(d.machine.stop_signo(), 15);
  EXPECT_TRUE(d.machine.stop_signal(2, "INT").empty()) << "stopping already";
  EXPECT_TRUE(d.tick().empty());
}

TEST(Supervision, StopSignalWhileDrainingKeepsTheRunFinished) {
  Driver d(default_set());
  d.run_up();
  d.exit("plant", true, "exited with code 0");
  EXPECT_TRUE(has(d.machine.stop_signal(2, "INT"), Action::Kind::kStopAll));
  EXPECT_EQ(d.machine.outcome(), Outcome::kFinished);
}

TEST(Supervision, FleetRunEndsWhenEveryVehiclesPlantHasFinished) {
  tf::deploy::Manifest m;
  for (const std::string v : {"-v1", "-v2"}) {
    m.services.push_back(service("controller" + v, "trustfly-controller"));
    m.services.push_back(service("plant" + v, "trustfly-plant", {"controller" + v}));
  }
  m.services.push_back(service("logger", "trustfly-logger"));
  Driver d(m);
  d.carry_out(d.machine.begin(0.0));
  for (const std::string v : {"-v1", "-v2"}) d.beat("controller" + v, BeatState::kReady);
  d.beat("logger", BeatState::kReady);
  d.tick();
  d.tick();
  for (const std::string v : {"-v1", "-v2"}) d.beat("plant" + v, BeatState::kRunning);
  const Actions running = d.tick();
  EXPECT_TRUE(logged(running, "plant-v1 is running: the scenario started"));
  EXPECT_TRUE(logged(running, "plant-v2 is running: the scenario started"));
  d.exit("plant-v1", true, "exited with code 0");
  EXPECT_EQ(d.machine.phase(), Supervision::Phase::kRunning) << "vehicle 2 still flies";
  d.exit("controller-v1", true, "exited with code 0");
  EXPECT_FALSE(d.machine.over());
  d.exit("plant-v2", true, "exited with code 0");
  EXPECT_EQ(d.machine.phase(), Supervision::Phase::kDraining);
  EXPECT_EQ(d.machine.outcome(), Outcome::kFinished);
}

TEST(Supervision, FleetWithOneVehicleHungAfterFinishedWaitsForTheOther) {
  tf::deploy::Manifest m;
  m.services = {service("plant-v1", "trustfly-plant"), service("plant-v2", "trustfly-plant")};
  Driver d(m);
  d.carry_out(d.machine.begin(0.0));
  d.beat("plant-v1", BeatState::kFinished);
  d.beat("plant-v2", BeatState::kRunning);
  for (int k = 0; k < 200; ++k) {
    d.beat("plant-v2", BeatState::kRunning);
    d.tick(0.1);
  }
  EXPECT_EQ(d.machine.phase(), Supervision::Phase::kRunning) << "vehicle 2 has not finished";
  d.exit("plant-v2", true, "exited with code 0");
  d.tick();
  EXPECT_EQ(d.machine.phase(), Supervision::Phase::kDraining);
}

TEST(Supervision, SetWithoutAPlantFinishesWhenEveryServiceHas) {
  tf::deploy::Manifest m;
  m.services = {service("learner", "trustfly-learner")};
  Driver d(m);
  d.carry_out(d.machine.begin(0.0));
  d.exit("learner", true, "exited with code 0");
  d.tick();
  EXPECT_EQ(d.machine.outcome(), Outcome::kFinished);
  EXPECT_TRUE(has(d.tick(), Action::Kind::kStopAll));
}

TEST(Supervision, StartThatCannotBeCarriedOutFailsTheRun) {
  Driver d(default_set());
  const Actions first = d.machine.begin(0.0);
  ASSERT_FALSE(starts(first).empty());
  const Actions a = d.machine.start_failed(first.front().service, "cannot start service 'controller': no such file");
  EXPECT_TRUE(has(a, Action::Kind::kStopAll));
  EXPECT_EQ(d.machine.failure(), "cannot start service 'controller': no such file");
}
