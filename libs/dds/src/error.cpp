#include "tf/dds/error.hpp"

#include <string>

namespace tf::dds {

DdsError::DdsError(dds_return_t code, const std::string& message)
    : std::runtime_error(message), code_(code) {}

dds_return_t check(dds_return_t rc, std::string_view what) {
  if (rc >= 0) return rc;
  std::string message(what);
  message += ": ";
  message += dds_strretcode(rc);
  message += " (" + std::to_string(rc) + ")";
  throw DdsError(rc, message);
}

}  // namespace tf::dds
