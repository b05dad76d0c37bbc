// Fleet metrics (tf/sim/fleet_metrics.hpp): minimum separation and near-misses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tf/sim/fleet_metrics.hpp"

using tf::sim::VehicleTrack;

namespace {

// A vehicle at `start` moving with `velocity` (m/s), sampled at 0.1 s for `steps` steps.
VehicleTrack line(std::uint32_t id, Eigen::Vector3d start, Eigen::Vector3d velocity, int steps = 21) {
  VehicleTrack t;
  t.vehicle_id = id;
  for (int k = 0; k < steps; ++k) {
    t.time_s.push_back(0.1 * k);
    t.position_ned_m.push_back(start + velocity * (0.1 * k));
  }
  return t;
}

}  // namespace

TEST(FleetMetrics, ClosestPairAndWhen) {
  // 1 and 2 cross head-on at t = 1 s (1 m apart in down); 3 stays 10 m away.
  const auto m = tf::sim::fleet_metrics({line(1, {-5, 0, 0}, {5, 0, 0}), line(2, {5, 0, 1}, {-5, 0, 0}),
                                         line(3, {0, 10, 0}, {0, 0, 0})},
                                        0.5);
  ASSERT_TRUE(m.min_separation);
  EXPECT_EQ(m.min_separation->vehicle_a, 1u);
  EXPECT_EQ(m.min_separation->vehicle_b, 2u);
  EXPECT_NEAR(m.min_separation->distance_m, 1.0, 1e-12);
  EXPECT_NEAR(m.min_separation->time_s, 1.0, 1e-12);
  EXPECT_TRUE(m.near_misses.empty());  // 1 m is outside a 0.5 m radius
  EXPECT_NE(tf::sim::format_fleet_metrics(m).find("near-misses (closer than 0.50 m): none"), std::string::npos);
}

TEST(FleetMetrics, NearMissesListEveryPairInsideTheRadius) {
  const auto m = tf::sim::fleet_metrics({line(4, {-5, 0, 0}, {5, 0, 0}), line(2, {5, 0, 1}, {-5, 0, 0})}, 1.5);
  ASSERT_EQ(m.near_misses.size(), 1u);
  EXPECT_EQ(m.near_misses[0].vehicle_a, 2u);  // ordered by id
  EXPECT_EQ(m.near_misses[0].vehicle_b, 4u);
  // |2 * 5 m/s * (t - 1 s)| ... separation sqrt((10 (t-1))^2 + 1) < 1.5 for |t - 1| < 0.112 s: t = 0.9, 1.0, 1.1.
  EXPECT_EQ(m.near_misses[0].steps_inside_radius, 3u);
  const auto j = tf::sim::fleet_metrics_json(m);
  EXPECT_EQ(j["near_misses"][0]["vehicles"][1], 4);
  EXPECT_EQ(j["min_separation"]["distance_m"], m.min_separation->distance_m);
  EXPECT_NE(tf::sim::format_fleet_metrics(m).find("near-miss: closest 1.000 m (vehicles 2 and 4 at t = 1.00 s)"),
            std::string::npos)
      << tf::sim::format_fleet_metrics(m);
}

TEST(FleetMetrics, ShorterTrackIsComparedOverTheSharedSteps) {
  // Vehicle 2's run ended at t = 0.5 s, before vehicle 1 would have reached it.
  const auto m = tf::sim::fleet_metrics({line(1, {0, 0, 0}, {1, 0, 0}), line(2, {2, 0, 0}, {0, 0, 0}, 6)}, 0.1);
  ASSERT_TRUE(m.min_separation);
  EXPECT_NEAR(m.min_separation->distance_m, 1.5, 1e-12);
  EXPECT_TRUE(m.near_misses.empty());
}

TEST(FleetMetrics, OneVehicleHasNoSeparation) {
  const auto m = tf::sim::fleet_metrics({line(1, {0, 0, 0}, {1, 0, 0})}, 1.0);
  EXPECT_FALSE(m.min_separation);
  EXPECT_TRUE(tf::sim::fleet_metrics_json(m)["min_separation"].is_null());
}

TEST(FleetMetrics, BadInputIsRefusedWithTheVehicle) {
  auto bad = line(7, {0, 0, 0}, {1, 0, 0});
  bad.position_ned_m.pop_back();
  EXPECT_THROW(tf::sim::fleet_metrics({bad}, 1.0), std::invalid_argument);
  EXPECT_THROW(tf::sim::fleet_metrics({line(1, {0, 0, 0}, {0, 0, 0}), line(1, {1, 0, 0}, {0, 0, 0})}, 1.0),
               std::invalid_argument);
  EXPECT_THROW(tf::sim::fleet_metrics({}, -1.0), std::invalid_argument);
  auto nan = line(3, {0, 0, 0}, {0, 0, 0});
  nan.position_ned_m[2].x() = std::nan("");
  try {
    tf::sim::fleet_metrics({nan}, 1.0);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vehicle 3"), std::string::npos);
  }
}

namespace {

bool same(const tf::sim::FleetMetrics& a, const tf::sim::FleetMetrics& b) {
  return tf::sim::fleet_metrics_json(a) == tf::sim::fleet_metrics_json(b);
}

}  // namespace

TEST(FleetSeparation, StatesInAnyOrderAndPaceGiveTheTracksNumbers) {
  // The launcher's case: vehicle 2 runs ahead, vehicle 3's states come backwards, vehicle
  // 1's first steps come last (flown again after the run).
  const std::vector<VehicleTrack> tracks{line(1, {-5, 0, 0}, {5, 0, 0}), line(2, {5, 0, 1}, {-5, 0, 0}),
                                         line(3, {0, 0, 0}, {0, 0, 0})};
  const auto batch = tf::sim::fleet_metrics(tracks, 1.5);
  tf::sim::FleetSeparation stream({1, 2, 3}, 1.5);
  for (std::size_t k = 0; k < 21; ++k) stream.add(1, k, tracks[1].time_s[k], tracks[1].position_ned_m[k]);
  for (std::size_t k = 21; k-- > 0;) stream.add(2, k, tracks[2].time_s[k], tracks[2].position_ned_m[k]);
  for (std::size_t k = 5; k < 21; ++k) stream.add(0, k, tracks[0].time_s[k], tracks[0].position_ned_m[k]);
  for (std::size_t k = 0; k < 5; ++k) stream.add(0, k, tracks[0].time_s[k], tracks[0].position_ned_m[k]);
  EXPECT_TRUE(same(stream.metrics(), batch)) << tf::sim::fleet_metrics_json(stream.metrics()).dump() << "\n"
                                             << tf::sim::fleet_metrics_json(batch).dump();
  ASSERT_TRUE(batch.min_separation);
  EXPECT_EQ(batch.near_misses.size(), 3u);  // 1-2 cross, 1-3 and 2-3 pass vehicle 3 at the origin
}

TEST(FleetSeparation, StepsAVehicleHasNotSentAreComparedAmongTheOthers) {
  tf::sim::FleetSeparation stream({1, 2, 3}, 0.5);
  stream.add(0, 0, 0.0, {0, 0, 0});
  stream.add(1, 0, 0.0, {0.2, 0, 0});  // vehicle 3 never sends step 0
  const auto m = stream.metrics();
  ASSERT_TRUE(m.min_separation);
  EXPECT_EQ(m.min_separation->distance_m, 0.2);
  ASSERT_EQ(m.near_misses.size(), 1u);
  EXPECT_EQ(m.near_misses[0].vehicle_b, 2u);
}

TEST(FleetSeparation, DivergedVehicleEndsItsTrackWhereItStoppedBeingFinite) {
  tf::sim::FleetSeparation stream({1, 2}, 10.0);
  stream.add(0, 0, 0.0, {0, 0, 0});
  stream.add(1, 0, 0.0, {3, 0, 0});
  stream.add(1, 1, 0.1, {std::nan(""), 0, 0});
  stream.add(1, 2, 0.2, {0, 0, 0});  // after its end: not compared
  stream.add(0, 1, 0.1, {0, 0, 0});
  stream.add(0, 2, 0.2, {0, 0, 0});
  const auto m = stream.metrics();
  ASSERT_TRUE(m.min_separation);
  EXPECT_EQ(m.min_separation->distance_m, 3.0);
  EXPECT_EQ(m.near_misses.at(0).steps_inside_radius, 1u);
  EXPECT_THROW(tf::sim::FleetSeparation({1, 1}, 1.0), std::invalid_argument);
  EXPECT_THROW(tf::sim::FleetSeparation({1}, std::nan("")), std::invalid_argument);
}
