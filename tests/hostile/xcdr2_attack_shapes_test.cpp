// The samples tests/hostile/xcdr2_attacker.cpp sends, as our own decoder sees them: big-
// endian XCDR2 (00 06) that Cyclone 0.10.2's normaliser byte-swaps past a reader's receive
// buffer (docs/trust.md, "Truncated XCDR2 doubles"): the cut state by 4 bytes (then it
// steps over on_ground, 5 in all), the snapshot by 4n for n claimed weights and the cut
// command by 16 (then the next member fails its check, after the write). tf::dds::decode_cdr normalises a copy
// with slack and refuses both. And as a reader of this process receives them: libs/dds's
// guard in front of Cyclone's normaliser (tf/dds/xcdr2_guard.hpp) refuses both, lets
// valid big-endian XCDR2 and XCDR1 through, and keeps Cyclone's instances apart by key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <set>

#include "../support/child_process.hpp"
#include "../support/keep_all_qos.hpp"
#include "../support/paths.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/dds/raw.hpp"
#include "tf/dds/types.hpp"
#include "tf/dds/xcdr2_guard.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<std::byte> crafted(const std::vector<std::string>& shape_args) {
  const fs::path file = fs::temp_directory_path() / ("tf-xcdr2-shape-" + std::to_string(::getpid()) + ".cdr");
  std::vector<std::string> argv{tf::testing::binary_path("tests/hostile/xcdr2-attacker"), "--domain", "0", "--dump",
                                file.string()};
  argv.insert(argv.end(), shape_args.begin(), shape_args.end());
  tf::testing::ChildProcess attacker(argv);
  EXPECT_EQ(attacker.wait(std::chrono::seconds(30)), 0);
  std::ifstream in(file, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  fs::remove(file);
  std::vector<std::byte> cdr(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) cdr[i] = static_cast<std::byte>(bytes[i]);
  return cdr;
}

template <class T>
std::string refusal(const std::vector<std::byte>& cdr) {
  T sample{};
  try {
    tf::dds::decode_cdr(*tf::dds::TypeTraits<T>::descriptor(), cdr, &sample);
  } catch (const tf::dds::CdrError& e) {
    return e.what();
  }
  tf::dds::free_sample_contents(*tf::dds::TypeTraits<T>::descriptor(), &sample);
  return "";
}

}  // namespace

TEST(Xcdr2AttackShapes, TruncatedStateRunsPastThePayload) {
  const auto cdr = crafted({"--shape", "state"});
  ASSERT_GE(cdr.size(), 4u);
  EXPECT_EQ(cdr[1], std::byte{0x06});  // XCDR2, big endian
  EXPECT_NE(refusal<trustfly_VehicleState>(cdr).find("8-byte members run 5 bytes past the payload of 264 bytes"), std::string::npos)
      << refusal<trustfly_VehicleState>(cdr);
}

TEST(Xcdr2AttackShapes, SnapshotClaimingNDoublesInFourNBytesIsRefused) {
  const auto cdr = crafted({"--shape", "snapshot", "--weights", "4096"});
  ASSERT_GE(cdr.size(), 4u);
  EXPECT_EQ(cdr[1], std::byte{0x06});
  EXPECT_NE(refusal<trustfly_EsnWeightSnapshot>(cdr).find("payload of 16448 bytes is truncated or malformed"), std::string::npos)
      << refusal<trustfly_EsnWeightSnapshot>(cdr);
}

TEST(Xcdr2AttackShapes, CommandCutInItsRotorSpeedsIsRefused) {
  const auto cdr = crafted({"--shape", "command"});
  ASSERT_GE(cdr.size(), 4u);
  EXPECT_EQ(cdr[1], std::byte{0x06});
  EXPECT_NE(refusal<trustfly_ActuatorCommand>(cdr), "");
}

// RawWriter hands the bytes to Cyclone, which converts them to the writer's type through
// from_ser_iov (the guarded entry) before delivering them to the local reader: a refused
// sample fails the write instead of corrupting this process's heap.
TEST(Xcdr2Guard, LocalReaderRefusesBothShapesAndTakesValidBigEndianSamples) {
  tf::dds::Participant participant({tf::testing::test_domain_id(68), {}});
  ASSERT_TRUE(tf::dds::xcdr2_guard::installed());
  const auto qos = tf::testing::keep_all_no_deadline();
  tf::dds::Reader<trustfly_VehicleState> states(participant, tf::dds::topic_spec("state_measured"), qos);
  tf::dds::RawWriter state_writer(participant, tf::dds::topic_spec("state_measured"), qos);
  tf::dds::RawWriter snapshot_writer(participant, tf::dds::topic_spec("esn_weights"));
  tf::dds::RawWriter command_writer(participant, tf::dds::topic_spec("actuator_command"));

  const auto before = tf::dds::xcdr2_guard::refused();
  EXPECT_THROW(state_writer.write(crafted({"--shape", "state"}), 1), tf::dds::DdsError);
  EXPECT_THROW(snapshot_writer.write(crafted({"--shape", "snapshot", "--weights", "4096"}), 2), tf::dds::DdsError);
  EXPECT_THROW(command_writer.write(crafted({"--shape", "command"}), 2), tf::dds::DdsError);
  EXPECT_EQ(tf::dds::xcdr2_guard::refused(), before + 3);

  // Two vehicles (two instances of the keyed topic), XCDR2 and XCDR1, both big endian.
  const auto xcdr2 = crafted({"--shape", "state", "--form", "intact", "--vehicle", "3"});
  const auto xcdr1 = crafted({"--shape", "state", "--form", "intact-xcdr1", "--vehicle", "4"});
  ASSERT_EQ(xcdr2[1], std::byte{0x06});
  ASSERT_EQ(xcdr1[1], std::byte{0x00});
  state_writer.write(xcdr2, 3);
  state_writer.write(xcdr1, 4);
  state_writer.write(xcdr2, 5);
  EXPECT_EQ(tf::dds::xcdr2_guard::refused(), before + 3);

  std::vector<trustfly_VehicleState> got;
  std::set<dds_instance_handle_t> instances;
  for (int i = 0; i < 100 && got.size() < 3; ++i) {
    states.wait(std::chrono::milliseconds(50));
    states.take_each([&](const trustfly_VehicleState& s, const dds_sample_info_t& info) {
      got.push_back(s);
      instances.insert(info.instance_handle);
    });
  }
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].vehicle_id + got[1].vehicle_id + got[2].vehicle_id, 3u + 4u + 3u);
  for (const auto& s : got) {
    EXPECT_EQ(s.step, 7u);
    EXPECT_EQ(s.mass_kg, 1.25);
  }
  // One instance per vehicle: Cyclone still keys its instance map by vehicle_id.
  EXPECT_EQ(instances.size(), 2u);
}
