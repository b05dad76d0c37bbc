#include "tf/core/json_text.hpp"

#include <nlohmann/json.hpp>

namespace tf::core {

std::string json_text(const Json& value) {
  return value.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace tf::core
