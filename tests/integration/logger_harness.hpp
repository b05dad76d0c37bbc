#pragma once
// Helpers for tests that run trustfly-logger as a child process: paths, waiting for a
// service's heartbeat state, and reading the CDR stamp of recorded samples.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "../support/child_process.hpp"
#include "tf/dds/endpoint.hpp"

namespace tf::testing {

inline std::string source_path(const std::string& rel) {
  return std::string(std::getenv("TRUSTFLY_SOURCE_DIR")) + "/" + rel;
}
inline std::string binary_path(const std::string& rel) {
  return std::string(std::getenv("TRUSTFLY_BINARY_DIR")) + "/" + rel;
}

inline std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("tf-logger-" + std::to_string(::getpid()) + "-" + name);
}

inline std::vector<std::string> logger_command(const std::filesystem::path& out, std::uint32_t domain,
                                               std::vector<std::string> extra = {}) {
  std::vector<std::string> args{binary_path("services/logger/trustfly-logger"), "--out", out.string(), "--domain",
                                std::to_string(domain), "--log-level", "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

/// Waits until every named service has published a heartbeat in `state`.
inline bool wait_for_services(const dds::Participant& participant, std::set<std::string> names,
                              trustfly_ServiceState state, std::chrono::seconds timeout) {
  dds::QosOverrides keep_all;
  keep_all.history_depth = 0;
  keep_all.deadline = std::chrono::nanoseconds(0);
  dds::Reader<trustfly_ServiceHeartbeat> reader(participant, dds::topic_spec("heartbeat"), keep_all);
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  while (!names.empty() && std::chrono::steady_clock::now() < give_up) {
    reader.wait(std::chrono::milliseconds(100));
    reader.take_each([&](const trustfly_ServiceHeartbeat& beat, const dds_sample_info_t&) {
      if (beat.state == state) names.erase(beat.service_name);
    });
  }
  return names.empty();
}

/// A field of a recorded XCDR1 little-endian sample at a payload offset (after the
/// 4-byte encapsulation header), e.g. step at 8, position_ned_m at 32 (idl/trustfly.idl).
template <class T>
T cdr_field(std::span<const std::byte> cdr, std::size_t payload_offset) {
  T v{};
  if (cdr.size() < 4 + payload_offset + sizeof(T)) {
    ADD_FAILURE() << "sample of " << cdr.size() << " bytes has no field at payload offset " << payload_offset;
    return v;
  }
  std::memcpy(&v, cdr.data() + 4 + payload_offset, sizeof(T));
  return v;
}

}  // namespace tf::testing
