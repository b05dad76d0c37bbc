#include "tf/esn/sample_window.hpp"

#include <stdexcept>

#include "validation.hpp"

namespace tf::esn {

SampleWindow::SampleWindow(int feature_count, int output_count, int capacity) : capacity_(capacity) {
  detail::require_int("SampleWindow feature_count", feature_count, 1, 1000000);
  detail::require_int("SampleWindow output_count", output_count, 1, 1000000);
  detail::require_int("SampleWindow capacity", capacity, 1, 1000000);
  features_ = Eigen::MatrixXd::Zero(feature_count, capacity);
  labels_ = Eigen::MatrixXd::Zero(output_count, capacity);
  steps_.assign(static_cast<std::size_t>(capacity), 0);
}

int SampleWindow::push(const Eigen::Ref<const Eigen::VectorXd>& features, const Eigen::Ref<const Eigen::VectorXd>& label,
                       std::uint64_t step) {
  if (features.size() != features_.rows() || label.size() != labels_.rows()) {
    throw std::invalid_argument("SampleWindow::push: feature or label size differs from the window's");
  }
  const int slot = next_slot_;
  features_.col(slot) = features;
  labels_.col(slot) = label;
  steps_[static_cast<std::size_t>(slot)] = step;
  next_slot_ = (next_slot_ + 1) % capacity_;
  if (size_ < capacity_) {
    ++size_;
  }
  return slot;
}

void SampleWindow::clear() {
  size_ = 0;
  next_slot_ = 0;
}

int SampleWindow::age(int slot) const {
  const int newest = (next_slot_ + capacity_ - 1) % capacity_;
  return (newest - slot + capacity_) % capacity_;
}

int SampleWindow::slot_of_age(int age) const {
  const int newest = (next_slot_ + capacity_ - 1) % capacity_;
  return (newest - age + capacity_) % capacity_;
}

}  // namespace tf::esn
