#pragma once
// The exact trace, streamed a row per step as the run goes: the plant keeps no rows, so
// its memory does not grow with the run's length. Opened before the run so that a bad
// path fails before anything flies.
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "tf/sim/roles.hpp"
#include "tf/sim/summary.hpp"

namespace tf::plant {

class TraceStream {
 public:
  explicit TraceStream(const std::string& path) : path_(path) {
    if (path_.empty()) return;
    out_.rdbuf()->pubsetbuf(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    out_.open(path_);
    if (!out_) throw std::runtime_error("cannot open the trace file " + path_ + " for writing");
    sim::write_exact_trace_header(out_);
  }
  void write(const sim::StepRecord& row) {
    if (!path_.empty()) sim::write_exact_trace_row(out_, row);
  }
  void finish() {
    if (path_.empty()) return;
    out_.flush();
    if (!out_) throw std::runtime_error("cannot write the trace to " + path_);
    out_.close();
    spdlog::info("wrote the exact trace to {}", path_);
  }

 private:
  std::string path_;
  std::vector<char> buffer_ = std::vector<char>(1u << 16);
  std::ofstream out_;
};

/// The trace row of the plant's current state (its command and disturbance not yet known).
inline sim::StepRecord record_of(const sim::PlantRole& plant) {
  sim::StepRecord row = sim::make_step_record(plant.step(), plant.time_s(), plant.truth(), plant.measured(), {});
  row.rotor_speed_radps = plant.plant().rotor_speed_radps();
  row.true_mass_kg = plant.plant().mass_kg();
  return row;
}

}  // namespace tf::plant
