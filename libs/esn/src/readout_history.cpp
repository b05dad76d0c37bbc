#include "tf/esn/readout_history.hpp"

#include <stdexcept>
#include <utility>

#include "validation.hpp"

namespace tf::esn {

ReadoutHistory::ReadoutHistory(int capacity, int output_count, int feature_count)
    : capacity_(capacity), output_count_(output_count), feature_count_(feature_count) {
  detail::require_int("ReadoutHistory capacity", capacity, 1, 100000000);
  detail::require_int("ReadoutHistory output_count", output_count, 1, 1000000);
  detail::require_int("ReadoutHistory feature_count", feature_count, 1, 1000000);
  rows_.setZero(capacity, static_cast<Eigen::Index>(output_count) * feature_count);
  steps_.assign(static_cast<std::size_t>(capacity), 0);
  versions_.assign(static_cast<std::size_t>(capacity), 0);
}

void ReadoutHistory::record(std::uint64_t step, std::uint64_t version, const ReadoutMatrix& weights) {
  if (weights.rows() != output_count_ || weights.cols() != feature_count_) {
    throw std::invalid_argument("ReadoutHistory::record: weights must be output_count x feature_count");
  }
  rows_.row(next_slot_) = Eigen::Map<const Eigen::RowVectorXd>(weights.data(), weights.size());
  steps_[static_cast<std::size_t>(next_slot_)] = step;
  versions_[static_cast<std::size_t>(next_slot_)] = version;
  next_slot_ = (next_slot_ + 1) % capacity_;
  if (size_ < capacity_) {
    ++size_;
  }
  ++recorded_;
}

void ReadoutHistory::clear() {
  size_ = 0;
  next_slot_ = 0;
  recorded_ = 0;
}

std::vector<ReadoutRecord> ReadoutHistory::export_records() const {
  std::vector<ReadoutRecord> out;
  out.reserve(static_cast<std::size_t>(size_));
  for (int i = 0; i < size_; ++i) {
    const int slot = (oldest_slot() + i) % capacity_;
    ReadoutRecord record;
    record.step = steps_[static_cast<std::size_t>(slot)];
    record.version = versions_[static_cast<std::size_t>(slot)];
    record.weights = Eigen::Map<const ReadoutMatrix>(rows_.row(slot).data(), output_count_, feature_count_);
    out.push_back(std::move(record));
  }
  return out;
}

Eigen::MatrixXd ReadoutHistory::stacked() const {
  Eigen::MatrixXd out(size_, rows_.cols());
  for (int i = 0; i < size_; ++i) {
    out.row(i) = rows_.row((oldest_slot() + i) % capacity_);
  }
  return out;
}

std::vector<std::uint64_t> ReadoutHistory::steps() const {
  std::vector<std::uint64_t> out;
  out.reserve(static_cast<std::size_t>(size_));
  for (int i = 0; i < size_; ++i) {
    out.push_back(steps_[static_cast<std::size_t>((oldest_slot() + i) % capacity_)]);
  }
  return out;
}

}  // namespace tf::esn
