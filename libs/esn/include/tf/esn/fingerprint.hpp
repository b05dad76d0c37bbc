#pragma once
// 64-bit FNV-1a hash over a canonical little-endian byte stream. Used for the reservoir
// fingerprint that the learner publishes and the controller checks, so it must give the
// same value on every run and every machine: no std::hash (implementation-defined), no
// pointer values, integers and IEEE-754 doubles serialised byte by byte, low byte first.
#include <bit>
#include <cstdint>
#include <string_view>

namespace tf::esn {

class Fnv1a64 {
 public:
  static constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ULL;
  static constexpr std::uint64_t kPrime = 0x100000001b3ULL;

  constexpr void add_byte(std::uint8_t byte) {
    state_ ^= byte;
    state_ *= kPrime;
  }
  constexpr void add_bytes(std::string_view bytes) {
    for (const char c : bytes) {
      add_byte(static_cast<std::uint8_t>(c));
    }
  }
  /// 8 bytes, least significant first (independent of the host byte order).
  constexpr void add_u64(std::uint64_t value) {
    for (int i = 0; i < 8; ++i) {
      add_byte(static_cast<std::uint8_t>(value >> (8 * i)));
    }
  }
  constexpr void add_i64(std::int64_t value) { add_u64(static_cast<std::uint64_t>(value)); }
  /// The IEEE-754 bit pattern, so -0.0 and 0.0 (and every last bit) hash differently.
  constexpr void add_f64(double value) { add_u64(std::bit_cast<std::uint64_t>(value)); }

  constexpr std::uint64_t value() const { return state_; }

 private:
  std::uint64_t state_ = kOffsetBasis;
};

}  // namespace tf::esn
