#include "tf/service/run_log_reader.hpp"

#include <stdexcept>

#include "tf/bridge/reference.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/mcap/reader.hpp"

namespace tf::service {
namespace {

Eigen::Vector3d vec3(const double (&v)[3]) { return {v[0], v[1], v[2]}; }

/// What arrived for one step, before the rows are assembled.
struct StepSamples {
  std::optional<trustfly_VehicleState> truth;
  std::optional<trustfly_VehicleState> measured;
  std::optional<trajectory::ReferencePoint> reference;
  std::optional<bridge::ActuatorCommand> command;
  std::optional<bridge::DisturbanceWrench> wrench;
  std::optional<trustfly_ControllerStatus> status;
  std::optional<trustfly_ResidualEstimate> residual;
};

}  // namespace

std::optional<RunDescription> run_description_of(const mcap::Reader& reader, const std::string& file) {
  for (const auto& record : reader.metadata())
    if (record.name == kRunMetadataName) return run_description(record.metadata, file);
  return std::nullopt;
}

std::optional<RunDescription> read_run_description(const std::string& file) {
  return run_description_of(mcap::Reader(file), file);
}

LoggedRun read_run_log(const std::string& file) {
  LoggedRun out;
  out.file = file;
  mcap::Reader reader(file);
  out.run = run_description_of(reader, file);

  std::map<std::uint64_t, StepSamples> steps;
  std::optional<std::uint32_t> vehicle;
  std::string command_controller;
  reader.for_each_message([&](const mcap::Channel& channel, const mcap::MessageView& m) {
    ++out.topic_counts[channel.topic];
    const std::string& topic = channel.topic;
    // Each decode validates the bytes against the type; a damaged sample names its place.
    auto decode = [&](auto tag) {
      using T = decltype(tag);
      try {
        return dds::decode<T>(m.data);
      } catch (const dds::CdrError& e) {
        throw std::runtime_error(file + ": " + topic + " message " + std::to_string(m.sequence) + ": " + e.what());
      }
    };
    auto mine = [&](std::uint32_t id) {
      if (!vehicle) vehicle = id;
      if (id == *vehicle) return true;
      ++out.other_vehicle_samples;
      return false;
    };
    if (topic == "trustfly/state/true" || topic == "trustfly/state/measured") {
      auto s = decode(trustfly_VehicleState{});
      if (!mine(s->vehicle_id)) return;
      (topic == "trustfly/state/true" ? steps[s->step].truth : steps[s->step].measured) = s.get();
    } else if (topic == "trustfly/reference/setpoint") {
      auto s = decode(trustfly_ReferenceSetpoint{});
      if (!mine(s->vehicle_id)) return;
      steps[s->step].reference = bridge::reference_point(s.get());
    } else if (topic == "trustfly/actuator/command") {
      auto s = decode(trustfly_ActuatorCommand{});
      if (!mine(s->vehicle_id)) return;
      steps[s->step].command = bridge::actuator_command(s.get());
      command_controller = s->controller_id;
    } else if (topic == "trustfly/disturbance/wrench") {
      auto s = decode(trustfly_DisturbanceWrench{});
      if (!mine(s->vehicle_id)) return;
      steps[s->step].wrench = bridge::disturbance_wrench(s.get());
    } else if (topic == "trustfly/controller/status") {
      auto s = decode(trustfly_ControllerStatus{});
      if (!mine(s->vehicle_id)) return;
      steps[s->step].status = s.get();
    } else if (topic == "trustfly/learner/residual") {
      auto s = decode(trustfly_ResidualEstimate{});
      if (!mine(s->vehicle_id)) return;
      steps[s->step].residual = s.get();
    } else if (topic == "trustfly/learner/esn_weights") {
      auto s = decode(trustfly_EsnWeightSnapshot{});
      if (mine(s->vehicle_id)) ++out.esn_snapshots;
    }
  });
  out.vehicle_id = vehicle.value_or(0);
  out.controller = out.run ? out.run->controller : command_controller;

  std::uint64_t last_step = 0;
  for (const auto& [step, samples] : steps)
    if (samples.truth) last_step = step;
  for (const auto& [step, s] : steps) {
    if (!s.truth) continue;
    sim::StepRecord row;
    row.step = step;
    row.time_s = s.truth->sim_time_s;
    row.truth = bridge::rigid_body_state(*s.truth);
    const auto extras = bridge::vehicle_state_extras(*s.truth);
    row.rotor_speed_radps = extras.rotor_speed_radps;
    row.true_mass_kg = extras.mass_kg;
    if (s.measured) {
      row.measured = bridge::rigid_body_state(*s.measured);
      out.has_measured = true;
    }
    if (s.reference) {
      row.reference_position_ned_m = s.reference->position_ned_m;
      row.reference_yaw_rad = s.reference->yaw_rad;
      out.reference = ReferenceSource::kSetpointTopic;
    } else if (s.status && s.measured && out.reference != ReferenceSource::kSetpointTopic) {
      row.reference_position_ned_m = row.measured.position_ned_m - vec3(s.status->position_error_ned_m);
      out.reference = ReferenceSource::kControllerStatus;
    }
    if (s.command && step != last_step) {
      row.command = *s.command;
      out.has_command = true;
    }
    Eigen::Matrix3d inertia_estimate = Eigen::Matrix3d::Zero();
    std::vector<bridge::WrenchComponent> components;
    if (s.wrench) {
      if (step != last_step) row.disturbance = s.wrench->total;
      components = s.wrench->components;
      out.has_disturbance = true;
    }
    if (s.status) {
      row.mass_estimate_kg = s.status->mass_estimate_kg;
      const auto& J = s.status->inertia_estimate_kgm2_rowmajor;
      row.inertia_estimate_diag_kgm2 = {J[0], J[4], J[8]};
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) inertia_estimate(r, c) = J[3 * r + c];
      row.attitude_error_angle_rad = vec3(s.status->attitude_error_rad).norm();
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
    if (s.status) row.esn_version = s.status->snapshot_version_applied;
    out.rows.push_back(std::move(row));
    out.components.push_back(std::move(components));
    out.inertia_estimate_kgm2.push_back(inertia_estimate);
  }
  if (out.rows.empty()) throw std::runtime_error(file + ": no samples on trustfly/state/true: not a run log");
  out.missing_steps = out.rows.back().step - out.rows.front().step + 1 - out.rows.size();
  return out;
}

}  // namespace tf::service
