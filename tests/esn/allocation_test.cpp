// After construction, Learner::step, Compensator::step/offer, validate_snapshot and
// ReadoutHistory::record never touch the heap. This binary replaces the global
// operator new/delete (counted) and, on glibc, malloc and friends (counted: Eigen
// allocates through std::malloc, not operator new), and counts while the code under
// test runs.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "synthetic_flight.hpp"
#include "tf/esn/compensator.hpp"
#include "tf/esn/learner.hpp"
#include "tf/esn/readout_history.hpp"
// Last: its replacement functions must follow every system declaration of them.
#include "../support/heap_counter.hpp"


namespace tf::esn {
namespace {

using tf::testing::heap::count_allocations;
using tf::testing::heap::Counts;

TEST(Allocation, CounterSeesHeapUse) {
  // The counters work: a vector allocation is seen by both operator new and malloc.
  const Counts c = count_allocations([] {
    auto* v = new std::vector<double>(100);
    delete v;
  });
  EXPECT_GE(c.news, 1);
#if defined(__GLIBC__)
  EXPECT_GE(c.mallocs, 1);
  const Counts eigen = count_allocations([] {
    Eigen::VectorXd v(50);
    v.setZero();
  });
  EXPECT_GE(eigen.mallocs, 1);  // Eigen's std::malloc path is counted too
#endif
}

void run_learner(const LearnerConfig& config, int steps, const char* name) {
  SCOPED_TRACE(name);
  const test::FlightLog log = test::fly_figure_eight(config.model, test::thesis_scenario_a(), 400);
  Learner learner(config);
  Compensator compensator(config.reservoir);
  ReadoutHistory history(64, 6, learner.feature_count());
  const SnapshotLimits limits;
  int trained = 0;
  int accepted = 0;
  const Counts c = count_allocations([&] {
    for (int k = 0; k < steps; ++k) {
      const std::size_t i = static_cast<std::size_t>(k) % log.states.size();
      StateSample s = log.states[i];
      s.step = static_cast<std::uint64_t>(k);
      const AppliedWrench w = i == 0 ? AppliedWrench{} : log.wrenches[i - 1];
      const LearnerStepResult& r = learner.step(s, w);
      trained += r.trained ? 1 : 0;
      if (learner.has_readout()) {
        SnapshotView snap;
        snap.version = learner.version();
        snap.trained_through_step = learner.trained_through_step();
        snap.reservoir_fingerprint = learner.fingerprint();
        snap.feature_count = static_cast<std::uint32_t>(learner.feature_count());
        snap.output_count = 6;
        snap.weights_rowmajor = learner.weights_rowmajor();
        accepted += compensator.offer(snap, limits, SnapshotAge{1, 0.0}).accepted() ? 1 : 0;
        history.record(s.step, learner.version(), learner.weights());
      }
      compensator.step(s);
    }
  });
  EXPECT_EQ(c.news, 0);
  EXPECT_EQ(c.mallocs, 0);
  // Every step trains once the washout (5) and the window have passed.
  EXPECT_EQ(trained, steps - config.reservoir.washout_steps - config.readout.effective_min_train_samples());
  EXPECT_EQ(accepted, trained);
}

TEST(Allocation, Table51DualForm) {
  LearnerConfig config;
  config.model = test::thesis_vehicle();
  run_learner(config, 600, "table 5.1, N_b = 20 (dual)");
}

TEST(Allocation, DualFormGrowingSystem) {
  LearnerConfig config;
  config.model = test::thesis_vehicle();
  config.readout.window_samples = 60;
  config.readout.min_train_samples = 3;
  config.readout.forgetting_factor = 0.98;
  run_learner(config, 300, "dual, trains while filling");
}

TEST(Allocation, PrimalFormWithForgettingAndRefresh) {
  LearnerConfig config;
  config.model = test::thesis_vehicle();
  config.readout.window_samples = 150;  // >= F = 101
  config.readout.forgetting_factor = 0.99;
  config.readout.primal_refresh_period = 16;
  run_learner(config, 600, "primal, F = 101, N_b = 150");
}

TEST(Allocation, ThousandUnitsTwoHundredWindow) {
  LearnerConfig config;
  config.model = test::thesis_vehicle();
  config.reservoir.units_per_layer = 200;  // 5 x 200 = 1000 units
  config.readout.window_samples = 200;
  run_learner(config, 300, "1000 units, N_b = 200 (dual)");
}

TEST(Allocation, LargePrimalSystem) {
  LearnerConfig config;
  config.model = test::thesis_vehicle();
  config.reservoir.layer_count = 2;
  config.reservoir.units_per_layer = 150;  // F = 301
  config.readout.window_samples = 400;
  run_learner(config, 450, "primal, F = 301, N_b = 400");
}

TEST(Allocation, WindowBeyondEigensStackPackingLimit) {
  // A 600-unknown dual system: Eigen's own blocked LLT would take heap scratch here.
  LearnerConfig config;
  config.model = test::thesis_vehicle();
  config.reservoir.layer_count = 3;
  config.reservoir.units_per_layer = 200;  // F = 601
  config.readout.window_samples = 600;
  run_learner(config, 625, "dual, N_b = 600, F = 601");
}

}  // namespace
}  // namespace tf::esn
