// Heartbeat name flooding: tests/hostile/heartbeat_flood.cpp beats under 2000 invented
// service names (each with its own pid) while `trustfly status` listens. The status lists
// at most dds::HeartbeatCap's 256 services and says that it refused the others, rather
// than tracking one entry (and one DDS instance) per invented name.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "../support/child_process.hpp"
#include "../support/paths.hpp"
#include "tf/dds/heartbeat_cap.hpp"

using namespace std::chrono_literals;
using tf::testing::ChildProcess;
namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(HostileHeartbeats, AFloodOfInventedServiceNamesIsCappedAndSaidSo) {
  const auto domain = tf::testing::test_domain_id(66);
  const fs::path dir = fs::temp_directory_path() / ("tf-hostile-heartbeats-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  ChildProcess flood({tf::testing::binary_path("tests/hostile/heartbeat-flood"), "--domain", std::to_string(domain),
                      "--names", "2000", "--hold-s", "6"});
  std::this_thread::sleep_for(1s);  // the flood's names are out
  ChildProcess status({"/bin/sh", "-c",
                       "exec \"$0\" \"$@\" >" + (dir / "status.out").string() + " 2>" + (dir / "status.err").string(),
                       tf::testing::binary_path("services/trustfly/trustfly"), "status", "--domain",
                       std::to_string(domain), "--wait", "2", "--json"});
  ASSERT_EQ(status.wait(60s), 0) << read_file(dir / "status.err");
  EXPECT_EQ(flood.wait(30s), 0);
  const auto listed = nlohmann::json::parse(read_file(dir / "status.out"), nullptr, false);
  ASSERT_TRUE(listed.is_array()) << read_file(dir / "status.out");
  EXPECT_EQ(listed.size(), tf::dds::HeartbeatCap::kDefaultMaxKeys);
  const std::string err = read_file(dir / "status.err");
  EXPECT_NE(err.find("heartbeats of more than 256 services"), std::string::npos) << err;
  EXPECT_NE(err.find("were refused and are not listed"), std::string::npos) << err;
  fs::remove_all(dir);
}

}  // namespace
