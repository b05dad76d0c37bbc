// Predictor::predict (the control step's inference) and the offline-model controller's
// update (fnn and esn-offline) never touch the heap.
#include <gtest/gtest.h>

#include <memory>

#include "tf/control/nominal_geometric_controller.hpp"
#include "tf/esn/deep_reservoir.hpp"
#include "tf/sim/residual_model_controller.hpp"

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

FnnModel small_model() {
  FnnModel m;
  m.input_names = quadrotor_input_names();
  m.output_names = quadrotor_output_names();
  m.input_scaler = MinMaxScaler(Eigen::VectorXd::Constant(10, -1.0), Eigen::VectorXd::Constant(10, 1.0));
  m.output_scaler = MinMaxScaler(Eigen::VectorXd::Constant(6, -5.0), Eigen::VectorXd::Constant(6, 5.0));
  m.parameters = initial_parameters(m.topology, 1);
  return m;
}

// Flies 100 updates of a controller near hover and counts the heap use.
void expect_update_allocates_nothing(sim::ResidualModelController& controller) {
  dynamics::RigidBodyState state;
  state.position_ned_m = Eigen::Vector3d(0.0, 0.0, -5.0);
  control::ReferencePoint reference;
  reference.position_ned_m = Eigen::Vector3d(1.0, 0.0, -5.0);
  controller.update(state, reference, 0.02);  // first call outside the count
  const auto counts = tf::testing::heap::count_allocations([&] {
    for (int i = 0; i < 100; ++i) {
      state.velocity_ned_mps.x() = 0.01 * i;
      controller.update(state, reference, 0.02);
    }
  });
  EXPECT_EQ(counts.news, 0);
  EXPECT_EQ(counts.mallocs, 0);
  EXPECT_TRUE(controller.residual_status().valid);
}

std::unique_ptr<control::Controller> nominal_law() {
  return std::make_unique<control::NominalGeometricController>(control::NominalGeometricParams::thesis_ch5());
}

TEST(Allocation, OfflineModelControllersUpdateAllocatesNothing) {
  sim::ResidualModelController fnn(nominal_law(), small_model(), sim::ResidualModelControllerParams{}, "fnn");
  expect_update_allocates_nothing(fnn);
  esn::FrozenReadout readout;
  readout.reservoir_fingerprint = esn::DeepReservoir(readout.reservoir).fingerprint();
  readout.weights = esn::ReadoutMatrix::Constant(6, readout.reservoir.feature_count(), 0.01);
  sim::ResidualModelController frozen(nominal_law(), readout, sim::ResidualModelControllerParams{}, "readout");
  expect_update_allocates_nothing(frozen);
}

}  // namespace
}  // namespace tf::fnn
