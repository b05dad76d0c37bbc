#pragma once
// Which table topics the logger records: those whose DDS name matches the include
// regex (default: all) and not the exclude regex (default: none), ECMAScript syntax,
// matched against the whole name (e.g. --exclude 'trustfly/learner/.*').
#include <string>
#include <vector>

#include "tf/dds/topic_table.hpp"

namespace tf::logger {

std::vector<const dds::TopicSpec*> select_topics(const std::string& include_regex, const std::string& exclude_regex);

}  // namespace tf::logger
