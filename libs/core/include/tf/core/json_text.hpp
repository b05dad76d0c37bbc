#pragma once
// The one way every `--json` output (and JSON file) of trustfly is written: nlohmann-json
// does the escaping (quotes, backslashes and every control character), ordered_json
// keeps the keys in the order the code adds them, and non-finite numbers become null.
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace tf::core {

using Json = nlohmann::ordered_json;

/// `value` indented by two spaces, with a final newline. Bytes that are not UTF-8 (file
/// names are bytes) become U+FFFD instead of failing the output.
std::string json_text(const Json& value);

}  // namespace tf::core
