// The CDR codec against Cyclone itself: for every topic type, encode() gives the very
// bytes a Cyclone writer puts on the wire, decode() gives back every field exactly, and
// truncated or corrupted bytes are refused with an error instead of being read.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <string>

#include "../support/keep_all_qos.hpp"
#include "sample_fields.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/endpoint.hpp"
#include "tf/dds/raw.hpp"
#include "tf/dds/type_dispatch.hpp"

namespace tfd = tf::dds;
using namespace std::chrono_literals;

namespace {

template <class T>
struct OwnedSample {
  T value{};
  ~OwnedSample() { tfd::free_sample_contents(*tfd::TypeTraits<T>::descriptor(), &value); }
};

template <class T>
void fill(OwnedSample<T>& sample, std::uint64_t seed) {
  tfd::testing::Filler filler(seed);
  tfd::testing::for_each_field(sample.value, sample.value, filler);
}

template <class T>
std::string first_mismatch(const T& a, const T& b) {
  tfd::testing::Comparer comparer;
  tfd::testing::for_each_field(const_cast<T&>(a), const_cast<T&>(b), comparer);
  return comparer.mismatch();
}

using tf::testing::keep_all_no_deadline;

}  // namespace

TEST(CdrCodec, EveryTopicTypeRoundTripsEveryField) {
  for (const tfd::TopicSpec& spec : tfd::topic_table()) {
    tfd::dispatch_by_type(spec.type_name, [&](auto tag) {
      using T = typename decltype(tag)::type;
      for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        OwnedSample<T> sent;
        fill(sent, seed);
        const std::vector<std::byte> cdr = tfd::encode(sent.value);
        const auto got = tfd::decode<T>(cdr);
        EXPECT_EQ(first_mismatch(sent.value, got.get()), "") << spec.type_name << " seed " << seed;
      }
    });
  }
}

TEST(CdrCodec, EncodeGivesTheBytesCycloneWrites) {
  tfd::Participant participant({179, {}});
  for (const tfd::TopicSpec& spec : tfd::topic_table()) {
    tfd::dispatch_by_type(spec.type_name, [&](auto tag) {
      using T = typename decltype(tag)::type;
      tfd::RawReader raw_reader(participant, spec, keep_all_no_deadline());
      tfd::Writer<T> writer(participant, spec, keep_all_no_deadline());
      ASSERT_TRUE(writer.wait_for_readers(1, 10s)) << spec.name;
      OwnedSample<T> sent;
      fill(sent, 7);
      writer.write(sent.value);
      ASSERT_TRUE(raw_reader.wait(10s)) << spec.name;
      std::size_t compared = 0;
      raw_reader.take_each([&](const tfd::RawSample& raw) {
        const std::vector<std::byte> encoded = tfd::encode(sent.value);
        ASSERT_EQ(raw.cdr.size(), encoded.size()) << spec.name;
        EXPECT_EQ(std::memcmp(raw.cdr.data(), encoded.data(), encoded.size()), 0) << spec.name;
        EXPECT_EQ(first_mismatch(sent.value, tfd::decode<T>(raw.cdr).get()), "") << spec.name;
        ++compared;
      });
      EXPECT_EQ(compared, 1u) << spec.name;
    });
  }
}

TEST(CdrCodec, TruncatedBytesAreRefused) {
  OwnedSample<trustfly_EsnWeightSnapshot> sent;
  fill(sent, 3);
  sent.value.readout_weights_rowmajor._length = 50;  // the filler bounds it at 199
  const std::vector<std::byte> cdr = tfd::encode(sent.value);
  for (std::size_t keep : {std::size_t{0}, std::size_t{3}, std::size_t{4}, std::size_t{40}, cdr.size() - 8}) {
    std::vector<std::byte> truncated(cdr.begin(), cdr.begin() + static_cast<std::ptrdiff_t>(keep));
    EXPECT_THROW(tfd::decode<trustfly_EsnWeightSnapshot>(truncated), tfd::CdrError) << "kept " << keep;
  }
  // The header's padding bits claim the only payload bytes (found by wire_decode_fuzz).
  const std::vector<std::byte> padded_away = {std::byte{0x00}, std::byte{0x01}, std::byte{0x00}, std::byte{0x02},
                                              std::byte{0x01}, std::byte{0x00}};
  EXPECT_THROW(tfd::decode<trustfly_EsnWeightSnapshot>(padded_away), tfd::CdrError);
}

TEST(CdrCodec, UnknownEncapsulationAndOversizedSequenceAreRefused) {
  OwnedSample<trustfly_DisturbanceWrench> sent;
  fill(sent, 5);
  std::vector<std::byte> cdr = tfd::encode(sent.value);
  std::vector<std::byte> mutable_encapsulation = cdr;
  mutable_encapsulation[1] = std::byte{0x03};  // PL_CDR_LE: not how a @final type travels
  EXPECT_THROW(tfd::decode<trustfly_DisturbanceWrench>(mutable_encapsulation), tfd::CdrError);

  // components is sequence<WrenchComponent, 8>: claim 9 elements.
  sent.value.components._length = 8;
  cdr = tfd::encode(sent.value);
  bool patched = false;
  for (std::size_t offset = 4; offset + 4 <= cdr.size(); offset += 4) {
    std::uint32_t word = 0;
    std::memcpy(&word, cdr.data() + offset, 4);
    if (word == 8U) {
      const std::uint32_t nine = 9U;
      std::vector<std::byte> oversized = cdr;
      std::memcpy(oversized.data() + offset, &nine, 4);
      // Only the length word of the sequence makes the whole record invalid; other
      // 8s (if any) may decode fine, so require at least one refusal.
      try {
        (void)tfd::decode<trustfly_DisturbanceWrench>(oversized);
      } catch (const tfd::CdrError&) {
        patched = true;
      }
    }
  }
  EXPECT_TRUE(patched);
}

// Cyclone 0.10.2's normaliser checks an XCDR2 double (4-byte aligned there) for 4 bytes
// and a sequence of n for 4n, yet swaps and steps over 8 and 8n: big-endian, it wrote past
// the payload (heap corruption before the fix); little-endian, the reader then read past
// it (found by wire_decode_fuzz). Both byte orders, both shapes, must be refused.
namespace {

struct Xcdr2Snapshot {
  bool big_endian;
  std::vector<std::byte> cdr;
  explicit Xcdr2Snapshot(bool be)
      : big_endian(be), cdr{std::byte{0x00}, std::byte{be ? std::uint8_t{0x06} : std::uint8_t{0x07}}, std::byte{0x00},
                            std::byte{0x00}} {}
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i)
      cdr.push_back(static_cast<std::byte>((v >> (big_endian ? 8 * (3 - i) : 8 * i)) & 0xFFU));
  }
  void header_fields() {
    u32(1);                                        // vehicle_id
    for (int word = 0; word < 12; ++word) u32(0);  // step .. reservoir_fingerprint: six 8-byte fields
    u32(20);                                       // feature_count
    u32(5);                                        // output_count
  }
};

}  // namespace

TEST(CdrCodec, TruncatedXcdr2DoublesAreRefusedInBothByteOrders) {
  for (const bool big_endian : {true, false}) {
    const char* order = big_endian ? "big-endian" : "little-endian";
    Xcdr2Snapshot sequence_short(big_endian);  // n doubles claimed, 4n bytes given
    sequence_short.header_fields();
    sequence_short.u32(100);
    for (int k = 0; k < 100; ++k) sequence_short.u32(0x3FF00000U);
    EXPECT_THROW((void)tfd::decode<trustfly_EsnWeightSnapshot>(sequence_short.cdr), tfd::CdrError) << order;

    Xcdr2Snapshot last_double_short(big_endian);  // a complete sample but for train_time_s's last 4 bytes
    last_double_short.header_fields();
    last_double_short.u32(0);                                    // no weights
    last_double_short.u32(7);                                    // window_samples
    for (int word = 0; word < 4; ++word) last_double_short.u32(0);  // train_residual_rms, condition_number
    last_double_short.u32(0x3FF00000U);                          // half of train_time_s
    try {
      (void)tfd::decode<trustfly_EsnWeightSnapshot>(last_double_short.cdr);
      ADD_FAILURE() << order << " XCDR2 with 4 of a last double's 8 bytes was decoded";
    } catch (const tfd::CdrError& e) {
      EXPECT_NE(std::string(e.what()).find("past the payload"), std::string::npos) << e.what();
    }
  }
}
