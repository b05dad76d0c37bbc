#include "topic_filter.hpp"

#include <regex>
#include <stdexcept>

namespace tf::logger {
namespace {
std::regex compile(const std::string& pattern, const char* option) {
  try {
    return std::regex(pattern, std::regex::ECMAScript);
  } catch (const std::regex_error& e) {
    throw std::invalid_argument(std::string(option) + ": '" + pattern + "' is not a valid regular expression: " + e.what());
  }
}
}  // namespace

std::vector<const dds::TopicSpec*> select_topics(const std::string& include_regex, const std::string& exclude_regex) {
  const std::regex include = compile(include_regex.empty() ? ".*" : include_regex, "--include");
  const bool has_exclude = !exclude_regex.empty();
  const std::regex exclude = compile(has_exclude ? exclude_regex : "$^", "--exclude");
  std::vector<const dds::TopicSpec*> selected;
  for (const auto& spec : dds::topic_table()) {
    const std::string name(spec.name);
    if (std::regex_match(name, include) && !(has_exclude && std::regex_match(name, exclude))) selected.push_back(&spec);
  }
  if (selected.empty())
    throw std::invalid_argument("--include '" + include_regex + "' / --exclude '" + exclude_regex +
                                "' select no topic; `trustfly topics` lists them");
  return selected;
}

}  // namespace tf::logger
