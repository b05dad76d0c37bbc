#pragma once
// Helpers for tests that run trustfly-logger as a child process: paths, service command
// lines, waiting for a service's heartbeat state, one recorded lockstep run, and reading
// the CDR stamp of recorded samples.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "../support/child_process.hpp"
#include "../support/keep_all_qos.hpp"
#include "../support/paths.hpp"
#include "tf/dds/endpoint.hpp"

namespace tf::testing {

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
  dds::Reader<trustfly_ServiceHeartbeat> reader(participant, dds::topic_spec("heartbeat"), keep_all_no_deadline());
  const auto give_up = std::chrono::steady_clock::now() + timeout;
  while (!names.empty() && std::chrono::steady_clock::now() < give_up) {
    reader.wait(std::chrono::milliseconds(100));
    reader.take_each([&](const trustfly_ServiceHeartbeat& beat, const dds_sample_info_t&) {
      if (beat.state == state) names.erase(beat.service_name);
    });
  }
  return names.empty();
}

/// A service executable flying `scenario` on `domain` for `duration` s, pinned to `core`.
inline std::vector<std::string> service_command(const std::string& name, const std::string& core,
                                                const std::string& scenario, std::uint32_t domain,
                                                const std::string& duration, std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"/usr/bin/taskset", "-c", core, binary_path("services/" + name + "/trustfly-" + name),
                                "--scenario", scenario, "--domain", std::to_string(domain), "--duration", duration,
                                "--log-level", "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

/// The command lines of one recorded lockstep run.
struct RecordedRunCommands {
  std::vector<std::string> logger, controller, disturbance, plant;
  std::vector<std::string> learner = {};  ///< empty: the run has no learner service
};

/// Records one lockstep run: starts the logger, the learner (if any), controller and
/// disturbance, waits until the controller and disturbance are READY and the logger
/// RUNNING (so the plant's first state finds their readers), then starts the plant; every
/// process must exit with 0 (the plant within 120 s, each other one 30 s after), the
/// logger on the plant's FINISHED heartbeat. The failures are fatal: call it inside
/// ASSERT_NO_FATAL_FAILURE (a process still running when it returns is killed).
inline void record_lockstep_run(const dds::Participant& watcher, const RecordedRunCommands& run) {
  using namespace std::chrono_literals;
  ChildProcess logger(run.logger);
  std::optional<ChildProcess> learner;
  if (!run.learner.empty()) learner.emplace(run.learner);
  ChildProcess controller(run.controller);
  ChildProcess disturbance(run.disturbance);
  ASSERT_TRUE(wait_for_services(watcher, {"controller", "disturbance"}, trustfly_SERVICE_STATE_READY, 60s));
  ASSERT_TRUE(wait_for_services(watcher, {"logger"}, trustfly_SERVICE_STATE_RUNNING, 60s));
  ChildProcess plant(run.plant);
  ASSERT_EQ(plant.wait(120s), 0);
  if (learner) {
    ASSERT_EQ(learner->wait(30s), 0);
  }
  ASSERT_EQ(controller.wait(30s), 0);
  ASSERT_EQ(disturbance.wait(30s), 0);
  ASSERT_EQ(logger.wait(30s), 0) << "the logger did not stop after the plant's FINISHED heartbeat";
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
