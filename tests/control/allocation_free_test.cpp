// The controllers' update() (and the trajectory samples they consume) must not touch
// the heap after construction. Global operator new/delete are replaced for this test
// binary and count calls while a flag is set.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "tf/control/adaptive_geometric_controller.hpp"
#include "tf/control/allocation.hpp"
#include "tf/control/nominal_geometric_controller.hpp"
#include "tf/dynamics/presets.hpp"
#include "tf/math/so3.hpp"
#include "tf/trajectory/flip.hpp"
#include "tf/trajectory/hover.hpp"
#include "tf/trajectory/minimum_snap.hpp"
#include "tf/trajectory/sequence.hpp"
#include "tf/trajectory/sinusoidal.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace tf::control {
namespace {

using Vec3 = Eigen::Vector3d;

/// Counts heap allocations made while `body` runs.
template <typename F>
long count_allocations(F&& body) {
  g_allocations = 0;
  g_counting = true;
  body();
  g_counting = false;
  return g_allocations.load();
}

TEST(AllocationFree, CounterSeesAllocations) {
  const long n = count_allocations([] {
    auto p = std::make_unique<int>(3);
    EXPECT_EQ(*p, 3);
  });
  EXPECT_EQ(n, 1);
}

TEST(AllocationFree, ControllerUpdatesAllocateNothing) {
  AdaptiveGeometricController adaptive(AdaptiveGeometricParams::thesis_parrot_mini());
  AdaptiveGeometricController logmap(AdaptiveGeometricParams::thesis_parrot_mini().without_adaptation());
  NominalGeometricController nominal(NominalGeometricParams::thesis_ch5());
  const dynamics::VehicleParams vehicle = dynamics::presets::parrot_mini();
  const PriorityAllocator allocator(dynamics::Mixer(vehicle), vehicle.rotor.min_speed_radps,
                                    vehicle.rotor.max_speed_radps);

  trajectory::MinimumSnapParams ms;
  ms.waypoints = {{{0, 0, -1}, 0.0}, {{2, 1, -2}, 0.5}, {{0, 3, -1}, 1.0}};
  ms.segment_durations_s = {2.0, 2.0};
  auto helix = std::make_shared<trajectory::SinusoidalTrajectory>(trajectory::make_thesis_elliptical_helix());
  trajectory::SequenceBuilder builder;
  builder.then(std::make_shared<trajectory::HoverTrajectory>(Vec3(0, 0, -5), 0.0, 1.0))
      .then(helix, 0.5)
      .at(5.0, std::make_shared<trajectory::MinimumSnapTrajectory>(ms))
      .at(9.5, std::make_shared<trajectory::FlipTrajectory>(trajectory::FlipParams{}));
  const trajectory::TrajectorySequence sequence = builder.build();

  dynamics::RigidBodyState x;
  x.position_ned_m = Vec3(0.1, -0.2, -4.8);
  x.velocity_ned_mps = Vec3(0.3, 0.1, -0.2);
  x.R_ned_from_body = math::so3_exp(Vec3(0.2, -0.1, 0.4));
  x.angular_velocity_body_radps = Vec3(0.5, -0.4, 0.1);
  double sink = 0.0;
  const long n = count_allocations([&] {
    for (int k = 0; k < 10000; ++k) {
      const double t = 0.001 * k;
      const trajectory::ReferencePoint ref = sequence.sample(t);
      const dynamics::ThrustTorque a = adaptive.update(x, ref, 0.002);
      const dynamics::ThrustTorque b = logmap.update(x, ref, 0.002);
      const dynamics::ThrustTorque c = nominal.update(x, ref, 0.002);
      const AllocationResult r = allocator.allocate(a);
      sink += a.thrust_N + b.thrust_N + c.thrust_N + r.rotor_speed_radps[0];
      x.angular_velocity_body_radps.x() = 0.5 * std::sin(t);
    }
  });
  EXPECT_EQ(n, 0);
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_EQ(adaptive.status().update_count, 10000u);
}

}  // namespace
}  // namespace tf::control
