#pragma once
// Writes an embedded run as the logger records it (the logger's channels and schemas,
// tf::service::TopicChannels; raw CDR of trustfly/state/measured, trustfly/state/true and
// trustfly/actuator/command, one sample per step, no command after the last state), so
// the model training tests read the same bytes a logged distributed run holds. Test
// support only: `trustfly sim --out` is the product's way to log an embedded run.
#include <filesystem>
#include <string>
#include <vector>

#include "tf/bridge/messages.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/mcap/writer.hpp"
#include "tf/service/mcap_channels.hpp"
#include "tf/sim/run_record.hpp"

namespace tf::fnn::testing {

inline void write_run_mcap(const std::filesystem::path& path, const std::vector<sim::StepRecord>& rows,
                           std::uint32_t vehicle_id) {
  mcap::Writer writer(path);
  service::TopicChannels channels(writer);
  const auto measured = channels.channel(dds::topic_spec("state_measured"));
  const auto truth = channels.channel(dds::topic_spec("state_true"));
  const auto command = channels.channel(dds::topic_spec("actuator_command"));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& r = rows[i];
    const bridge::Stamp stamp{vehicle_id, r.step, r.time_s, 0};
    const auto t_ns = static_cast<std::uint64_t>(r.time_s * 1e9);
    bridge::VehicleStateExtras extras;
    extras.rotor_speed_radps = r.rotor_speed_radps;
    writer.write_message(truth, t_ns, t_ns, dds::encode(bridge::to_message(stamp, r.truth, extras)));
    writer.write_message(measured, t_ns, t_ns, dds::encode(bridge::to_message(stamp, r.measured, extras)));
    if (i + 1 < rows.size()) writer.write_message(command, t_ns, t_ns, dds::encode(bridge::to_message(stamp, r.command)));
  }
  writer.close();
}

}  // namespace tf::fnn::testing
