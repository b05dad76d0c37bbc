// heartbeat-flood: a hostile participant of ours, for the tests. It writes heartbeats on
// trustfly/service/heartbeat under --names distinct service names (each with its own
// pid), all RUNNING, every 0.5 s for --hold-s seconds: what `trustfly status`, the
// launcher's run monitor and the logger would track, one entry per name, without a cap.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <thread>

#include "tf/dds/endpoint.hpp"

int main(int argc, char** argv) {
  CLI::App app{"heartbeat-flood: heartbeats under many invented service names (tests only)"};
  std::uint32_t domain = 0;
  int names = 1000;
  double hold_s = 5.0;
  app.add_option("--domain", domain)->required();
  app.add_option("--names", names, "distinct service names")->check(CLI::Range(1, 1000000));
  app.add_option("--hold-s", hold_s, "keep beating this long, s");
  CLI11_PARSE(app, argc, argv);
  try {
    tf::dds::Participant participant({domain, {}});
    tf::dds::Writer<trustfly_ServiceHeartbeat> writer(participant, tf::dds::topic_spec("heartbeat"));
    std::uint64_t written = 0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(hold_s);
    do {
      for (int i = 0; i < names; ++i) {
        trustfly_ServiceHeartbeat beat{};
        beat.vehicle_id = 1;
        std::snprintf(beat.service_name, sizeof beat.service_name, "flood-%07d", i);
        beat.pid = 1000000 + i;
        beat.state = trustfly_SERVICE_STATE_RUNNING;
        if (dds_write(writer.handle(), &beat) == DDS_RETCODE_OK) ++written;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    } while (std::chrono::steady_clock::now() < until);
    std::printf("written %llu\n", static_cast<unsigned long long>(written));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "heartbeat-flood: %s\n", e.what());
    return 1;
  }
}
