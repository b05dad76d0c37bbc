// Plant::step() and the vector field must not touch the heap (they run at >= 1 kHz in
// the simulation service). Counts global operator new calls around the hot path.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "tf/dynamics/plant.hpp"
#include "tf/dynamics/presets.hpp"
#include "tf/dynamics/sensors.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Replacing the global allocation functions is allowed ([replacement.functions]); only
// this test binary is affected.
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace tf::dynamics {
namespace {

TEST(Allocation, PlantStepAndSensorsDoNotAllocate) {
  const VehicleParams v = presets::airsim_quad();
  RigidBodyState x0;
  x0.position_ned_m = Eigen::Vector3d(0.0, 0.0, -0.3);
  Plant plant(v, x0);
  SensorModel sensors(SensorParams::thesis_ch4_imu(0.01), 3);
  DisturbanceInput d;
  d.wind_velocity_ned_mps = Eigen::Vector3d(2.0, 0.0, 0.0);
  volatile double sink = 0.0;
  std::size_t events_seen = 0;
  const long before = g_allocations.load();
  for (int k = 0; k < 300; ++k) {
    // Descend onto the ground, rest, then climb again: contact events included.
    const double w = k < 100 ? 560.0 : (k < 200 ? 0.0 : 700.0);
    plant.step(0.01, RotorSpeeds{w, w, w, w}, d);
    sink = sensors.measure(plant.state(), plant.specific_force_body_mps2()).state.position_ned_m.z();
    events_seen += plant.contact_events().size();
  }
  const long after = g_allocations.load();
  EXPECT_EQ(after - before, 0);
  EXPECT_EQ(events_seen, 2u) << "one touch-down and one take-off were exercised";
  EXPECT_LE(sink, 0.0 + 1.0);
}

}  // namespace
}  // namespace tf::dynamics
