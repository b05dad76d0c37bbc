// The samples tests/hostile/xcdr2_attacker.cpp sends, as our own decoder sees them: big-
// endian XCDR2 (00 06) that Cyclone 0.10.2's normaliser byte-swaps past a reader's receive
// buffer (docs/trust.md, "Truncated XCDR2 doubles"): the cut state by 4 bytes (then it
// steps over on_ground, 5 in all), the snapshot by 4n for n claimed weights (then the
// next member fails its check, after the write). tf::dds::decode_cdr normalises a copy
// with slack and refuses both.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../support/child_process.hpp"
#include "../support/paths.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/types.hpp"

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
