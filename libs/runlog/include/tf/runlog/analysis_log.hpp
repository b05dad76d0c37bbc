#pragma once
// A run log as the plain values of tf::analysis (`trustfly analyze`): the measured
// states, the ESN weight snapshots and the disturbance samples of one vehicle, read by
// read_run_log.
#include <cstdint>
#include <filesystem>

#include "tf/analysis/flight_log.hpp"
#include "tf/runlog/reader.hpp"

namespace tf::runlog {

/// Sorted and checked (analysis::FlightLog::sort_and_check); missing topics are
/// reported by the analysis steps that need them.
analysis::FlightLog analysis_log(const LoggedRun& run);

/// read_run_log of `vehicle_id`, then analysis_log.
analysis::FlightLog read_analysis_log(const std::filesystem::path& file, std::uint32_t vehicle_id);

}  // namespace tf::runlog
