#pragma once
// How trustfly topics become MCAP channels lives in libs/runlog (channels.hpp); these
// names keep the logger's calls unchanged.
#include "tf/runlog/channels.hpp"

namespace tf::service {

using runlog::channel_metadata;
using runlog::TopicChannels;

}  // namespace tf::service
