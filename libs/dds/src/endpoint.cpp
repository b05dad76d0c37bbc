#include "tf/dds/endpoint.hpp"

#include <string>

namespace tf::dds {

void check_topic_type(const TopicSpec& spec, std::string_view scoped_type_name) {
  if (spec.type_name != scoped_type_name) {
    throw std::invalid_argument("topic '" + std::string(spec.name) + "' carries " +
                                std::string(spec.type_name) + ", not " + std::string(scoped_type_name));
  }
}

std::vector<CompatibilityWarning> EndpointBase::compatibility_warnings() const {
  std::vector<CompatibilityWarning> mine;
  if (watch_ == nullptr) return mine;
  for (auto& w : watch_->warnings())
    if (w.topic == spec_->name) mine.push_back(std::move(w));
  return mine;
}

Entity create_topic(const Participant& participant, const TopicSpec& spec,
                    const dds_topic_descriptor_t* descriptor) {
  const std::string name(spec.name);
  return Entity(check(dds_create_topic(participant.handle(), descriptor, name.c_str(), nullptr, nullptr),
                      "creating topic '" + name + "'"));
}

}  // namespace tf::dds
