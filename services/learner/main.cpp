// trustfly-learner: Algorithm 2 (thesis Ch. 5) off the control path. Per measured state
// k it labels step k-1 (5.5) with the wrench the controller applied over [k-1, k] (the
// mixer's thrust and torques of the commanded rotor speeds, sim::applied_wrench, exactly
// what the in-process learner is given), slides the window, retrains the readout (5.3)
// and publishes
//   trustfly/learner/esn_weights  the snapshot, after every retrain (trained through k-1)
//                                 unless the next state is already waiting (see below)
//   trustfly/learner/residual     its prediction y[k] and the label of k-1, every state;
//                                 snapshot_version names the newest published readout,
//                                 so a synchronous controller knows what to wait for
// A learner that is behind (asynchronous controller, or catching up on the late-joiner
// history) does not publish a readout that the next state's retrain supersedes at once:
// an asynchronous controller only ever adopts the newest one, and each snapshot costs a
// 5 kB sample on the wire and a check on the controller's core. When it has caught up,
// the newest readout goes out. A synchronous controller never lets the plant run ahead
// of the learner (state k+1 needs command k, which waits for this snapshot), so there
// every readout is published, in order, as before.
// The reservoir is the controller's (same configuration, seed learner_seed(run seed)),
// so the fingerprints agree. Every received state and command is checked before it is
// learned from (bridge::ReceivedInputs: vehicle, finite, plausible, step and time); refused
// ones are counted per reason, logged at powers of two and reported in the heartbeat's
// detail and the last log line. Ends after the scenario's last state, or on SIGTERM.
//
// --vehicles 1,2,3: one process serves several vehicles of a fleet (docs/fleets.md). Each
// keeps its own learner (VehicleLearner: scenario, seed, reservoir, window, readout,
// readers, writers, checks, counters) and its own heartbeat ("learner" of that vehicle,
// which its controller adopts); they share the participant and the thread that steps
// them. The participant is not scoped: each vehicle's readers carry the vehicle filter
// themselves (the one a scoped participant sets, tf/dds/vehicle_scope.hpp), so no sample
// is compared by id in the loop. The process ends once every vehicle's scenario has.
#include <algorithm>
#include <map>
#include <vector>

#include <spdlog/spdlog.h>

#include "tf/core/logging.hpp"
#include "tf/service/node.hpp"
#include "vehicle_learner.hpp"

namespace {

using namespace tf;

struct SharedOptions {
  std::vector<std::uint32_t> vehicles;           ///< --vehicles; empty: the scenario's one
  std::map<std::uint32_t, std::uint64_t> seeds;  ///< --vehicle-seed ID=SEED
};

constexpr const char* kVehicleIdToken = "{id}";

// The options of one served vehicle: its scenario file (the pattern with {id} replaced)
// and its seed (--vehicle-seed, else --seed, else its scenario's).
service::CommonOptions vehicle_options(const service::CommonOptions& common, const SharedOptions& shared,
                                       std::uint32_t id) {
  service::CommonOptions o = common;
  const auto at = o.scenario_path.find(kVehicleIdToken);
  o.scenario_path.replace(at, std::string(kVehicleIdToken).size(), std::to_string(id));
  if (const auto it = shared.seeds.find(id); it != shared.seeds.end()) o.seed = it->second;
  return o;
}

std::string served_list(const std::vector<std::uint32_t>& ids) {
  std::string out;
  for (const auto id : ids) out += (out.empty() ? "" : ",") + std::to_string(id);
  return out;
}

// What the served vehicles must share (one participant, one schedule): the checks name the
// file and the field.
void check_same_run(const sim::ScenarioSpec& first, const std::string& first_path, const sim::ScenarioSpec& other,
                    const std::string& other_path) {
  auto differ = [&](const std::string& what) {
    throw std::invalid_argument("--vehicles: " + other_path + " and " + first_path + " differ in " + what +
                                "; the vehicles of one learner fly one schedule");
  };
  if (other.control_period_s != first.control_period_s)
    differ("control_period_s (" + std::to_string(other.control_period_s) + " vs " +
           std::to_string(first.control_period_s) + " s)");
  if (other.step_count() != first.step_count())
    differ("their step count (" + std::to_string(other.step_count()) + " vs " + std::to_string(first.step_count()) +
           ")");
  if (other.peer_timeout_s != first.peer_timeout_s) differ("lockstep.peer_timeout_s");
  if (other.state_source != first.state_source) differ("state_source");
}

int run(const service::CommonOptions& common, const SharedOptions& shared, std::uint64_t snapshot_interval,
        bool answer_in_listener) {
  const bool serves_several = !shared.vehicles.empty();
  if (serves_several && common.scenario_path.find(kVehicleIdToken) == std::string::npos)
    throw std::invalid_argument("--scenario: with --vehicles, give each vehicle's scenario file as a pattern with " +
                                std::string(kVehicleIdToken) + " (e.g. run/vehicle-{id}.yaml), got '" +
                                common.scenario_path + "'");
  for (const auto& [id, seed] : shared.seeds)
    if (std::find(shared.vehicles.begin(), shared.vehicles.end(), id) == shared.vehicles.end())
      throw std::invalid_argument("--vehicle-seed " + std::to_string(id) + "=" + std::to_string(seed) + ": vehicle " +
                                  std::to_string(id) + " is not in --vehicles " + served_list(shared.vehicles));
  // The node (participant, schedule, first heartbeat) runs on the first vehicle's scenario.
  const service::CommonOptions first =
      serves_several ? vehicle_options(common, shared, shared.vehicles.front()) : common;
  service::Node node(first, "learner", answer_in_listener, {}, !serves_several);
  const std::string mode_detail =
      serves_several ? common.mode + "; serves vehicles " + served_list(shared.vehicles) : common.mode;

  std::vector<std::unique_ptr<service::Heartbeat>> heartbeats;  // vehicles after the first
  std::vector<std::unique_ptr<learner::VehicleLearner>> vehicles;
  const std::vector<std::uint32_t> ids = serves_several ? shared.vehicles : std::vector{node.spec().vehicle_id};
  for (std::size_t i = 0; i < ids.size(); ++i) {
    learner::VehicleLearner::Setup setup;
    if (i == 0) {
      setup.spec = node.spec();
      setup.seed = node.seed();
      setup.heartbeat = &node.heartbeat();
    } else {
      const service::CommonOptions o = vehicle_options(common, shared, ids[i]);
      setup.spec = service::load_scenario_for(o);
      setup.seed = service::run_seed(o, setup.spec);
      check_same_run(node.spec(), first.scenario_path, setup.spec, o.scenario_path);
      heartbeats.push_back(std::make_unique<service::Heartbeat>(node.participant(), "learner", ids[i]));
      setup.heartbeat = heartbeats.back().get();
    }
    if (setup.spec.vehicle_id != ids[i])
      throw std::invalid_argument("--vehicles: " + vehicle_options(common, shared, ids[i]).scenario_path +
                                  " is the scenario of vehicle " + std::to_string(setup.spec.vehicle_id) +
                                  ", expected vehicle " + std::to_string(ids[i]));
    setup.mode_detail = mode_detail;
    if (serves_several)
      setup.finished_note = "; vehicle " + std::to_string(ids[i]) + " of " + served_list(shared.vehicles);
    setup.own_filters = serves_several;
    setup.snapshot_interval = snapshot_interval;
    vehicles.push_back(std::make_unique<learner::VehicleLearner>(node, std::move(setup)));
    vehicles.back()->log_start(common.mode, common.domain_id);
  }
  const auto plants = static_cast<std::uint32_t>(vehicles.size());
  for (auto& v : vehicles) v->endpoints().wait_for_peers(node.peer_timeout(), plants);
  for (auto& v : vehicles)
    v->heartbeat().set_state(trustfly_SERVICE_STATE_READY, serves_several
                                                               ? mode_detail + "; listening"
                                                               : "listening to the plant and the controller");

  service::Node::Steps role;
  // The vehicles one after the other: each answers what it has (a shared learner
  // serialises its vehicles on this one thread; that is its cost).
  role.step = [&](bool) {
    for (auto& v : vehicles) v->step();
  };
  role.done = [&] {
    return std::all_of(vehicles.begin(), vehicles.end(), [](const auto& v) { return v->finished(); });
  };
  role.watch = [&](bool) {
    for (auto& v : vehicles) v->watch();
    return true;
  };
  // In synchronous mode the learner is on the critical path (plant -> learner ->
  // controller -> plant): a wake-up lost to a race costs at most 20 ms.
  role.wake_interval = std::chrono::milliseconds(20);
  role.stop_quietly = true;
  for (auto& v : vehicles) {
    node.wake_on(v->endpoints().states);
    node.wake_on(v->endpoints().commands);
  }
  node.run_steps(std::move(role));
  if (node.stopped()) spdlog::info("stopped by signal");

  for (auto& v : vehicles) v->drain_writers();
  for (auto& v : vehicles) v->finish(node.stopped(), node.writes_deferred());
  return 0;
}

// "ID=SEED" of --vehicle-seed.
std::pair<std::uint32_t, std::uint64_t> parse_vehicle_seed(const std::string& text) {
  const auto eq = text.find('=');
  std::size_t used_id = 0, used_seed = 0;
  try {
    if (eq == std::string::npos) throw std::invalid_argument("no '='");
    const unsigned long id = std::stoul(text.substr(0, eq), &used_id);
    const unsigned long long seed = std::stoull(text.substr(eq + 1), &used_seed);
    if (used_id != eq || used_seed != text.size() - eq - 1 || id > 0xffffffffUL) throw std::invalid_argument("");
    return {static_cast<std::uint32_t>(id), seed};
  } catch (const std::exception&) {
    throw CLI::ValidationError("--vehicle-seed", "expected ID=SEED (e.g. 2=7), got '" + text + "'");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"trustfly-learner: online ESN residual learner (thesis Ch. 5)", "trustfly-learner"};
  tf::service::CommonOptions common;
  tf::service::add_common_options(app, common, "learner");
  std::uint64_t snapshot_interval = 1;
  app.add_option("--snapshot-interval", snapshot_interval,
                 "publish a readout only when it is this many retrains newer than the last one published "
                 "(1: every retrain; a synchronous controller needs 1, an asynchronous one adopts the newest)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1000}))
      ->capture_default_str();
  bool answer_in_listener = true;
  app.add_option("--answer-in-listener", answer_in_listener,
                 "lockstep: learn and publish on Cyclone's receive thread (one wake-up less per state); "
                 "false: on the main thread")
      ->capture_default_str();
  SharedOptions shared;
  app.add_option("--vehicles", shared.vehicles,
                 "serve these vehicles of a fleet in this one process (comma-separated ids), each with its own "
                 "learner; --scenario is then a pattern with {id} (run/vehicle-{id}.yaml)")
      ->delimiter(',')
      ->check(CLI::Range(std::uint32_t{0}, std::uint32_t{4294967295u}));
  std::vector<std::string> vehicle_seeds;
  app.add_option(
      "--vehicle-seed", vehicle_seeds,
      "with --vehicles: ID=SEED, that vehicle's run seed (repeatable; others: --seed, else their scenario's)");
  CLI11_PARSE(app, argc, argv);
  try {
    for (const auto& text : vehicle_seeds) {
      const auto [id, seed] = parse_vehicle_seed(text);
      if (!shared.seeds.emplace(id, seed).second)
        throw CLI::ValidationError("--vehicle-seed", "vehicle " + std::to_string(id) + " given twice");
    }
    if (!vehicle_seeds.empty() && shared.vehicles.empty())
      throw CLI::ValidationError("--vehicle-seed", "only with --vehicles");
    for (std::size_t i = 0; i < shared.vehicles.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (shared.vehicles[i] == shared.vehicles[j])
          throw CLI::ValidationError("--vehicles", "vehicle " + std::to_string(shared.vehicles[i]) + " listed twice");
  } catch (const CLI::Error& e) {
    return app.exit(e);
  }
  tf::core::init_logging("learner", common.log_level);
  tf::service::install_stop_handlers();
  return tf::service::run_service("learner",
                                  [&] { return run(common, shared, snapshot_interval, answer_in_listener); });
}
