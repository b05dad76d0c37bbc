// Predictor::predict (the control step's inference) never touches the heap.
#include <gtest/gtest.h>

#include "tf/fnn/lm_training.hpp"
#include "tf/fnn/predictor.hpp"
#include "tf/fnn/quadrotor_signature.hpp"
// Last: its replacement functions must follow every system declaration of them.
#include "../support/heap_counter.hpp"

namespace tf::fnn {
namespace {

TEST(Allocation, PredictAllocatesNothing) {
  FnnModel m;
  m.input_names = quadrotor_input_names();
  m.output_names = quadrotor_output_names();
  m.input_scaler = MinMaxScaler(Eigen::VectorXd::Constant(10, -1.0), Eigen::VectorXd::Constant(10, 1.0));
  m.output_scaler = MinMaxScaler(Eigen::VectorXd::Constant(6, -5.0), Eigen::VectorXd::Constant(6, 5.0));
  m.parameters = initial_parameters(m.topology, 1);
  Predictor predictor(m);
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(10, -0.5, 0.5);
  Eigen::VectorXd y(6);
  const auto counts = tf::testing::heap::count_allocations([&] {
    for (int i = 0; i < 100; ++i) {
      x[0] = 0.01 * i;
      predictor.predict(x, y);
    }
  });
  EXPECT_EQ(counts.news, 0);
  EXPECT_EQ(counts.mallocs, 0);
  EXPECT_TRUE(y.allFinite());
  // The counter does see heap use.
  const auto seen = tf::testing::heap::count_allocations([] { Eigen::VectorXd v(64); v.setZero(); });
  EXPECT_GE(seen.news + seen.mallocs, 1);
}

}  // namespace
}  // namespace tf::fnn
