// libFuzzer target for what a trustfly service does with a sample's bytes from the wire,
// for every type of the topic table: the first input byte picks the topic, the rest is
// the CDR (encapsulation header + payload).
//  - decoding (tf::dds::decode_cdr: Cyclone's normaliser, then its reader) either
//    refuses with CdrError or yields a sample that encodes again without error;
//  - for EsnWeightSnapshot, the controller's check before decoding
//    (tf::bridge::check_snapshot_cdr) never accepts bytes the decoder refuses, and what it
//    accepts decodes to exactly the readout's weight count, which validate_snapshot then
//    judges without reading out of bounds;
//  - the wire-refusal counter parses any log text.
// Anything else (another exception, a sanitizer report) is a bug.
// Built by tests/fuzz/run-fuzz.sh with clang -fsanitize=fuzzer,address,undefined.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>
#include <string_view>

#include "tf/bridge/snapshot.hpp"
#include "tf/bridge/snapshot_cdr.hpp"
#include "tf/dds/cdr_codec.hpp"
#include "tf/dds/topic_table.hpp"
#include "tf/dds/types.hpp"
#include "tf/dds/wire_refusals.hpp"

namespace {

constexpr std::uint32_t kFeatures = 101;  // Table 5.1: 5 x 20 units + bias
constexpr std::uint32_t kOutputs = 6;

[[noreturn]] void bug(const char* what) {
  std::fprintf(stderr, "invariant broken: %s\n", what);
  std::abort();
}

// A decoded sample of any table type, freed on scope exit. Cyclone's decoder is not
// instrumented, so a write past the sample would go unseen by AddressSanitizer until it
// corrupted the heap much later: guard bytes after the sample catch it at once.
constexpr std::size_t kGuardBytes = 64;
constexpr unsigned char kGuardByte = 0xA5;

struct AnySample {
  explicit AnySample(const dds_topic_descriptor_t& d)
      : descriptor(d), storage(std::calloc(1, d.m_size + kGuardBytes)) {
    std::memset(static_cast<unsigned char*>(storage) + d.m_size, kGuardByte, kGuardBytes);
  }
  ~AnySample() {
    check_guard();
    if (decoded) tf::dds::free_sample_contents(descriptor, storage);
    std::free(storage);
  }
  void check_guard() const {
    const auto* guard = static_cast<const unsigned char*>(storage) + descriptor.m_size;
    for (std::size_t i = 0; i < kGuardBytes; ++i)
      if (guard[i] != kGuardByte) {
        std::fprintf(stderr, "invariant broken: %s decoded past its %u bytes (guard byte %zu)\n",
                     descriptor.m_typename, descriptor.m_size, i);
        std::abort();
      }
  }
  AnySample(const AnySample&) = delete;
  AnySample& operator=(const AnySample&) = delete;
  const dds_topic_descriptor_t& descriptor;
  void* storage;
  bool decoded = false;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto table = tf::dds::topic_table();
  const auto& spec = table[data[0] % table.size()];
  const dds_topic_descriptor_t* descriptor = tf::dds::descriptor_for_type(spec.type_name);
  if (descriptor == nullptr) bug("a table type without a descriptor");
  const std::span<const std::byte> cdr(reinterpret_cast<const std::byte*>(data + 1), size - 1);

  AnySample sample(*descriptor);
  try {
    tf::dds::decode_cdr(*descriptor, cdr, sample.storage);
    sample.decoded = true;
    sample.check_guard();
  } catch (const tf::dds::CdrError&) {
  }
  if (sample.decoded) {
    try {
      (void)tf::dds::encode_cdr(*descriptor, sample.storage);
    } catch (const tf::dds::CdrError&) {
      bug("a decoded sample does not encode again");
    }
  }

  if (spec.type_name == "trustfly::EsnWeightSnapshot") {
    const auto prefix = cdr.first(std::min(cdr.size(), tf::bridge::kSnapshotCdrPrefixBytes));
    const auto verdict = tf::bridge::check_snapshot_cdr(prefix, cdr.size(), kFeatures, kOutputs);
    if (verdict == tf::esn::SnapshotDecision::kAccept) {
      if (!sample.decoded) bug("the pre-decoding check accepts bytes the decoder refuses");
      const auto& m = *static_cast<const trustfly_EsnWeightSnapshot*>(sample.storage);
      if (m.readout_weights_rowmajor._length != kFeatures * kOutputs) bug("accepted with another weight count");
      tf::esn::LocalReadout local{m.reservoir_fingerprint, kFeatures, kOutputs, 0};
      (void)tf::esn::validate_snapshot(tf::bridge::snapshot_view(m), local, {}, {});
    }
  }

  (void)tf::dds::wire_refusals::count_message(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
