#pragma once
// Errors from the Cyclone C API become exceptions that carry the return-code text
// and what we were doing (usually the topic name).
#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace tf::dds {

class DdsError : public std::runtime_error {
 public:
  DdsError(dds_return_t code, const std::string& message);
  dds_return_t code() const noexcept { return code_; }

 private:
  dds_return_t code_;
};

/// Throws DdsError("<what>: <retcode text> (<code>)") when rc < 0; returns rc otherwise.
dds_return_t check(dds_return_t rc, std::string_view what);

}  // namespace tf::dds
