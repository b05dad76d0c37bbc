#include "tf/dds/vehicle_scope.hpp"

namespace tf::dds {

bool is_per_vehicle(const TopicSpec& spec) { return spec.id != "heartbeat"; }

std::string foreign_vehicle_note(std::uint64_t dropped) {
  if (dropped == 0) return "";
  return "; " + std::to_string(dropped) + " samples of other vehicles dropped";
}

bool ScopedFilter::inner_accepts(const void* sample, const dds_sample_info_t* info) const {
  switch (inner.mode) {
    case DDS_TOPIC_FILTER_NONE:
      return true;
    case DDS_TOPIC_FILTER_SAMPLE:
      return inner.f.sample(sample);
    case DDS_TOPIC_FILTER_SAMPLE_ARG:
      return inner.f.sample_arg(sample, inner.arg);
    case DDS_TOPIC_FILTER_SAMPLEINFO_ARG:
      return inner.f.sampleinfo_arg(info, inner.arg);
    case DDS_TOPIC_FILTER_SAMPLE_SAMPLEINFO_ARG:
      return inner.f.sample_sampleinfo_arg(sample, info, inner.arg);
  }
  return true;
}

}  // namespace tf::dds
