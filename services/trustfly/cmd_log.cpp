// `trustfly log info FILE [--json]`: what an MCAP log holds (duration, topics with types,
// message counts and rates), from its summary. `trustfly log recover FILE [--out FILE]`:
// a valid, indexed copy of a log whose writer died, with every complete chunk and the
// Metadata records (the run's scenario) and attachments written before the crash.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "tf/core/json_text.hpp"
#include "tf/mcap/reader.hpp"
#include "tf/mcap/recover.hpp"

namespace tf::cli {
namespace {

struct LogOptions {
  std::string file;
  bool json = false;
  std::string out;
};

int info(const LogOptions& o) {
  mcap::Reader reader(o.file);
  const mcap::Summary& s = reader.summary();
  const mcap::Statistics st = s.statistics.value_or(mcap::Statistics{});
  const double duration_s =
      st.message_count > 0 ? static_cast<double>(st.message_end_time_ns - st.message_start_time_ns) * 1e-9 : 0.0;
  auto count_of = [&](std::uint16_t id) {
    const auto it = st.channel_message_counts.find(id);
    return it == st.channel_message_counts.end() ? std::uint64_t{0} : it->second;
  };
  auto type_of = [&](const mcap::Channel& c) {
    const auto it = s.schemas.find(c.schema_id);
    return it == s.schemas.end() ? std::string("-") : it->second.name;
  };
  auto rate_of = [&](std::uint64_t n) { return duration_s > 0 ? static_cast<double>(n) / duration_s : 0.0; };

  std::ostringstream out;
  if (o.json) {
    core::Json topics = core::Json::array();
    for (const auto& [id, c] : s.channels)
      topics.push_back({{"topic", c.topic},
                        {"type", type_of(c)},
                        {"encoding", c.message_encoding},
                        {"messages", count_of(id)},
                        {"rate_hz", rate_of(count_of(id))}});
    core::Json metadata = core::Json::array();
    for (const auto& m : s.metadata_indexes) metadata.push_back(m.name);
    out << core::json_text({{"file", o.file},
                            {"library", s.header.library},
                            {"bytes", s.file_size},
                            {"messages", st.message_count},
                            {"chunks", s.chunk_indexes.size()},
                            {"start_ns", st.message_start_time_ns},
                            {"end_ns", st.message_end_time_ns},
                            {"duration_s", duration_s},
                            {"topics", std::move(topics)},
                            {"metadata", std::move(metadata)}});
  } else {
    char line[512];
    std::snprintf(line, sizeof line, "file:      %s (%llu bytes, written by %s)\n", o.file.c_str(),
                  static_cast<unsigned long long>(s.file_size), s.header.library.c_str());
    out << line;
    std::snprintf(line, sizeof line, "duration:  %.3f s (log time %llu .. %llu ns)\n", duration_s,
                  static_cast<unsigned long long>(st.message_start_time_ns),
                  static_cast<unsigned long long>(st.message_end_time_ns));
    out << line;
    std::snprintf(line, sizeof line, "messages:  %llu in %zu chunks, %zu channels, %zu schemas\n",
                  static_cast<unsigned long long>(st.message_count), s.chunk_indexes.size(), s.channels.size(),
                  s.schemas.size());
    out << line;
    // Metadata records by name (e.g. trustfly_run: the scenario and seed of a sim --out log).
    for (const auto& m : s.metadata_indexes) out << "metadata:  " << m.name << "\n";
    std::snprintf(line, sizeof line, "%-46s %-32s %10s %10s\n", "TOPIC", "TYPE", "MESSAGES", "RATE_HZ");
    out << line;
    for (const auto& [id, c] : s.channels) {
      std::snprintf(line, sizeof line, "%-46s %-32s %10llu %10.1f\n", c.topic.c_str(), type_of(c).c_str(),
                    static_cast<unsigned long long>(count_of(id)), rate_of(count_of(id)));
      out << line;
    }
  }
  std::fputs(out.str().c_str(), stdout);
  return 0;
}

int recover(const LogOptions& o) {
  std::filesystem::path out = o.out;
  if (out.empty()) {
    out = std::filesystem::path(o.file);
    out.replace_extension(".recovered.mcap");
  }
  const mcap::RecoveryReport r = mcap::recover(o.file, out);
  std::printf("recovered %llu messages in %llu complete chunks (%zu channels, %zu schemas) to %s\n",
              static_cast<unsigned long long>(r.messages), static_cast<unsigned long long>(r.chunks_kept), r.channels,
              r.schemas, out.c_str());
  std::printf("carried over %llu metadata record(s) and %llu attachment(s)\n",
              static_cast<unsigned long long>(r.metadata_records), static_cast<unsigned long long>(r.attachments));
  std::printf("used %llu of %llu input bytes%s\n", static_cast<unsigned long long>(r.bytes_used),
              static_cast<unsigned long long>(r.input_size),
              r.input_was_finished ? " (the input was a finished file)" : "");
  if (r.chunks_corrupt > 0)
    std::printf("skipped %llu chunk(s) whose CRC did not match\n", static_cast<unsigned long long>(r.chunks_corrupt));
  if (!r.stop_reason.empty()) std::printf("the input ends early: %s\n", r.stop_reason.c_str());
  const mcap::ValidationReport v = mcap::validate(out);
  std::printf("%s: valid, %llu messages\n", out.c_str(), static_cast<unsigned long long>(v.message_count));
  return 0;
}

}  // namespace

void register_log(CLI::App& app, Action& action) {
  auto options = std::make_shared<LogOptions>();
  auto* cmd = app.add_subcommand("log", "inspect and repair MCAP logs (trustfly-logger, trustfly sim --out)");
  cmd->require_subcommand(1);
  auto* info_cmd = cmd->add_subcommand("info", "duration, topics with types, message counts and rates");
  info_cmd->add_option("file", options->file, "MCAP file")->required()->check(CLI::ExistingFile);
  info_cmd->add_flag("--json", options->json, "print one JSON object");
  info_cmd->callback([&action, options] { action = [options] { return info(*options); }; });
  auto* recover_cmd =
      cmd->add_subcommand("recover", "write a valid, indexed copy of a log whose writer crashed (complete chunks kept)");
  recover_cmd->add_option("file", options->file, "MCAP file")->required()->check(CLI::ExistingFile);
  recover_cmd->add_option("--out", options->out, "output file (default: FILE with extension .recovered.mcap)");
  recover_cmd->callback([&action, options] { action = [options] { return recover(*options); }; });
}

}  // namespace tf::cli
