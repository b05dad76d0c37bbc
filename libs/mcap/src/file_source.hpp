#pragma once
// Positioned reads from a file with errors that name the offset. Internal.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace tf::mcap::detail {

class FileSource {
 public:
  explicit FileSource(const std::filesystem::path& path);
  ~FileSource();
  FileSource(const FileSource&) = delete;
  FileSource& operator=(const FileSource&) = delete;

  std::uint64_t size() const noexcept { return size_; }
  const std::string& name() const noexcept { return name_; }
  /// Reads exactly n bytes at offset into out (resized); throws FormatError when the file
  /// ends first, naming `what` (e.g. "Chunk record content").
  void read(std::uint64_t offset, std::uint64_t n, std::vector<std::byte>& out, const std::string& what) const;
  /// Checks the 8-byte magic at `offset`; throws FormatError describing empty, short and
  /// foreign files.
  void expect_magic(std::uint64_t offset, const char* where) const;

 private:
  std::string name_;
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0;
};

}  // namespace tf::mcap::detail
