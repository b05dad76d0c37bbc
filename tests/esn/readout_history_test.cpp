// ReadoutHistory keeps the newest entries in order and flattens them row-major (5.14).
#include <gtest/gtest.h>

#include "tf/esn/readout_history.hpp"

namespace tf::esn {
namespace {

ReadoutMatrix weights_for(int k) {
  ReadoutMatrix w(2, 3);
  w << k, k + 0.1, k + 0.2, -k, -k - 0.1, -k - 0.2;
  return w;
}

TEST(ReadoutHistory, KeepsTheNewestEntriesOldestFirst) {
  ReadoutHistory history(3, 2, 3);
  for (int k = 1; k <= 5; ++k) {
    history.record(static_cast<std::uint64_t>(10 * k), static_cast<std::uint64_t>(k), weights_for(k));
  }
  EXPECT_EQ(history.size(), 3);
  EXPECT_EQ(history.recorded(), 5u);
  const std::vector<ReadoutRecord> records = history.export_records();
  ASSERT_EQ(records.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(records[static_cast<std::size_t>(i)].step, static_cast<std::uint64_t>(10 * (i + 3)));
    EXPECT_EQ(records[static_cast<std::size_t>(i)].version, static_cast<std::uint64_t>(i + 3));
    EXPECT_EQ(records[static_cast<std::size_t>(i)].weights, weights_for(i + 3));
  }
  const Eigen::MatrixXd stacked = history.stacked();
  ASSERT_EQ(stacked.rows(), 3);
  ASSERT_EQ(stacked.cols(), 6);
  EXPECT_EQ(stacked(0, 0), 3.0);   // W(0,0) of step 30
  EXPECT_EQ(stacked(0, 3), -3.0);  // W(1,0): row-major flattening
  EXPECT_EQ(stacked(2, 5), -5.2);
  EXPECT_EQ(history.steps(), (std::vector<std::uint64_t>{30, 40, 50}));
}

TEST(ReadoutHistory, PartialFillAndClear) {
  ReadoutHistory history(4, 2, 3);
  history.record(1, 1, weights_for(1));
  EXPECT_EQ(history.stacked().rows(), 1);
  EXPECT_EQ(history.export_records().front().weights, weights_for(1));
  history.clear();
  EXPECT_EQ(history.size(), 0);
  EXPECT_THROW(history.record(1, 1, ReadoutMatrix::Zero(3, 2)), std::invalid_argument);
}

}  // namespace
}  // namespace tf::esn
