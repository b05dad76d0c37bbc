#pragma once
// Every problem found in a file names the file and the byte offset where it is, so that
// `xxd -s OFFSET` shows it and a truncated file can be told from a corrupted one.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace tf::mcap {

class FormatError : public std::runtime_error {
 public:
  FormatError(const std::string& file, std::uint64_t offset, const std::string& problem)
      : std::runtime_error(file + ": offset " + std::to_string(offset) + ": " + problem),
        offset_(offset), problem_(problem) {}
  std::uint64_t offset() const noexcept { return offset_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::uint64_t offset_;
  std::string problem_;
};

}  // namespace tf::mcap
