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

namespace {
bool g_counting = false;
long g_new_calls = 0;
long g_malloc_calls = 0;
}  // namespace

#if defined(__GLIBC__)
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* ptr, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* ptr);

void* malloc(std::size_t size) {
  if (g_counting) ++g_malloc_calls;
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  if (g_counting) ++g_malloc_calls;
  return __libc_calloc(count, size);
}
void* realloc(void* ptr, std::size_t size) {
  if (g_counting) ++g_malloc_calls;
  return __libc_realloc(ptr, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  if (g_counting) ++g_malloc_calls;
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  if (g_counting) ++g_malloc_calls;
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (g_counting) ++g_malloc_calls;
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return 12;  // ENOMEM
  *out = p;
  return 0;
}
void free(void* ptr) { __libc_free(ptr); }
}
#endif

void* operator new(std::size_t size) {
  if (g_counting) ++g_new_calls;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  if (g_counting) ++g_new_calls;
  void* p = nullptr;
  if (posix_memalign(&p, static_cast<std::size_t>(alignment), size == 0 ? 1 : size) != 0) throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t size, std::align_val_t alignment) { return ::operator new(size, alignment); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (g_counting) ++g_new_calls;
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return ::operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace tf::esn {
namespace {

struct Counts {
  long news = 0;
  long mallocs = 0;
};

template <typename F>
Counts count_allocations(F&& body) {
  g_new_calls = 0;
  g_malloc_calls = 0;
  g_counting = true;
  body();
  g_counting = false;
  return {g_new_calls, g_malloc_calls};
}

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
