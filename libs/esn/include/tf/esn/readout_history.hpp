#pragma once
// A fixed-capacity record of readouts over time for post-hoc analysis (thesis 5.5,
// (5.14) and Fig. 5.7: t-SNE of W_out[1..N] clusters by wind speed). record() copies
// into preallocated storage (no heap) and keeps the newest `capacity` entries.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tf/esn/types.hpp"

namespace tf::esn {

struct ReadoutRecord {
  std::uint64_t step = 0;
  std::uint64_t version = 0;
  ReadoutMatrix weights;
};

class ReadoutHistory {
 public:
  /// Throws std::invalid_argument on non-positive sizes.
  ReadoutHistory(int capacity, int output_count, int feature_count);

  /// Stores (step, version, weights); overwrites the oldest entry when full.
  /// weights must be output_count x feature_count (std::invalid_argument otherwise).
  void record(std::uint64_t step, std::uint64_t version, const ReadoutMatrix& weights);
  void clear();

  int size() const { return size_; }
  int capacity() const { return capacity_; }
  /// Entries ever recorded, including overwritten ones.
  std::uint64_t recorded() const { return recorded_; }

  /// Oldest first. Allocates.
  std::vector<ReadoutRecord> export_records() const;
  /// One row per entry, oldest first: the row-major flattening of W_out
  /// (output_count * feature_count columns), ready for clustering / t-SNE. Allocates.
  Eigen::MatrixXd stacked() const;
  /// Steps of the rows of stacked(), oldest first.
  std::vector<std::uint64_t> steps() const;

 private:
  int oldest_slot() const { return size_ < capacity_ ? 0 : next_slot_; }

  int capacity_;
  int output_count_;
  int feature_count_;
  int size_ = 0;
  int next_slot_ = 0;
  std::uint64_t recorded_ = 0;
  // Row-major so each entry (one row) is contiguous and equal to the weights' layout.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows_;
  std::vector<std::uint64_t> steps_;
  std::vector<std::uint64_t> versions_;
};

}  // namespace tf::esn
