// setpoint-attacker: a hostile participant of ours, for the tests. It speaks trustfly's IDL
// on the domain it is told (loopback only, the built-in configuration) and publishes on
// trustfly/reference/setpoint:
//   - a valid stream: for each measured state, the scenario's own trajectory at that
//     state's time, stamped with its step (so a clean run flies the scenario);
//   - with --attacks all, from --start-s to --stop-s, every 0.1 s of simulation time a burst of
//     --burst samples of one attack, in turn: NaN and Inf fields, a point 10^6 m away,
//     another vehicle's id, a mode that is no reference mode and one outside the enum,
//     stale and replayed steps, speed,
//     tilt and thrust above the envelope;
//   - with --attacks stream, from --start-s to --stop-s, only NaN setpoints (no valid one).
// Stale steps are older than the scenario's reference_envelope.max_age_s.
// At the end (no state for 2 s, or --timeout-s) it prints one line per refusal reason
// it provoked, "sent <reason number> <name> <samples written>", "sent valid <n>" and
// "undeliverable <n>" (samples DDS itself refuses to hand to a reader).
#include <CLI/CLI.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "tf/bridge/reference.hpp"
#include "tf/control/reference_envelope.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/scenario/scenario_loader.hpp"

namespace {

using namespace tf;
using control::SetpointReject;
using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
double g_stale_age_s = 5.0;  // set from the scenario's envelope before the first attack

struct Attack {
  const char* name;
  SetpointReject expected;
  /// Spoils a valid setpoint of step k (period Ts) into the attack.
  void (*spoil)(trustfly_ReferenceSetpoint& m, std::uint64_t k, double Ts);
};

const Attack kAttacks[] = {
    {"nan-position", SetpointReject::kNotFinite, [](auto& m, auto, auto) { m.position_ned_m[1] = kNaN; }},
    {"inf-acceleration", SetpointReject::kNotFinite, [](auto& m, auto, auto) { m.acceleration_ned_mps2[2] = kInf; }},
    {"nan-yaw-rate", SetpointReject::kNotFinite, [](auto& m, auto, auto) { m.yaw_rate_radps = -kNaN; }},
    {"far-away", SetpointReject::kOutsideVolume, [](auto& m, auto, auto) { m.position_ned_m[0] = 1e6; }},
    {"wrong-vehicle", SetpointReject::kWrongVehicle, [](auto& m, auto, auto) { m.vehicle_id += 1; }},
    {"bad-mode", SetpointReject::kUnknownMode,
     [](auto& m, auto, auto) { m.mode = trustfly_CONTROL_MODE_OPEN_LOOP; }},  // in the enum, not a reference mode
    // Cyclone's reader drops a sample whose enum is outside the type while deserialising
    // it: it never reaches the controller (expected kNone: counted as "undeliverable").
    {"enum-out-of-range", SetpointReject::kNone,
     [](auto& m, auto, auto) {
       const std::int32_t out_of_range = 99;  // no ControlMode has it
       std::memcpy(&m.mode, &out_of_range, sizeof m.mode);
     }},
    {"stale-step", SetpointReject::kStale,
     [](auto& m, auto k, auto Ts) { m.step = k - static_cast<std::uint64_t>(g_stale_age_s / Ts); }},
    {"replayed-step", SetpointReject::kOutOfOrder, [](auto& m, auto k, auto) { m.step = k - 3; }},
    {"too-fast", SetpointReject::kSpeed, [](auto& m, auto, auto) { m.velocity_ned_mps[0] = 40.0; }},
    {"tilted", SetpointReject::kTilt,
     [](auto& m, auto, auto) {
       m.mode = trustfly_CONTROL_MODE_ATTITUDE;
       const double half = 0.5 * 2.0;  // 2 rad about x
       m.q_ned_from_desired_wxyz[0] = std::cos(half);
       m.q_ned_from_desired_wxyz[1] = std::sin(half);
       m.q_ned_from_desired_wxyz[2] = m.q_ned_from_desired_wxyz[3] = 0.0;
     }},
    {"huge-thrust", SetpointReject::kThrust,
     [](auto& m, auto, auto) {
       m.mode = trustfly_CONTROL_MODE_ATTITUDE;
       m.thrust_N = 1e5;
     }},
};

int run(std::uint32_t domain, const std::string& scenario_path, const std::string& attacks, double start_s,
        double stop_s, int burst, double timeout_s) {
  const sim::ScenarioSpec spec = scenario::load_scenario(scenario_path);
  g_stale_age_s = spec.reference_envelope.max_age_s + 1.0;
  dds::Participant participant({domain, {}});
  dds::QosOverrides newest;  // whatever deadline the plant offers
  newest.deadline = std::chrono::nanoseconds(0);
  newest.history_depth = 4;
  dds::Reader<trustfly_VehicleState> states(participant, dds::topic_spec("state_measured"), newest);
  dds::QosOverrides keep_all;  // every sample written reaches the controller's reader
  keep_all.history_depth = 0;
  dds::Writer<trustfly_ReferenceSetpoint> writer(participant, dds::topic_spec("reference_setpoint"), keep_all);

  std::array<std::uint64_t, control::kSetpointRejectCount> sent{};
  std::uint64_t valid = 0, undeliverable = 0;
  auto write = [&](const trustfly_ReferenceSetpoint& m) { return dds_write(writer.handle(), &m) == DDS_RETCODE_OK; };
  const auto started = Clock::now();
  auto last_state_at = started;
  bool any_state = false;
  double next_attack_s = start_s;
  std::size_t next = 0;
  while (true) {
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - started).count() > timeout_s) break;
    if (any_state && now - last_state_at > std::chrono::seconds(2)) break;  // the plant ended
    states.wait(std::chrono::milliseconds(50));
    states.take_each([&](const trustfly_VehicleState& s, const dds_sample_info_t&) {
      any_state = true;
      last_state_at = Clock::now();
      const bridge::Stamp stamp{s.vehicle_id, s.step, s.sim_time_s, 0};
      const trustfly_ReferenceSetpoint good = bridge::to_message(stamp, spec.trajectory->sample(s.sim_time_s));
      const bool attacking = attacks != "none" && s.sim_time_s >= start_s && s.sim_time_s < stop_s;
      if (attacks == "stream" && attacking) {
        trustfly_ReferenceSetpoint bad = good;
        bad.position_ned_m[2] = kNaN;
        if (write(bad)) ++sent[static_cast<std::size_t>(SetpointReject::kNotFinite)];
        return;
      }
      if (write(good)) ++valid;
      if (attacks == "all" && attacking && s.sim_time_s >= next_attack_s) {
        const Attack& a = kAttacks[next++ % std::size(kAttacks)];
        for (int i = 0; i < burst; ++i) {
          trustfly_ReferenceSetpoint bad = good;
          a.spoil(bad, s.step, spec.control_period_s);
          if (!write(bad)) continue;
          if (a.expected == SetpointReject::kNone) {
            ++undeliverable;
          } else {
            ++sent[static_cast<std::size_t>(a.expected)];
          }
        }
        next_attack_s += 0.1;
      }
    });
  }
  dds_wait_for_acks(writer.handle(), DDS_SECS(2));
  for (std::size_t r = 1; r < sent.size(); ++r)
    if (sent[r] > 0)
      std::printf("sent %zu %s %llu\n", r, control::to_string(static_cast<SetpointReject>(r)),
                  static_cast<unsigned long long>(sent[r]));
  std::printf("sent valid %llu\n", static_cast<unsigned long long>(valid));
  std::printf("undeliverable %llu\n", static_cast<unsigned long long>(undeliverable));
  std::fflush(stdout);
  return any_state ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"setpoint-attacker: a hostile publisher of trustfly/reference/setpoint (tests only)"};
  std::uint32_t domain = 0;
  std::string scenario, attacks = "all";
  double start_s = 1.0, stop_s = 1e9, timeout_s = 60.0;
  int burst = 10;
  app.add_option("--domain", domain)->required();
  app.add_option("--scenario", scenario, "its trajectory is the valid stream")->required();
  app.add_option("--attacks", attacks)->check(CLI::IsMember({"none", "all", "stream"}));
  app.add_option("--start-s", start_s, "simulation time of the first attack");
  app.add_option("--stop-s", stop_s, "simulation time after which only valid setpoints are sent");
  app.add_option("--burst", burst, "samples per attack")->check(CLI::Range(1, 64));
  app.add_option("--timeout-s", timeout_s);
  CLI11_PARSE(app, argc, argv);
  try {
    return run(domain, scenario, attacks, start_s, stop_s, burst, timeout_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "setpoint-attacker: %s\n", e.what());
    return 1;
  }
}
