#pragma once
// Little-endian encoding and bounds-checked decoding of MCAP primitives. Internal.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tf::mcap::detail {

/// Appends MCAP primitives to a byte vector.
class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::byte>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(static_cast<std::byte>(v)); }
  void u16(std::uint16_t v) { put_le(v, 2); }
  void u32(std::uint32_t v) { put_le(v, 4); }
  void u64(std::uint64_t v) { put_le(v, 8); }
  void raw(std::span<const std::byte> bytes) { out_.insert(out_.end(), bytes.begin(), bytes.end()); }
  void string(std::string_view s);   ///< uint32 length + bytes
  void bytes32(std::span<const std::byte> bytes);  ///< uint32 length + bytes
  /// Writes a uint32 placeholder and returns its position, for lengths known later.
  std::size_t begin_length32() {
    const std::size_t at = out_.size();
    u32(0);
    return at;
  }
  void end_length32(std::size_t at);
  std::size_t begin_record(std::uint8_t opcode) {
    u8(opcode);
    const std::size_t at = out_.size();
    u64(0);
    return at;
  }
  void end_record(std::size_t at);
  std::size_t size() const { return out_.size(); }
  /// The bytes written from position `at` on (valid until the next write).
  std::span<const std::byte> since(std::size_t at) const { return std::span<const std::byte>(out_).subspan(at); }

 private:
  void put_le(std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out_.push_back(static_cast<std::byte>((v >> (8 * i)) & 0xFFu));
  }
  std::vector<std::byte>& out_;
};

/// Reads MCAP primitives from a byte range that starts at `base_offset` in `file`;
/// every overrun throws FormatError naming the absolute offset and what was being read.
/// The context is owned: callers pass temporaries such as opcode_name(...) (a view of one
/// outlived its string; found by the fuzz target, tests/mcap/fuzz-regressions).
class ByteCursor {
 public:
  ByteCursor(std::span<const std::byte> bytes, std::uint64_t base_offset, const std::string& file,
             std::string context)
      : bytes_(bytes), base_(base_offset), file_(&file), context_(std::move(context)) {}

  std::uint8_t u8(std::string_view field) { return static_cast<std::uint8_t>(le(1, field)); }
  std::uint16_t u16(std::string_view field) { return static_cast<std::uint16_t>(le(2, field)); }
  std::uint32_t u32(std::string_view field) { return static_cast<std::uint32_t>(le(4, field)); }
  std::uint64_t u64(std::string_view field) { return le(8, field); }
  std::string string(std::string_view field);
  std::span<const std::byte> bytes32(std::string_view field);
  std::span<const std::byte> bytes64(std::string_view field);
  std::span<const std::byte> take(std::uint64_t n, std::string_view field);
  std::span<const std::byte> rest() {
    auto r = bytes_.subspan(pos_);
    pos_ = bytes_.size();
    return r;
  }
  /// A cursor over a length-prefixed field just read (maps, arrays, chunk records).
  ByteCursor nested(std::span<const std::byte> field, std::string context) const {
    const auto base = base_ + static_cast<std::uint64_t>(field.data() - bytes_.data());
    return ByteCursor(field, base, *file_, std::move(context));
  }
  std::uint64_t remaining() const { return bytes_.size() - pos_; }
  bool at_end() const { return pos_ == bytes_.size(); }
  std::uint64_t offset() const { return base_ + pos_; }
  [[noreturn]] void fail(const std::string& problem) const;
  [[noreturn]] void fail_at(std::uint64_t offset, const std::string& problem) const;

 private:
  std::uint64_t le(std::size_t n, std::string_view field);
  std::span<const std::byte> bytes_;
  std::uint64_t base_;
  const std::string* file_;
  std::string context_;
  std::size_t pos_ = 0;
};

inline std::span<const std::byte> as_bytes(std::string_view s) {
  return {reinterpret_cast<const std::byte*>(s.data()), s.size()};
}

}  // namespace tf::mcap::detail
