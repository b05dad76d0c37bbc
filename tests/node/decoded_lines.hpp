#pragma once
// The lines read_mcap.mjs and live_view.mjs print: "MSG <topic> <sequence> <time> <time>
// <path=value;...>" per decoded message, and "SUMMARY ..." at the end.
#include <cstdint>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace tf::testing {

/// One decoded message: topic, sequence, both times and its flattened fields (path -> text).
struct Decoded {
  std::string topic;
  std::uint64_t sequence = 0;
  std::string time_a, time_b;  ///< log/publish time (MCAP) or receipt/frame time (live)
  std::string fields_text;     ///< the fields exactly as printed
  std::map<std::string, std::string> fields;
};

inline std::vector<Decoded> parse_decoded_lines(const std::string& text, std::string& summary) {
  std::vector<Decoded> out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("SUMMARY ", 0) == 0) summary = line;
    if (line.rfind("MSG ", 0) != 0) continue;
    std::istringstream words(line.substr(4));
    Decoded d;
    words >> d.topic >> d.sequence >> d.time_a >> d.time_b;
    std::getline(words >> std::ws, d.fields_text);
    std::istringstream parts(d.fields_text);
    std::string part;
    while (std::getline(parts, part, ';')) {
      const auto eq = part.find('=');
      if (eq != std::string::npos) d.fields[part.substr(0, eq)] = part.substr(eq + 1);
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace tf::testing
