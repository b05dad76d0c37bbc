#pragma once
// Supervised pairs for an offline residual model from a recorded flight: the ESN's
// input u[k] (5.12b, tf::esn::encode_input) and the label (5.5) of the same step
// (tf::esn::LabelMaker, from the states k and k+1 and the wrench held in between) -
// the same functions the online learner uses, so offline and online models learn the
// same target.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tf/runlog/training_log.hpp"
#include "tf/dynamics/vehicle_params.hpp"
#include "tf/esn/frozen_readout.hpp"
#include "tf/esn/label_maker.hpp"

namespace tf::cli {

struct ResidualDataset {
  Eigen::MatrixXd inputs;  ///< 10 x N
  Eigen::MatrixXd labels;  ///< 6 x N: [f_a (NED, N); tau_a (body, N m)]
  std::vector<std::uint64_t> steps;
  std::vector<double> times_s;
  std::size_t skipped = 0;  ///< steps without a usable label (gaps, missing command, non-finite)
};

/// Pairs for every step k with t_k in [from_s, until_s) (1 ns of slack for the rounding of
/// summed stamps) that has a label. The wrench
/// held over [k, k+1] is the one the rotors were commanded to produce: the vehicle's
/// mixer (2.4) applied to the logged rotor speed command, sim::applied_wrench, the
/// function the online learner's labels use.
ResidualDataset make_residual_dataset(const runlog::TrainingLog& log, const esn::NominalModel& model,
                                      const dynamics::VehicleParams& vehicle, double from_s, double until_s);

/// The online learner's inputs from the log, for esn::fit_frozen_readout: sample k with
/// the wrench commanded at k-1 (sim::applied_wrench, as above), from the first sample
/// up to the first one at or after `until_s`, whose label is that of the last step
/// before it (Algorithm 2 labels k-1 from sample k). Throws std::runtime_error naming
/// the log and step when a command is missing.
std::vector<esn::RecordedStep> recorded_steps(const runlog::TrainingLog& log, const dynamics::VehicleParams& vehicle,
                                              double until_s);

}  // namespace tf::cli
