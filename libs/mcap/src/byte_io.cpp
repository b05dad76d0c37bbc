#include "byte_io.hpp"

#include <limits>
#include <stdexcept>

#include "tf/mcap/error.hpp"

namespace tf::mcap::detail {

void ByteWriter::string(std::string_view s) { bytes32(as_bytes(s)); }

void ByteWriter::bytes32(std::span<const std::byte> bytes) {
  if (bytes.size() > std::numeric_limits<std::uint32_t>::max())
    throw std::length_error("MCAP: a string or byte field is longer than 4 GiB");
  u32(static_cast<std::uint32_t>(bytes.size()));
  raw(bytes);
}

void ByteWriter::end_length32(std::size_t at) {
  const std::uint64_t n = out_.size() - at - 4;
  if (n > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("MCAP: a map or array is longer than 4 GiB");
  for (int i = 0; i < 4; ++i) out_[at + static_cast<std::size_t>(i)] = static_cast<std::byte>((n >> (8 * i)) & 0xFFu);
}

void ByteWriter::end_record(std::size_t at) {
  const std::uint64_t n = out_.size() - at - 8;
  for (int i = 0; i < 8; ++i) out_[at + static_cast<std::size_t>(i)] = static_cast<std::byte>((n >> (8 * i)) & 0xFFu);
}

std::uint64_t ByteCursor::le(std::size_t n, std::string_view field) {
  if (remaining() < n) {
    fail(std::string(context_) + ": field '" + std::string(field) + "' needs " + std::to_string(n) +
         " bytes but only " + std::to_string(remaining()) + " remain in the record");
  }
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(bytes_[pos_ + i]) << (8 * i);
  pos_ += n;
  return v;
}

std::span<const std::byte> ByteCursor::take(std::uint64_t n, std::string_view field) {
  if (remaining() < n) {
    fail(std::string(context_) + ": field '" + std::string(field) + "' declares " + std::to_string(n) +
         " bytes but only " + std::to_string(remaining()) + " remain in the record");
  }
  auto r = bytes_.subspan(pos_, static_cast<std::size_t>(n));
  pos_ += static_cast<std::size_t>(n);
  return r;
}

std::string ByteCursor::string(std::string_view field) {
  const auto b = bytes32(field);
  return {reinterpret_cast<const char*>(b.data()), b.size()};
}

std::span<const std::byte> ByteCursor::bytes32(std::string_view field) {
  const std::uint64_t at = offset();
  const std::uint32_t n = u32(field);
  if (remaining() < n) {
    fail_at(at, std::string(context_) + ": field '" + std::string(field) + "' declares " + std::to_string(n) +
                    " bytes but only " + std::to_string(remaining()) + " remain in the record");
  }
  return take(n, field);
}

std::span<const std::byte> ByteCursor::bytes64(std::string_view field) {
  const std::uint64_t at = offset();
  const std::uint64_t n = u64(field);
  if (remaining() < n) {
    fail_at(at, std::string(context_) + ": field '" + std::string(field) + "' declares " + std::to_string(n) +
                    " bytes but only " + std::to_string(remaining()) + " remain in the record");
  }
  return take(n, field);
}

void ByteCursor::fail(const std::string& problem) const { throw FormatError(*file_, offset(), problem); }
void ByteCursor::fail_at(std::uint64_t offset, const std::string& problem) const {
  throw FormatError(*file_, offset, problem);
}

}  // namespace tf::mcap::detail
