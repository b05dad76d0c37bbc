#pragma once
// The circular data buffer of Algorithm 2 (UpdateBuffer): the newest N_b (feature,
// label) pairs, stored column-wise by slot. Slots fill 0, 1, ..., N_b - 1 and then the
// oldest slot is overwritten, so the occupied slots are always 0..size()-1. Preallocated;
// push() allocates nothing.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace tf::esn {

class SampleWindow {
 public:
  /// capacity = N_b >= 1. Throws std::invalid_argument on non-positive sizes.
  SampleWindow(int feature_count, int output_count, int capacity);

  /// Stores the pair in next_slot() (overwriting the oldest pair when full) and returns
  /// that slot. Sizes must be feature_count / output_count.
  int push(const Eigen::Ref<const Eigen::VectorXd>& features, const Eigen::Ref<const Eigen::VectorXd>& label,
           std::uint64_t step);
  void clear();

  int size() const { return size_; }
  int capacity() const { return capacity_; }
  bool full() const { return size_ == capacity_; }
  bool empty() const { return size_ == 0; }
  /// The slot the next push writes: the oldest pair when full.
  int next_slot() const { return next_slot_; }
  /// Age of the pair in `slot`: 0 for the newest, size() - 1 for the oldest.
  int age(int slot) const;
  /// Inverse of age().
  int slot_of_age(int age) const;

  /// feature_count x capacity; column `slot` holds that pair's features.
  const Eigen::MatrixXd& features() const { return features_; }
  /// output_count x capacity.
  const Eigen::MatrixXd& labels() const { return labels_; }
  std::uint64_t step(int slot) const { return steps_[static_cast<std::size_t>(slot)]; }
  /// Step of the newest pair (0 when empty).
  std::uint64_t newest_step() const { return empty() ? 0 : step(slot_of_age(0)); }

 private:
  int capacity_;
  int size_ = 0;
  int next_slot_ = 0;
  Eigen::MatrixXd features_;
  Eigen::MatrixXd labels_;
  std::vector<std::uint64_t> steps_;
};

}  // namespace tf::esn
