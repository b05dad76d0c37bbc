// The plant service's per-step path allocates nothing once running (issue #6: no
// per-step heap growth): converting the command and the wrench it received, building
// the state messages, the step's record, the streamed trace row, the running tracking
// metrics and the latency histograms, and integrating one period. Only DDS's own
// writes are left out (they are not ours to count).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "sim_test_support.hpp"
#include "tf/bridge/messages.hpp"
#include "tf/sim/embedded_run.hpp"
#include "tf/sim/latency_histogram.hpp"
#include "tf/sim/roles.hpp"
#include "tf/sim/tracking_accumulator.hpp"
// Last: its replacement functions must follow every system declaration of them.
#include "../support/heap_counter.hpp"

namespace tf::sim {
namespace {

TEST(PlantStep, AllocatesNothingPerStep) {
  const ScenarioSpec spec = test::load_shipped_scenario("thesis-5.6.3");
  PlantRole plant(spec, spec.seed);
  DisturbanceRole disturbance(spec, spec.seed);
  ControllerRole control(spec, "nominal", spec.seed);
  // What the peers would send, as messages (built outside the counted region).
  std::vector<trustfly_WrenchComponent> storage;
  const auto path = std::filesystem::temp_directory_path() / ("tf-plant-step-" + std::to_string(::getpid()) + ".trace");
  std::vector<char> buffer(1u << 16);
  std::ofstream trace;
  trace.rdbuf()->pubsetbuf(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  trace.open(path);
  write_exact_trace_header(trace);
  LatencyHistogram latency, jitter;
  TrackingAccumulator tracking;
  bridge::ActuatorCommand held;
  held.controller_id.reserve(31);

  auto step = [&](bool counted) {
    const double t = plant.time_s();
    const bridge::Stamp stamp{spec.vehicle_id, plant.step(), t, 0};
    const trustfly_ActuatorCommand command_msg = bridge::to_message(stamp, control.compute(t, plant.measured()));
    const trustfly_DisturbanceWrench wrench_msg = bridge::to_message(stamp, disturbance.compute(t, plant.truth()), storage);
    testing::heap::Counts counts;
    auto body = [&] {
      const trustfly_VehicleState truth_msg = bridge::to_message(stamp, plant.truth(), plant.truth_extras());
      const trustfly_VehicleState measured_msg = bridge::to_message(stamp, plant.measured(), plant.measured_extras());
      StepRecord row = make_step_record(plant.step(), t, plant.truth(), plant.measured(), {});
      row.rotor_speed_radps = plant.plant().rotor_speed_radps();
      held = bridge::actuator_command(command_msg);
      row.command = held;
      row.disturbance = bridge::disturbance_total(wrench_msg);
      plant.advance(held.rotor_speed_cmd_radps, row.disturbance);
      write_exact_trace_row(trace, row);
      // As the launcher measures the run: from the true state's message.
      tracking.add(row.step, bridge::rigid_body_state(truth_msg).position_ned_m, control.reference().position_ned_m);
      latency.add(1e-6 * static_cast<double>(measured_msg.step % 300));
      jitter.add(2e-6);
    };
    if (counted) {
      counts = testing::heap::count_allocations(body);
    } else {
      body();
    }
    return counts;
  };
  for (int k = 0; k < 20; ++k) step(false);  // warm-up: first use of every buffer
  long news = 0, mallocs = 0;
  for (int k = 0; k < 2000; ++k) {
    const auto c = step(true);
    news += c.news;
    mallocs += c.mallocs;
  }
  EXPECT_EQ(news, 0);
  EXPECT_EQ(mallocs, 0);
  EXPECT_EQ(tracking.samples(), 2020u);
  EXPECT_TRUE(std::isfinite(tracking.metrics().mae_m[0]));
  trace.close();
  EXPECT_GT(std::filesystem::file_size(path), 2020u * 100u);
  std::filesystem::remove(path);
  // The counter does see heap use.
  const auto seen = testing::heap::count_allocations([] { std::vector<double> v(64); });
  EXPECT_GE(seen.news + seen.mallocs, 1);
}

}  // namespace
}  // namespace tf::sim
