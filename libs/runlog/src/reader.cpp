#include "tf/runlog/reader.hpp"

#include <functional>
#include <set>
#include <stdexcept>

#include "tf/bridge/messages.hpp"
#include "tf/bridge/reference.hpp"
#include "tf/bridge/snapshot.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/mcap/reader.hpp"

namespace tf::runlog {
namespace {

Eigen::Vector3d vec3(const double (&v)[3]) { return {v[0], v[1], v[2]}; }

/// What arrived for one step, before the rows are assembled.
struct StepSamples {
  std::optional<trustfly_VehicleState> truth;
  std::optional<trustfly_VehicleState> measured;
  std::optional<trajectory::ReferencePoint> reference;
  std::optional<sim::ActuatorCommand> command;
  std::optional<sim::DisturbanceWrench> wrench;
  std::optional<trustfly_ControllerStatus> status;
  std::optional<trustfly_ResidualEstimate> residual;
};

analysis::LoggedSnapshot logged_snapshot(const trustfly_EsnWeightSnapshot& m) {
  const esn::SnapshotView view = bridge::snapshot_view(m);
  analysis::LoggedSnapshot s;
  s.step = m.step;
  s.sim_time_s = m.sim_time_s;
  s.version = view.version;
  s.trained_through_step = view.trained_through_step;
  s.reservoir_fingerprint = view.reservoir_fingerprint;
  s.output_count = static_cast<int>(view.output_count);
  s.feature_count = static_cast<int>(view.feature_count);
  s.weights_rowmajor.assign(view.weights_rowmajor.begin(), view.weights_rowmajor.end());
  return s;
}

std::optional<RunDescription> run_description_of(const mcap::Reader& reader, const std::string& file) {
  for (const auto& record : reader.metadata())
    if (record.name == kRunMetadataName) return run_description(record.metadata, file);
  return std::nullopt;
}

/// The rows of `steps` (keyed by step), following the truth or, without it, the
/// measured state.
void assemble_rows(const std::map<std::uint64_t, StepSamples>& steps, LoggedRun& out) {
  for (const auto& [step, s] : steps)
    if (s.truth) out.has_truth = true;
  auto row_state = [&](const StepSamples& s) { return out.has_truth ? s.truth : s.measured; };
  std::uint64_t last_step = 0;
  for (const auto& [step, s] : steps)
    if (row_state(s)) last_step = step;
  for (const auto& [step, s] : steps) {
    const std::optional<trustfly_VehicleState> state = row_state(s);
    if (!state) continue;
    sim::StepRecord row;
    LoggedStep logged;
    row.step = step;
    row.time_s = state->sim_time_s;
    if (s.truth) {
      row.truth = bridge::rigid_body_state(*s.truth);
      const auto extras = bridge::vehicle_state_extras(*s.truth);
      row.rotor_speed_radps = extras.rotor_speed_radps;
      row.true_mass_kg = extras.mass_kg;
    }
    if (s.measured) {
      row.measured = bridge::rigid_body_state(*s.measured);
      logged.measured = out.has_measured = true;
    }
    if (s.reference) {
      row.reference_position_ned_m = s.reference->position_ned_m;
      row.reference_yaw_rad = s.reference->yaw_rad;
      out.reference = ReferenceSource::kSetpointTopic;
    } else if (s.status && s.measured && out.reference != ReferenceSource::kSetpointTopic) {
      row.reference_position_ned_m = row.measured.position_ned_m - vec3(s.status->position_error_ned_m);
      out.reference = ReferenceSource::kControllerStatus;
    }
    logged.command = s.command;
    if (s.command && step != last_step) {
      row.command = *s.command;
      out.has_command = true;
    }
    logged.wrench = s.wrench;
    if (s.wrench) {
      if (step != last_step) row.disturbance = s.wrench->total;
      out.has_disturbance = true;
    }
    if (s.status) {
      row.mass_estimate_kg = s.status->mass_estimate_kg;
      const auto& J = s.status->inertia_estimate_kgm2_rowmajor;
      row.inertia_estimate_diag_kgm2 = {J[0], J[4], J[8]};
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) logged.inertia_estimate_kgm2(r, c) = J[3 * r + c];
      row.attitude_error_angle_rad = vec3(s.status->attitude_error_rad).norm();
      row.esn_version = s.status->snapshot_version_applied;
      out.has_status = true;
    }
    if (s.residual) {
      row.esn_prediction_force_ned_N = vec3(s.residual->force_estimate_ned_N);
      row.esn_prediction_torque_body_Nm = vec3(s.residual->torque_estimate_body_Nm);
      out.has_residual = true;
    }
    // The label of this step (5.5) arrives with the next step's residual report.
    if (const auto next = steps.find(step + 1); next != steps.end() && next->second.residual) {
      const auto& r = *next->second.residual;
      row.esn_label_valid = r.label_valid;
      row.esn_label_force_ned_N = vec3(r.force_label_ned_N);
      row.esn_label_torque_body_Nm = vec3(r.torque_label_body_Nm);
    }
    out.rows.push_back(std::move(row));
    out.logged.push_back(std::move(logged));
  }
}

}  // namespace

std::string LoggedRun::topics_in_file() const {
  std::string listed;
  for (const auto& [topic, count] : topic_counts) listed += (listed.empty() ? "" : ", ") + topic;
  return listed.empty() ? "none" : listed;
}

std::optional<RunDescription> read_run_description(const std::string& file) {
  return run_description_of(mcap::Reader(file), file);
}

namespace {

/// What one vehicle's samples decoded into, before its rows are assembled.
struct VehicleSamples {
  std::map<std::uint64_t, StepSamples> steps;
  std::vector<analysis::LoggedSnapshot> snapshots;
  std::string command_controller;
  std::uint64_t sample_count = 0;  ///< every sample of the vehicle that was decoded
};

struct DecodedLog {
  std::optional<RunDescription> run;
  std::map<std::string, std::uint64_t> topic_counts;
  std::map<std::uint32_t, VehicleSamples> vehicles;  ///< the kept vehicles
  std::uint64_t samples_not_kept = 0;
  std::set<std::uint32_t> with_states;  ///< every vehicle with a state sample, kept or not
};

/// One pass over the file. `keep(id)` says whether vehicle id's samples are decoded into
/// rows (a skipped vehicle's samples are only counted).
DecodedLog decode_log(const std::string& file, const std::function<bool(std::uint32_t)>& keep) {
  DecodedLog out;
  const mcap::Reader reader(file);
  out.run = run_description_of(reader, file);
  reader.for_each_message([&](const mcap::Channel& channel, const mcap::MessageView& m) {
    ++out.topic_counts[channel.topic];
    const std::string& topic = channel.topic;
    // Each decode validates the bytes against the type; a damaged sample names its place.
    auto decode = [&](auto tag) {
      using T = decltype(tag);
      try {
        return dds::decode<T>(m.data);
      } catch (const dds::CdrError& e) {
        throw std::runtime_error(file + ": " + topic + " message " + std::to_string(m.sequence) + " (log time " +
                                 std::to_string(m.log_time_ns) + " ns): " + e.what());
      }
    };
    auto mine = [&](std::uint32_t id) -> VehicleSamples* {
      if (keep(id)) {
        VehicleSamples& v = out.vehicles[id];
        ++v.sample_count;
        return &v;
      }
      ++out.samples_not_kept;
      return nullptr;
    };
    // A field the conversion refuses (an enum outside the IDL's) names its place too.
    auto convert = [&](auto&& f) {
      try {
        return f();
      } catch (const std::invalid_argument& e) {
        throw std::runtime_error(file + ": " + topic + " message " + std::to_string(m.sequence) + ": " + e.what());
      }
    };
    if (topic == "trustfly/state/true" || topic == "trustfly/state/measured") {
      auto s = decode(trustfly_VehicleState{});
      out.with_states.insert(s->vehicle_id);
      VehicleSamples* v = mine(s->vehicle_id);
      if (v == nullptr) return;
      (topic == "trustfly/state/true" ? v->steps[s->step].truth : v->steps[s->step].measured) = s.get();
    } else if (topic == "trustfly/reference/setpoint") {
      auto s = decode(trustfly_ReferenceSetpoint{});
      if (VehicleSamples* v = mine(s->vehicle_id))
        v->steps[s->step].reference = convert([&] { return bridge::reference_point(s.get()); });
    } else if (topic == "trustfly/actuator/command") {
      auto s = decode(trustfly_ActuatorCommand{});
      if (VehicleSamples* v = mine(s->vehicle_id)) {
        v->steps[s->step].command = convert([&] { return bridge::actuator_command(s.get()); });
        v->command_controller = s->controller_id;
      }
    } else if (topic == "trustfly/disturbance/wrench") {
      auto s = decode(trustfly_DisturbanceWrench{});
      if (VehicleSamples* v = mine(s->vehicle_id))
        v->steps[s->step].wrench = convert([&] { return bridge::disturbance_wrench(s.get()); });
    } else if (topic == "trustfly/controller/status") {
      auto s = decode(trustfly_ControllerStatus{});
      if (VehicleSamples* v = mine(s->vehicle_id)) v->steps[s->step].status = s.get();
    } else if (topic == "trustfly/learner/residual") {
      auto s = decode(trustfly_ResidualEstimate{});
      if (VehicleSamples* v = mine(s->vehicle_id)) v->steps[s->step].residual = s.get();
    } else if (topic == "trustfly/learner/esn_weights") {
      auto s = decode(trustfly_EsnWeightSnapshot{});
      if (VehicleSamples* v = mine(s->vehicle_id)) v->snapshots.push_back(logged_snapshot(s.get()));
    }
  });
  return out;
}

/// Vehicle `id`'s run out of a decoded log (its samples move out of `log`).
LoggedRun vehicle_run(const std::string& file, DecodedLog& log, std::uint32_t id) {
  LoggedRun out;
  out.file = file;
  out.run = log.run;
  out.vehicle_id = id;
  out.topic_counts = log.topic_counts;
  out.vehicles_in_file.assign(log.with_states.begin(), log.with_states.end());
  VehicleSamples& mine = log.vehicles[id];
  out.snapshots = std::move(mine.snapshots);
  // The metadata names the controller of the vehicle it describes; a fleet's other
  // vehicles may fly another law (a manifest's per-vehicle `controller:`): their commands say.
  const bool described = out.run && out.run->vehicle_id == id;
  out.controller = described || mine.command_controller.empty() ? (out.run ? out.run->controller : "")
                                                                 : mine.command_controller;
  // Every sample of the file that is not this vehicle's (decoded for another run or not).
  out.other_vehicle_samples = log.samples_not_kept;
  for (const auto& [other, v] : log.vehicles)
    if (other != id) out.other_vehicle_samples += v.sample_count;
  assemble_rows(mine.steps, out);
  if (out.rows.empty())
    throw std::runtime_error(file + ": no samples of vehicle " + std::to_string(id) +
                             " on trustfly/state/true or trustfly/state/measured: not a run log (topics in the file: " +
                             out.topics_in_file() + ")");
  out.missing_steps = out.rows.back().step - out.rows.front().step + 1 - out.rows.size();
  return out;
}

}  // namespace

std::string vehicle_list(const std::vector<std::uint32_t>& ids) {
  std::string listed;
  for (const auto id : ids) listed += (listed.empty() ? "" : ", ") + std::to_string(id);
  return listed.empty() ? "none" : listed;
}

LoggedRun read_run_log(const std::string& file, std::optional<std::uint32_t> vehicle_id) {
  std::optional<std::uint32_t> vehicle = vehicle_id;
  DecodedLog log = decode_log(file, [&](std::uint32_t id) {
    if (!vehicle) vehicle = id;  // the first vehicle seen
    return id == *vehicle;
  });
  if (vehicle_id && log.with_states.count(*vehicle_id) == 0 && !log.with_states.empty())
    throw std::runtime_error(file + ": no vehicle " + std::to_string(*vehicle_id) +
                             " in the log (vehicles in the file: " +
                             vehicle_list({log.with_states.begin(), log.with_states.end()}) + ")");
  return vehicle_run(file, log, vehicle.value_or(0));
}

std::vector<LoggedRun> read_fleet_log(const std::string& file) {
  DecodedLog log = decode_log(file, [](std::uint32_t) { return true; });
  if (log.with_states.empty()) {
    LoggedRun named;
    named.topic_counts = log.topic_counts;
    throw std::runtime_error(file + ": no samples on trustfly/state/true or trustfly/state/measured: not a run log "
                                    "(topics in the file: " +
                             named.topics_in_file() + ")");
  }
  std::vector<LoggedRun> runs;
  for (const auto id : log.with_states) runs.push_back(vehicle_run(file, log, id));
  return runs;
}

}  // namespace tf::runlog
