// The Fast DDS peer's mission and state checks, without DDS: minimum-jerk legs against
// their closed form, waypoint switching on the tolerance, every check's failure, and the
// DDS Security properties it gives Fast DDS.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "mission.hpp"
#include "options.hpp"
#include "security.hpp"
#include "state_check.hpp"

using tf::foreign::MissionParams;
using tf::foreign::StateChecker;
using tf::foreign::StateView;
using tf::foreign::Vec3;
using tf::foreign::WaypointMission;

namespace {

MissionParams two_waypoints() {
  MissionParams p;
  p.waypoints_ned_m = {{0, 0, -2}, {3, 0, -2}};
  p.tolerance_m = 0.2;
  p.cruise_speed_mps = 1.0;
  p.min_leg_duration_s = 2.0;
  return p;
}

StateView level_state(std::uint64_t step) {
  StateView s;
  s.step = step;
  s.sim_time_s = 0.002 * static_cast<double>(step);
  s.q_ned_from_body_wxyz = {1, 0, 0, 0};
  s.R_ned_from_body_rowmajor = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  s.rotor_speed_radps = {600, 600, 600, 600};
  s.mass_kg = 1.0;
  return s;
}

}  // namespace

TEST(WaypointMission, LegDurationFollowsThePeakSpeedOfMinimumJerk) {
  const WaypointMission mission(two_waypoints());
  EXPECT_DOUBLE_EQ(mission.leg_duration_s(3.0), 1.875 * 3.0);  // peak 1.875 d / T = 1 m/s
  EXPECT_DOUBLE_EQ(mission.leg_duration_s(0.5), 2.0);          // the floor
}

TEST(WaypointMission, FirstLegIsMinimumJerkFromTheFirstState) {
  WaypointMission mission(two_waypoints());
  const Vec3 start{0, 0, 0};
  const auto s0 = mission.update(10.0, start);  // starts the 2 m climb (T = 3.75 s)
  EXPECT_DOUBLE_EQ(s0.position_ned_m[2], 0.0);
  EXPECT_DOUBLE_EQ(s0.velocity_ned_mps[2], 0.0);
  const double T = 1.875 * 2.0;
  const auto mid = mission.update(10.0 + T / 2, start);
  // Closed form at tau = 1/2: s = 1/2, s' = 30/16 / T, s'' = 0, s''' = -30 / T^3.
  EXPECT_NEAR(mid.position_ned_m[2], -1.0, 1e-12);
  EXPECT_NEAR(mid.velocity_ned_mps[2], -2.0 * (30.0 / 16.0) / T, 1e-12);
  EXPECT_NEAR(mid.acceleration_ned_mps2[2], 0.0, 1e-12);
  EXPECT_NEAR(mid.jerk_ned_mps3[2], -2.0 * (-30.0) / (T * T * T), 1e-12);
  EXPECT_EQ(mission.current_index(), 0u);
}

TEST(WaypointMission, HoldsUntilWithinToleranceThenFliesTheNextLeg) {
  WaypointMission mission(two_waypoints());
  mission.update(0.0, {0, 0, -2});
  // The vehicle is at the waypoint but the reference has not arrived yet (min leg 2 s).
  mission.update(1.0, {0, 0, -2});
  EXPECT_EQ(mission.current_index(), 0u);
  // Reference arrived, vehicle 0.25 m off: hold.
  mission.update(2.5, {0.25, 0, -2});
  EXPECT_EQ(mission.current_index(), 0u);
  // Within 0.2 m: reached, and the next leg starts at the waypoint.
  const auto s = mission.update(3.0, {0.1, 0, -2});
  ASSERT_EQ(mission.reached().size(), 1u);
  EXPECT_DOUBLE_EQ(mission.reached()[0].sim_time_s, 3.0);
  EXPECT_NEAR(mission.reached()[0].error_m, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(s.position_ned_m[0], 0.0);
  const auto end = mission.update(3.0 + 1.875 * 3.0, {3.0, 0.05, -2});
  EXPECT_TRUE(mission.done());
  EXPECT_DOUBLE_EQ(end.position_ned_m[0], 3.0);
  EXPECT_DOUBLE_EQ(end.velocity_ned_mps[0], 0.0);
}

TEST(WaypointMission, ValidateNamesTheField) {
  MissionParams p = two_waypoints();
  p.tolerance_m = -1;
  try {
    WaypointMission m(p);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("tolerance_m"), std::string::npos) << e.what();
  }
  p = two_waypoints();
  p.waypoints_ned_m[1][2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(WaypointMission{p}, std::invalid_argument);
  p.waypoints_ned_m.clear();
  EXPECT_THROW(WaypointMission{p}, std::invalid_argument);
}

TEST(ParseWaypoints, ReadsTriplesAndRejectsBadText) {
  const auto w = tf::foreign::parse_waypoints("0,0,-1.5; 1.5,0,-1.5;1.5,1.5,-2");
  ASSERT_EQ(w.size(), 3u);
  EXPECT_DOUBLE_EQ(w[2][1], 1.5);
  EXPECT_DOUBLE_EQ(w[2][2], -2.0);
  EXPECT_THROW(tf::foreign::parse_waypoints("1,2"), std::invalid_argument);
  EXPECT_THROW(tf::foreign::parse_waypoints("1,2,3,4"), std::invalid_argument);
  EXPECT_THROW(tf::foreign::parse_waypoints("1,x,3"), std::invalid_argument);
  EXPECT_THROW(tf::foreign::parse_waypoints(""), std::invalid_argument);
}

TEST(StateChecker, AcceptsIncreasingStepsAndCountsGaps) {
  StateChecker c;
  EXPECT_FALSE(c.check(level_state(5)));
  EXPECT_FALSE(c.check(level_state(6)));
  EXPECT_FALSE(c.check(level_state(9)));  // 7 and 8 dropped (best effort)
  EXPECT_EQ(c.samples(), 3u);
  EXPECT_EQ(c.gaps(), 2u);
  EXPECT_EQ(c.first_step(), 5u);
  EXPECT_EQ(c.last_step(), 9u);
}

TEST(StateChecker, RejectsRepeatsNonFiniteAndImplausibleStates) {
  StateChecker c;
  ASSERT_FALSE(c.check(level_state(10)));
  auto same = c.check(level_state(10));
  ASSERT_TRUE(same);
  EXPECT_NE(same->find("not increasing"), std::string::npos) << *same;

  auto nan = level_state(11);
  nan.velocity_ned_mps[1] = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(c.check(nan));
  EXPECT_NE(c.check(nan)->find("velocity_ned_mps[1]"), std::string::npos);

  auto skewed = level_state(12);
  skewed.R_ned_from_body_rowmajor[1] = 0.1;  // not a rotation
  ASSERT_TRUE(c.check(skewed));

  auto heavy = level_state(13);
  heavy.mass_kg = 0.0;
  ASSERT_TRUE(c.check(heavy));

  auto q = level_state(14);
  q.q_ned_from_body_wxyz = {0.9, 0, 0, 0};
  ASSERT_TRUE(c.check(q));
  EXPECT_EQ(c.violations(), 6u);  // the NaN state was checked twice
  EXPECT_FALSE(c.check(level_state(15)));  // good samples are still accepted
}

TEST(PeerOptions, DefaultsToThreeWaypointsAndParsesFlags) {
  const char* argv[] = {"peer", "--domain", "17", "--tolerance", "0.3", "--waypoints", "1,2,-3", "--no-controller-ack"};
  const auto o = tf::foreign::parse_options(8, const_cast<char**>(argv));
  ASSERT_TRUE(o);
  EXPECT_EQ(o->domain_id, 17u);
  EXPECT_DOUBLE_EQ(o->mission.tolerance_m, 0.3);
  ASSERT_EQ(o->mission.waypoints_ned_m.size(), 1u);
  EXPECT_FALSE(o->require_controller_ack);
  EXPECT_EQ(tf::foreign::default_waypoints().size(), 3u);
  const char* bad[] = {"peer", "--state", "fused"};
  EXPECT_THROW(tf::foreign::parse_options(3, const_cast<char**>(bad)), std::invalid_argument);
}

namespace {

// A directory with the files `trustfly security init` makes for one identity (empty
// files: only their presence and the property names matter here).
std::filesystem::path fake_security_dir(const std::string& identity) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("tf-peer-security-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "ca");
  fs::create_directories(dir / "identities" / identity);
  for (const fs::path& f : {dir / "ca" / "identity_ca.pem", dir / "ca" / "permissions_ca.pem", dir / "governance.p7s",
                           dir / "identities" / identity / "cert.pem", dir / "identities" / identity / "key.pem",
                           dir / "identities" / identity / "permissions.p7s"})
    std::ofstream(f) << "x";
  return dir;
}

}  // namespace

TEST(PeerSecurity, BuiltinPluginPropertiesWithFileUris) {
  const auto dir = fake_security_dir("mission");
  const auto props = tf::foreign::security_properties({dir.string(), "mission"});
  auto value = [&](const std::string& name) {
    for (const auto& [n, v] : props)
      if (n == name) return v;
    return std::string("<missing>");
  };
  EXPECT_EQ(value("dds.sec.auth.plugin"), "builtin.PKI-DH");
  EXPECT_EQ(value("dds.sec.access.plugin"), "builtin.Access-Permissions");
  EXPECT_EQ(value("dds.sec.crypto.plugin"), "builtin.AES-GCM-GMAC");
  // Fast DDS accepts only file:// URIs.
  EXPECT_EQ(value("dds.sec.auth.builtin.PKI-DH.identity_certificate"),
            "file://" + (dir / "identities" / "mission" / "cert.pem").string());
  EXPECT_EQ(value("dds.sec.access.builtin.Access-Permissions.governance"), "file://" + (dir / "governance.p7s").string());
  EXPECT_EQ(value("dds.sec.access.builtin.Access-Permissions.permissions"),
            "file://" + (dir / "identities" / "mission" / "permissions.p7s").string());
  EXPECT_EQ(props.size(), 9u);
  std::filesystem::remove_all(dir);
}

TEST(PeerSecurity, MissingIdentityOrFileIsNamed) {
  const auto dir = fake_security_dir("mission");
  try {
    tf::foreign::security_properties({dir.string(), "alice"});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no identity 'alice'"), std::string::npos) << e.what();
  }
  std::filesystem::remove(dir / "governance.p7s");
  try {
    tf::foreign::security_properties({dir.string(), "mission"});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("governance.p7s is missing"), std::string::npos) << e.what();
  }
  EXPECT_THROW(tf::foreign::security_properties({dir.string(), ""}), std::invalid_argument);
  EXPECT_THROW(tf::foreign::security_properties({dir.string(), "../x"}), std::invalid_argument);
  const char* identity_alone[] = {"peer", "--identity", "mission"};
  EXPECT_THROW(tf::foreign::parse_options(3, const_cast<char**>(identity_alone)), std::invalid_argument);
  std::filesystem::remove_all(dir);
}
