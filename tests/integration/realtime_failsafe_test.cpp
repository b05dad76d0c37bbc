// Real-time mode over DDS: the plant runs on the wall clock at 500 Hz; when it stalls
// (SIGSTOP for 0.3 s) the controller's measured-state deadline is missed, it flies the
// failsafe (level, hover thrust) and says so in its status, and it returns to normal
// control when the states come back. Every process finishes cleanly.
#include <gtest/gtest.h>
#include <signal.h>

#include <thread>

#include "../support/child_process.hpp"
#include "tf/dds/endpoint.hpp"

using namespace std::chrono_literals;
using tf::testing::ChildProcess;

namespace {
std::string source(const std::string& rel) { return std::string(std::getenv("TRUSTFLY_SOURCE_DIR")) + "/" + rel; }
std::string binary(const std::string& rel) { return std::string(std::getenv("TRUSTFLY_BINARY_DIR")) + "/" + rel; }

std::vector<std::string> service(const std::string& name, const std::string& core, std::uint32_t domain) {
  return {"/usr/bin/taskset", "-c", core, binary("services/" + name + "/trustfly-" + name), "--scenario",
          source("configs/scenarios/hover.yaml"), "--domain", std::to_string(domain), "--duration", "4",
          "--mode", "realtime", "--log-level", "warn"};
}
}  // namespace

TEST(RealtimeFailsafe, StalledPlantTripsFailsafeAndControlRecovers) {
  const auto domain = tf::testing::test_domain_id(21);
  tf::dds::Participant participant({domain, {}});
  tf::dds::QosOverrides keep_all;
  keep_all.deadline = std::chrono::nanoseconds(0);
  keep_all.history_depth = 0;
  tf::dds::Reader<trustfly_ControllerStatus> status(participant, tf::dds::topic_spec("controller_status"), keep_all);

  ChildProcess controller(service("controller", "1", domain));
  ChildProcess disturbance(service("disturbance", "0", domain));
  ChildProcess plant(service("plant", "0", domain));

  std::vector<trustfly_ControlMode> modes;  // one per status sample, in order
  auto drain = [&] {
    status.take_each([&](const trustfly_ControllerStatus& s, const dds_sample_info_t&) { modes.push_back(s.mode); });
  };
  // Let it fly normally, then stall the plant.
  const auto until = [&](auto t) {
    while (std::chrono::steady_clock::now() < t) {
      status.wait(50ms);
      drain();
    }
  };
  until(std::chrono::steady_clock::now() + 1500ms);
  ASSERT_FALSE(modes.empty()) << "no controller status within 1.5 s";
  ::kill(plant.pid(), SIGSTOP);
  std::this_thread::sleep_for(300ms);
  ::kill(plant.pid(), SIGCONT);
  until(std::chrono::steady_clock::now() + 1500ms);

  EXPECT_EQ(plant.wait(30s), 0);
  EXPECT_EQ(controller.wait(30s), 0);
  EXPECT_EQ(disturbance.wait(30s), 0);
  until(std::chrono::steady_clock::now() + 200ms);

  const auto first_failsafe = std::find(modes.begin(), modes.end(), trustfly_CONTROL_MODE_FAILSAFE_LEVEL);
  ASSERT_NE(first_failsafe, modes.end()) << "the controller never reported the failsafe";
  EXPECT_EQ(modes.front(), trustfly_CONTROL_MODE_POSITION);
  const auto back = std::find(first_failsafe, modes.end(), trustfly_CONTROL_MODE_POSITION);
  EXPECT_NE(back, modes.end()) << "the controller did not return to position control after the stall";
}
