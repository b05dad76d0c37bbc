#include "dataset_log.hpp"

#include <cmath>
#include <map>

#include "tf/bridge/messages.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/idl/idl_text.hpp"
#include "tf/mcap/writer.hpp"

namespace tf::cli {

namespace {

mcap::Metadata channel_metadata(const dds::TopicSpec& spec) {
  mcap::Metadata m;
  m["topic_id"] = std::string(spec.id);
  m["type"] = std::string(spec.type_name);
  m["publisher"] = std::string(spec.publisher);
  m["rate"] = std::string(spec.rate);
  m["recorded_with"] = "trustfly dataset (embedded run, log time = sim time)";
  return m;
}

}  // namespace

RunLogCounts write_run_mcap(const std::string& path, const sim::ScenarioSpec& scenario, const sim::RunResult& run) {
  mcap::WriterOptions options;
  options.library = "trustfly-dataset";
  mcap::Writer writer(path, options);
  const std::string_view idl = idl::trustfly_idl_text();
  const std::span<const std::byte> idl_bytes(reinterpret_cast<const std::byte*>(idl.data()), idl.size());
  std::map<std::string_view, std::uint16_t> schema_ids;
  auto channel = [&](std::string_view id) {
    const auto& spec = dds::topic_spec(id);
    auto [it, inserted] = schema_ids.try_emplace(spec.type_name, 0);
    if (inserted) it->second = writer.add_schema(std::string(spec.type_name), "omgidl", idl_bytes);
    return writer.add_channel(it->second, std::string(spec.name), "cdr", channel_metadata(spec));
  };
  const auto state_channel = channel("state_true");
  const auto command_channel = channel("actuator_command");
  const auto wrench_channel = channel("disturbance_wrench");

  RunLogCounts counts;
  auto write = [&](std::uint16_t ch, std::uint64_t t_ns, const std::vector<std::byte>& bytes) {
    writer.write_message(ch, t_ns, t_ns, bytes);
    ++counts.messages;
    counts.bytes += bytes.size();
  };
  std::vector<trustfly_WrenchComponent> storage;
  for (std::size_t k = 0; k < run.rows.size(); ++k) {
    const auto& row = run.rows[k];
    const bridge::Stamp stamp{scenario.vehicle_id, row.step, row.time_s, 0};
    const auto t_ns = static_cast<std::uint64_t>(std::llround(row.time_s * 1e9));
    bridge::VehicleStateExtras extras;
    extras.rotor_speed_radps = row.rotor_speed_radps;
    extras.mass_kg = row.true_mass_kg;
    if (k + 1 < run.rows.size())
      extras.acceleration_ned_mps2 =
          (run.rows[k + 1].truth.velocity_ned_mps - row.truth.velocity_ned_mps) / scenario.control_period_s;
    write(state_channel, t_ns, dds::encode(bridge::to_message(stamp, row.truth, extras)));
    if (k + 1 < run.rows.size()) write(command_channel, t_ns, dds::encode(bridge::to_message(stamp, row.command)));
    bridge::DisturbanceWrench wrench;
    wrench.total = row.disturbance;
    write(wrench_channel, t_ns, dds::encode(bridge::to_message(stamp, wrench, storage)));
  }
  writer.close();
  return counts;
}

}  // namespace tf::cli
