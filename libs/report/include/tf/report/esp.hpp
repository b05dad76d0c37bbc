#pragma once
// ESP index per layer (thesis 5.13) of the reservoir a logged run flew with: the
// reservoir is rebuilt from the recorded scenario and seed (the learning controller
// seeds it with sim::learner_seed(run seed)), and driven with the logged measured states
// encoded as the network input u (5.12b).
#include <optional>
#include <string>

#include "tf/esn/esp_index.hpp"
#include "tf/runlog/reader.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::report {

/// The report, or nullopt with `why_not` saying why there is none (no learning
/// controller, no measured states, too few steps for the washout).
std::optional<esn::EspReport> esp_index_of_run(const sim::ScenarioSpec& spec, const runlog::LoggedRun& run,
                                               std::string& why_not);

}  // namespace tf::report
