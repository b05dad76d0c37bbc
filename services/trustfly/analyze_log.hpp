#pragma once
// `trustfly analyze`: the MCAP log decoded into the plain values of tf::analysis. Reads
// the channels by their DDS topic names (libs/dds topic table) and decodes each message
// with the CDR codec; other channels are ignored.
#include <filesystem>
#include <map>
#include <string>

#include "tf/analysis/flight_log.hpp"

namespace tf::cli {

struct DecodedLog {
  analysis::FlightLog flight;
  /// MCAP metadata records (name -> key -> value) are not read yet: libs/mcap's reader
  /// has no metadata API. The scenario comes from --scenario until it has.
  std::map<std::string, std::string> notes;
};

/// Throws std::runtime_error naming the file, topic and log sequence number of a message
/// that does not decode; missing topics are reported by the analysis steps that need them.
DecodedLog read_flight_log(const std::filesystem::path& file, std::uint32_t vehicle_id);

}  // namespace tf::cli
