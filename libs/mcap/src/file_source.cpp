#include "file_source.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "tf/mcap/error.hpp"
#include "tf/mcap/records.hpp"

namespace tf::mcap::detail {

FileSource::FileSource(const std::filesystem::path& path) : name_(path.string()) {
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) throw std::runtime_error(name_ + ": cannot open: " + std::strerror(errno));
  std::error_code ec;
  size_ = std::filesystem::file_size(path, ec);
  if (ec) {
    std::fclose(file_);
    throw std::runtime_error(name_ + ": cannot read the size: " + ec.message());
  }
}

FileSource::~FileSource() {
  if (file_ != nullptr) std::fclose(file_);
}

void FileSource::read(std::uint64_t offset, std::uint64_t n, std::vector<std::byte>& out,
                      const std::string& what) const {
  if (offset > size_ || n > size_ - offset) {
    const std::uint64_t available = offset > size_ ? 0 : size_ - offset;
    throw FormatError(name_, offset,
                      "truncated: " + what + " needs " + std::to_string(n) + " bytes but the file ends after " +
                          std::to_string(available) + " (file size " + std::to_string(size_) + ")");
  }
  out.resize(static_cast<std::size_t>(n));
  if (n == 0) return;
  if (std::fseek(file_, static_cast<long>(offset), SEEK_SET) != 0 ||
      std::fread(out.data(), 1, out.size(), file_) != out.size()) {
    throw std::runtime_error(name_ + ": read of " + std::to_string(n) + " bytes at offset " + std::to_string(offset) +
                             " failed: " + std::strerror(errno));
  }
}

void FileSource::expect_magic(std::uint64_t offset, const char* where) const {
  if (size_ == 0) {
    throw FormatError(name_, 0, "the file is empty (0 bytes); an MCAP file starts with the 8-byte magic 89 4d 43 41 50 30 0d 0a");
  }
  if (size_ < kMagic.size() * 2) {
    throw FormatError(name_, offset < size_ ? offset : size_,
                      "truncated: the file is " + std::to_string(size_) +
                          " bytes, too short for the opening and closing 8-byte MCAP magic");
  }
  std::vector<std::byte> bytes;
  read(offset, kMagic.size(), bytes, std::string(where) + " magic");
  if (std::memcmp(bytes.data(), kMagic.data(), kMagic.size()) != 0) {
    char found[3 * 8 + 1] = {};
    for (std::size_t i = 0; i < 8; ++i)
      std::snprintf(found + 3 * i, 4, "%02x ", static_cast<unsigned>(bytes[i]));
    found[3 * 8 - 1] = '\0';
    throw FormatError(name_, offset,
                      std::string(where) + " magic is not MCAP's (expected 89 4d 43 41 50 30 0d 0a, found " + found +
                          ")" + (offset > 0 ? "; the file is truncated or was not closed (try `trustfly log recover`)" : ""));
  }
}

}  // namespace tf::mcap::detail
