#pragma once
// Little-endian byte writer and checked reader for the versioned model files (the FNN
// baseline's, libs/fnn, and the frozen ESN readout's, libs/esn), and the FNV-1a 64
// checksum they end with. One copy, so both files fail the same way: every read names
// the source, the field and its byte offset, through the caller's exception type.
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace tf::params {

static_assert(std::endian::native == std::endian::little, "the model codecs assume a little-endian host");

inline std::uint64_t fnv1a64(const std::byte* data, std::size_t size) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<std::uint64_t>(data[i]);
    h *= 0x100000001b3ULL;
  }
  return h;
}

class ByteWriter {
 public:
  template <class T>
  void put(T value) {
    const auto* p = reinterpret_cast<const std::byte*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  /// u32 length, then the bytes.
  void put_string(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    const auto* p = reinterpret_cast<const std::byte*>(s.data());
    bytes.insert(bytes.end(), p, p + s.size());
  }
  /// The FNV-1a 64 of every byte so far, appended.
  void put_checksum() { put(fnv1a64(bytes.data(), bytes.size())); }
  std::vector<std::byte> bytes;
};

/// Error: an exception type constructible from a std::string.
template <class Error>
class ByteReader {
 public:
  ByteReader(const std::vector<std::byte>& bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what, std::size_t at) const {
    std::ostringstream s;
    s << source_ << ": offset " << at << ": " << field << ": " << what;
    throw Error(s.str());
  }
  template <class T>
  T get(const std::string& field) {
    if (bytes_.size() - pos_ < sizeof(T)) {
      fail(field, "file ends (" + std::to_string(bytes_.size()) + " bytes) before this field", pos_);
    }
    T value;
    std::memcpy(&value, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  std::uint32_t get_count(const std::string& field, std::uint32_t lo, std::uint32_t hi) {
    const std::size_t at = pos_;
    const auto v = get<std::uint32_t>(field);
    if (v < lo || v > hi) {
      fail(field, "expected " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + std::to_string(v), at);
    }
    return v;
  }
  double get_finite(const std::string& field) {
    const std::size_t at = pos_;
    const auto v = get<double>(field);
    if (!std::isfinite(v)) fail(field, "expected a finite value, got " + std::to_string(v), at);
    return v;
  }
  std::string get_string(const std::string& field, std::uint32_t max_length) {
    const std::uint32_t n = get_count(field + " length", 0, max_length);
    if (bytes_.size() - pos_ < n) fail(field, "file ends inside the text", pos_);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  /// Reads 8 magic bytes; `what` describes the expected file in the error.
  void expect_magic(const char (&magic)[8], const std::string& what) {
    char got[8];
    for (char& c : got) c = get<char>("magic");
    if (std::memcmp(got, magic, 8) != 0) fail("magic", "not " + what + " (expected \"" + std::string(magic, 8) + "\")", 0);
  }
  /// The stored checksum equals the FNV-1a 64 of everything before it, and nothing follows.
  void expect_checksum_and_end() {
    const std::size_t checksum_at = pos_;
    const std::uint64_t expected = fnv1a64(bytes_.data(), checksum_at);
    const auto stored = get<std::uint64_t>("checksum");
    if (stored != expected) fail("checksum", "does not match the contents (file damaged)", checksum_at);
    if (pos_ != bytes_.size()) {
      fail("end of file", std::to_string(bytes_.size() - pos_) + " unexpected trailing bytes", pos_);
    }
  }
  std::size_t pos() const { return pos_; }
  std::size_t size() const { return bytes_.size(); }
  const std::byte* data() const { return bytes_.data(); }

 private:
  const std::vector<std::byte>& bytes_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

/// The whole file; `what` names it in the error ("the model file").
template <class Error>
std::vector<std::byte> read_file_bytes(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open " + what);
  std::vector<char> raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::byte> bytes(raw.size());
  if (!raw.empty()) std::memcpy(bytes.data(), raw.data(), raw.size());
  return bytes;
}

template <class Error>
void write_file_bytes(const std::string& path, const std::vector<std::byte>& bytes, const std::string& what) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw Error(path + ": cannot write " + what);
}

}  // namespace tf::params
