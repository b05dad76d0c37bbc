// The vehicle scope (tf/dds/vehicle_scope.hpp): a participant serving one vehicle reads
// only that vehicle's samples of per-vehicle topics, counts the others, keeps a reader's
// own filter, and still sees every vehicle's heartbeats.
#include <gtest/gtest.h>

#include <vector>

#include "tf/dds/endpoint.hpp"

namespace tfd = tf::dds;
using namespace std::chrono_literals;

namespace {

tfd::QosOverrides keep_all() {
  tfd::QosOverrides o;
  o.history_depth = 0;
  o.deadline = std::chrono::nanoseconds(0);
  return o;
}

bool even_step(const void* sample, void*) { return static_cast<const trustfly_ActuatorCommand*>(sample)->step % 2 == 0; }

// Writes steps 0..5 for vehicles 1, 2 and 3 from an unscoped participant and returns the
// (vehicle, step) pairs `reader` took.
std::vector<std::pair<std::uint32_t, std::uint64_t>> exchange(const tfd::Participant& writer_side,
                                                              tfd::Reader<trustfly_ActuatorCommand>& reader) {
  tfd::Writer<trustfly_ActuatorCommand> writer(writer_side, tfd::topic_spec("actuator_command"), keep_all());
  EXPECT_TRUE(writer.wait_for_readers(1, 5s));
  for (std::uint32_t vehicle = 1; vehicle <= 3; ++vehicle) {
    for (std::uint64_t step = 0; step < 6; ++step) {
      trustfly_ActuatorCommand c{};
      c.vehicle_id = vehicle;
      c.step = step;
      writer.write(c);
    }
  }
  EXPECT_EQ(dds_wait_for_acks(writer.handle(), DDS_SECS(5)), DDS_RETCODE_OK);
  std::vector<std::pair<std::uint32_t, std::uint64_t>> got;
  reader.take_each([&](const trustfly_ActuatorCommand& c, const dds_sample_info_t&) { got.emplace_back(c.vehicle_id, c.step); },
                   1000);
  return got;
}

}  // namespace

TEST(VehicleScope, ReaderTakesOnlyItsVehicleAndCountsTheOthers) {
  tfd::ParticipantOptions scoped_options{183, {}};
  scoped_options.vehicle_scope = 2;
  tfd::Participant scoped(scoped_options);
  tfd::Participant other({183, {}});
  tfd::Reader<trustfly_ActuatorCommand> reader(scoped, tfd::topic_spec("actuator_command"), keep_all());
  const auto got = exchange(other, reader);
  ASSERT_EQ(got.size(), 6u);
  for (const auto& [vehicle, step] : got) EXPECT_EQ(vehicle, 2u);
  EXPECT_EQ(reader.foreign_vehicle_samples_dropped(), 12u);
  EXPECT_EQ(scoped.foreign_vehicle_samples_dropped(), 12u);
  EXPECT_EQ(tfd::foreign_vehicle_note(12), "; 12 samples of other vehicles dropped");
  EXPECT_EQ(tfd::foreign_vehicle_note(0), "");
}

TEST(VehicleScope, TheReadersOwnFilterStillApplies) {
  tfd::Participant scoped({184, {}});
  scoped.serve_vehicle(3);
  tfd::Participant other({184, {}});
  dds_topic_filter even{};
  even.mode = DDS_TOPIC_FILTER_SAMPLE_ARG;
  even.f.sample_arg = &even_step;
  tfd::Reader<trustfly_ActuatorCommand> reader(scoped, tfd::topic_spec("actuator_command"), keep_all(), &even);
  const auto got = exchange(other, reader);
  const std::vector<std::pair<std::uint32_t, std::uint64_t>> expected{{3, 0}, {3, 2}, {3, 4}};
  EXPECT_EQ(got, expected);
  EXPECT_EQ(reader.foreign_vehicle_samples_dropped(), 12u);  // the odd steps are the reader's own business
}

TEST(VehicleScope, UnscopedReadersAndHeartbeatsSeeEveryVehicle) {
  tfd::Participant scoped({185, {}});
  scoped.serve_vehicle(1);
  EXPECT_THROW(scoped.serve_vehicle(2), std::logic_error);
  EXPECT_NO_THROW(scoped.serve_vehicle(1));
  tfd::Participant unscoped({185, {}});
  tfd::Reader<trustfly_ActuatorCommand> all(unscoped, tfd::topic_spec("actuator_command"), keep_all());
  EXPECT_EQ(exchange(scoped, all).size(), 18u);
  EXPECT_FALSE(tfd::is_per_vehicle(tfd::topic_spec("heartbeat")));
  tfd::Reader<trustfly_ServiceHeartbeat> beats(scoped, tfd::topic_spec("heartbeat"), keep_all());
  tfd::Writer<trustfly_ServiceHeartbeat> beat_writer(unscoped, tfd::topic_spec("heartbeat"));
  ASSERT_TRUE(beat_writer.wait_for_readers(1, 5s));
  for (std::uint32_t vehicle = 1; vehicle <= 2; ++vehicle) {
    trustfly_ServiceHeartbeat b{};
    b.vehicle_id = vehicle;
    beat_writer.write(b);
  }
  ASSERT_EQ(dds_wait_for_acks(beat_writer.handle(), DDS_SECS(5)), DDS_RETCODE_OK);
  EXPECT_EQ(beats.take_each([](const trustfly_ServiceHeartbeat&, const dds_sample_info_t&) {}), 2u);
  EXPECT_EQ(scoped.foreign_vehicle_samples_dropped(), 0u);
}
