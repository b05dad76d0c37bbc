#pragma once
// The run description and the run-log writer live in libs/runlog (the one reader and
// writer of trustfly MCAP logs); these names keep the logger's calls unchanged.
#include "tf/runlog/description.hpp"
#include "tf/runlog/writer.hpp"
#include "tf/service/mcap_channels.hpp"
#include "tf/service/step_messages.hpp"

namespace tf::service {

using runlog::describe_run;
using runlog::kRunMetadataName;
using runlog::rebuild_scenario;
using runlog::run_description;
using runlog::RunDescription;
using runlog::RunLogWriter;
using runlog::sim_time_ns;
using runlog::to_metadata;

}  // namespace tf::service
