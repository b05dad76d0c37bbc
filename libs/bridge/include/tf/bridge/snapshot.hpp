#pragma once
// The learner's messages: EsnWeightSnapshot <-> esn::SnapshotView (thesis 5.3 readout)
// and the ResidualEstimate (prediction (5.12) and label (5.5)).
//
// Neither direction copies the weights: a message written from a view points its
// sequence at the view's storage (_release = false, so nobody frees it), and a view read
// from a message spans the message's sequence. Both are valid only while that storage
// lives; nothing here allocates.
#include <cstdint>

#include "tf/bridge/stamp.hpp"
#include "tf/esn/snapshot_validation.hpp"
#include "tf/esn/types.hpp"
#include "trustfly.h"

namespace tf::bridge {

/// Training statistics carried beside the weights.
struct SnapshotStats {
  std::uint32_t window_samples = 0;
  double train_residual_rms = 0.0;  ///< RMS of label - prediction over the window
  double condition_number = 0.0;    ///< of the regularised matrix factorised
  double train_time_s = 0.0;        ///< wall time of the retrain
};

/// The message for `snapshot`, its sequence pointing at snapshot.weights_rowmajor.
trustfly_EsnWeightSnapshot to_message(const Stamp& stamp, const esn::SnapshotView& snapshot,
                                      const SnapshotStats& stats);

/// A view over the message (weights: the message's own sequence buffer).
esn::SnapshotView snapshot_view(const trustfly_EsnWeightSnapshot& m);
SnapshotStats snapshot_stats(const trustfly_EsnWeightSnapshot& m);

/// What the learner says about step `stamp.step` after consuming its sample: the
/// prediction y[step] and the label of step - 1.
struct ResidualReport {
  esn::Wrench6 prediction = esn::Wrench6::Zero();  ///< [f_a_hat NED N; tau_a_hat body N m]
  bool label_valid = false;
  esn::Wrench6 label = esn::Wrench6::Zero();  ///< of step - 1
  /// Newest readout version after this step (0: none yet). In the synchronous mode the
  /// controller waits for this report of step k and then for this version.
  std::uint64_t snapshot_version = 0;
};

trustfly_ResidualEstimate to_message(const Stamp& stamp, const ResidualReport& report);
ResidualReport residual_report(const trustfly_ResidualEstimate& m);

}  // namespace tf::bridge
