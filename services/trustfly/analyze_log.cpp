#include "analyze_log.hpp"

#include <cstring>
#include <stdexcept>

#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/mcap/reader.hpp"

namespace tf::cli {
namespace {

Eigen::Vector3d vec3(const double (&v)[3]) { return Eigen::Vector3d(v[0], v[1], v[2]); }

esn::StateSample state_sample(const trustfly_VehicleState& m) {
  esn::StateSample s;
  s.step = m.step;
  s.position_ned_m = vec3(m.position_ned_m);
  s.velocity_ned_mps = vec3(m.velocity_ned_mps);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) s.R_ned_from_body(r, c) = m.R_ned_from_body_rowmajor[3 * r + c];
  }
  s.angular_velocity_body_radps = vec3(m.angular_velocity_body_radps);
  return s;
}

analysis::LoggedSnapshot snapshot(const trustfly_EsnWeightSnapshot& m) {
  analysis::LoggedSnapshot s;
  s.step = m.step;
  s.sim_time_s = m.sim_time_s;
  s.version = m.version;
  s.trained_through_step = m.trained_through_step;
  s.reservoir_fingerprint = m.reservoir_fingerprint;
  s.output_count = static_cast<int>(m.output_count);
  s.feature_count = static_cast<int>(m.feature_count);
  s.weights_rowmajor.assign(m.readout_weights_rowmajor._buffer,
                            m.readout_weights_rowmajor._buffer + m.readout_weights_rowmajor._length);
  return s;
}

analysis::LoggedDisturbance disturbance(const trustfly_DisturbanceWrench& m) {
  analysis::LoggedDisturbance d;
  d.step = m.step;
  d.sim_time_s = m.sim_time_s;
  d.force_ned_N = vec3(m.force_ned_N);
  d.wind_velocity_ned_mps = vec3(m.wind_velocity_ned_mps);
  for (std::uint32_t i = 0; i < m.components._length; ++i) {
    const trustfly_WrenchComponent& c = m.components._buffer[i];
    d.components.push_back({std::string(c.source, strnlen(c.source, sizeof c.source)), vec3(c.force_ned_N)});
  }
  return d;
}

}  // namespace

DecodedLog read_flight_log(const std::filesystem::path& file, std::uint32_t vehicle_id) {
  const mcap::Reader reader(file);
  const std::string measured_topic(dds::topic_spec("state_measured").name);
  const std::string weights_topic(dds::topic_spec("esn_weights").name);
  const std::string wrench_topic(dds::topic_spec("disturbance_wrench").name);
  DecodedLog out;
  out.flight.source = file.string();
  reader.for_each_message([&](const mcap::Channel& channel, const mcap::MessageView& message) {
    const bool measured = channel.topic == measured_topic;
    const bool weights = channel.topic == weights_topic;
    const bool wrench = channel.topic == wrench_topic;
    if (!measured && !weights && !wrench) return;
    try {
      if (measured) {
        const auto m = dds::decode<trustfly_VehicleState>(message.data);
        if (m->vehicle_id != vehicle_id) return;
        out.flight.measured.push_back(state_sample(m.get()));
        out.flight.measured_time_s.push_back(m->sim_time_s);
      } else if (weights) {
        const auto m = dds::decode<trustfly_EsnWeightSnapshot>(message.data);
        if (m->vehicle_id != vehicle_id) return;
        out.flight.snapshots.push_back(snapshot(m.get()));
      } else {
        const auto m = dds::decode<trustfly_DisturbanceWrench>(message.data);
        if (m->vehicle_id != vehicle_id) return;
        out.flight.disturbances.push_back(disturbance(m.get()));
      }
    } catch (const dds::CdrError& e) {
      throw std::runtime_error(file.string() + ": " + channel.topic + " message with sequence " +
                               std::to_string(message.sequence) + " does not decode: " + e.what());
    }
  });
  out.flight.sort_and_check();
  return out;
}

}  // namespace tf::cli
