#include "tf/dds/cdr_codec.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>
#include <dds/ddsi/q_protocol.h>

#include <bit>
#include <cstdint>
#include <cstring>

#include "normaliser_slack.hpp"

namespace tf::dds {
namespace {

// RTPS encapsulation identifiers (DDS-XTypes 7.6.3.1.2) that a @final type can carry.
constexpr std::uint8_t kCdrBigEndian = 0x00;
constexpr std::uint8_t kCdrLittleEndian = 0x01;
constexpr std::uint8_t kCdr2BigEndian = 0x06;
constexpr std::uint8_t kCdr2LittleEndian = 0x07;
constexpr std::size_t kHeaderBytes = 4;

std::string type_name(const dds_topic_descriptor_t& descriptor) {
  return descriptor.m_typename != nullptr ? descriptor.m_typename : "?";
}

struct Encapsulation {
  bool big_endian;
  std::uint32_t xcdr_version;
};

Encapsulation parse_header(const dds_topic_descriptor_t& descriptor, std::span<const std::byte> cdr) {
  if (cdr.size() < kHeaderBytes)
    throw CdrError("CDR of " + type_name(descriptor) + ": " + std::to_string(cdr.size()) +
                   " bytes, shorter than the 4-byte encapsulation header");
  const auto id_high = std::to_integer<std::uint8_t>(cdr[0]);
  const auto id_low = std::to_integer<std::uint8_t>(cdr[1]);
  if (id_high != 0)
    throw CdrError("CDR of " + type_name(descriptor) + ": unknown encapsulation identifier 0x" +
                   std::to_string(id_high) + "..");
  switch (id_low) {
    case kCdrBigEndian: return {true, CDR_ENC_VERSION_1};
    case kCdrLittleEndian: return {false, CDR_ENC_VERSION_1};
    case kCdr2BigEndian: return {true, CDR_ENC_VERSION_2};
    case kCdr2LittleEndian: return {false, CDR_ENC_VERSION_2};
    default:
      throw CdrError("CDR of " + type_name(descriptor) + ": encapsulation identifier " +
                     std::to_string(id_low) + " is not plain CDR or XCDR2 (the type is @final)");
  }
}

constexpr bool host_is_big_endian() { return std::endian::native == std::endian::big; }

}  // namespace

void decode_cdr(const dds_topic_descriptor_t& descriptor, std::span<const std::byte> cdr, void* sample) {
  const Encapsulation encapsulation = parse_header(descriptor, cdr);
  // The low two bits of the options field count the padding appended to the payload.
  const std::size_t padding = std::to_integer<std::uint8_t>(cdr[3]) & 0x3U;
  if (cdr.size() - kHeaderBytes < padding)
    throw CdrError("CDR of " + type_name(descriptor) + ": padding larger than the payload");
  const std::size_t payload_bytes = cdr.size() - kHeaderBytes - padding;
  if (payload_bytes > UINT32_MAX) throw CdrError("CDR of " + type_name(descriptor) + ": payload over 4 GiB");
  // Every trustfly type starts with its 4-byte vehicle_id: an empty payload is truncated
  // (and the normaliser must not be handed an empty buffer).
  if (payload_bytes == 0) throw CdrError("CDR of " + type_name(descriptor) + ": empty payload");

  // The normaliser byte-swaps in place and checks every length against the buffer, so
  // it works on a private copy; a failure means truncated or inconsistent data. The copy
  // carries the slack its XCDR2 overrun can reach (normaliser_slack.hpp; found by
  // tests/fuzz/wire_decode_fuzz), and a normalised length past the payload refuses the
  // sample.
  std::vector<char> payload(normaliser_copy_bytes(payload_bytes));
  std::memcpy(payload.data(), cdr.data() + kHeaderBytes, payload_bytes);
  std::uint32_t consumed = 0;
  const bool swap = encapsulation.big_endian != host_is_big_endian();
  if (dds_stream_normalize_data(payload.data(), &consumed, static_cast<std::uint32_t>(payload_bytes), swap,
                                encapsulation.xcdr_version, descriptor.m_ops) == nullptr)
    throw CdrError("CDR of " + type_name(descriptor) + ": payload of " + std::to_string(payload_bytes) +
                   " bytes is truncated or malformed" +
                   (consumed <= payload_bytes
                        ? " (invalid at or before byte " + std::to_string(consumed + kHeaderBytes) + ")"
                        : std::string{}));
  if (consumed > payload_bytes)
    throw CdrError("CDR of " + type_name(descriptor) + ": 8-byte members run " +
                   std::to_string(consumed - payload_bytes) + " bytes past the payload of " +
                   std::to_string(payload_bytes) + " bytes (truncated XCDR2)");

  std::memset(sample, 0, descriptor.m_size);
  dds_istream_t stream;
  dds_istream_init(&stream, static_cast<std::uint32_t>(payload_bytes), payload.data(), encapsulation.xcdr_version);
  dds_stream_read(&stream, static_cast<char*>(sample), descriptor.m_ops);
  dds_istream_fini(&stream);
}

std::vector<std::byte> encode_cdr(const dds_topic_descriptor_t& descriptor, const void* sample) {
  const std::uint16_t xcdr_version = dds_stream_minimum_xcdr_version(descriptor.m_ops);
  dds_ostreamLE_t stream;
  dds_ostreamLE_init(&stream, 0, xcdr_version);
  if (dds_stream_writeLE(&stream, static_cast<const char*>(sample), descriptor.m_ops) == nullptr) {
    dds_ostreamLE_fini(&stream);
    throw CdrError("CDR of " + type_name(descriptor) + ": sample cannot be serialised (a bound is exceeded)");
  }
  const std::size_t payload_bytes = stream.x.m_index;
  const std::size_t padding = (4 - payload_bytes % 4) % 4;
  std::vector<std::byte> cdr(kHeaderBytes + payload_bytes + padding, std::byte{0});
  cdr[1] = std::byte{xcdr_version == CDR_ENC_VERSION_2 ? kCdr2LittleEndian : kCdrLittleEndian};
  cdr[3] = std::byte{static_cast<std::uint8_t>(padding)};
  if (payload_bytes > 0) std::memcpy(cdr.data() + kHeaderBytes, stream.x.m_buffer, payload_bytes);
  dds_ostreamLE_fini(&stream);
  return cdr;
}

void free_sample_contents(const dds_topic_descriptor_t& descriptor, void* sample) {
  dds_stream_free_sample(sample, descriptor.m_ops);
}

}  // namespace tf::dds
