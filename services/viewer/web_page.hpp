#pragma once
// The browser page (web/index.html), built into the binary: served at GET /.
#include <map>
#include <string>

#include "tf/foxglove_ws/server.hpp"

namespace tf::viewer {
std::map<std::string, foxglove_ws::HttpFile> web_files();
}  // namespace tf::viewer
