#include "tf/sim/estimator_role.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tf/dynamics/plant.hpp"

namespace tf::sim {

std::uint64_t imu_ticks_per_control_period(const ScenarioSpec& spec) {
  if (!spec.sensor_suite) {
    throw std::invalid_argument("scenario '" + spec.name + "': state_source estimated needs a sensor_suite");
  }
  const double ratio = spec.control_period_s * spec.sensor_suite->imu.sample_rate_hz;
  const auto n = std::llround(ratio);
  if (n < 1 || std::abs(ratio - static_cast<double>(n)) > 1e-9 * ratio) {
    throw std::invalid_argument("scenario '" + spec.name + "': control_period_s " +
                                std::to_string(spec.control_period_s) + " s is not a whole number of IMU periods (" +
                                std::to_string(spec.sensor_suite->imu.sample_rate_hz) + " Hz)");
  }
  return static_cast<std::uint64_t>(n);
}

dynamics::RigidBodyState start_pose(const ScenarioSpec& spec) {
  // The plant's own placement (ground contact included), so both sides start alike.
  return dynamics::Plant(spec.vehicle, spec.initial_state, spec.plant).state();
}

EstimatorRole::EstimatorRole(const ScenarioSpec& spec, std::uint64_t run_seed)
    : imu_ticks_per_step_(imu_ticks_per_control_period(spec)),
      imu_rate_hz_(spec.sensor_suite->imu.sample_rate_hz),
      estimator_(*spec.sensor_suite, spec.vehicle.gravity_mps2, start_pose(spec), estimator_seed(run_seed),
                 spec.estimator_initial) {
  extras_.mass_kg = spec.vehicle.mass_kg;
}

namespace {

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

std::string EstimatorRole::batch_problem(const sensors::SensorBatch& batch) const {
  return problem_at(batch, steps_);
}

std::uint64_t EstimatorRole::max_lost_steps() const {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(imu_rate_hz_)) / imu_ticks_per_step_);
}

std::string EstimatorRole::batch_problem_after_loss(const sensors::SensorBatch& batch, std::uint64_t step) const {
  if (step < steps_) {
    return "sensor batch of step " + std::to_string(step) + " is older than the next step " + std::to_string(steps_);
  }
  if (step - steps_ > max_lost_steps()) {
    return "sensor batch of step " + std::to_string(step) + " is " + std::to_string(step - steps_) +
           " steps ahead of the next step " + std::to_string(steps_) + " (at most " +
           std::to_string(max_lost_steps()) + " lost batches are bridged)";
  }
  return problem_at(batch, step);
}

std::uint64_t EstimatorRole::consume_after_loss(const sensors::SensorBatch& batch, std::uint64_t step) {
  if (const std::string problem = batch_problem_after_loss(batch, step); !problem.empty()) {
    throw std::invalid_argument(problem);
  }
  const std::uint64_t lost = step - steps_;
  if (lost > 0) {
    // Hold the last sample consumed; before any (step 0 lost) the first one received.
    sensors::ImuSample held = steps_ == 0 ? batch.imu.front() : last_imu_;
    for (std::uint64_t tick = next_tick_; tick < first_tick_of(step); ++tick) {
      held.tick = tick;
      estimator_.on_imu(held);
    }
    next_tick_ = first_tick_of(step);
    steps_ = step;
  }
  consume(batch);
  return lost;
}

std::string EstimatorRole::problem_at(const sensors::SensorBatch& batch, std::uint64_t step) const {
  const std::uint64_t first_tick = first_tick_of(step);
  const std::size_t expected = step == 0 ? 1 : imu_ticks_per_step_;
  if (batch.imu.size() != expected) {
    return "sensor batch of step " + std::to_string(step) + " holds " + std::to_string(batch.imu.size()) +
           " IMU samples, expected " + std::to_string(expected);
  }
  for (std::size_t i = 0; i < batch.imu.size(); ++i) {
    const auto& imu = batch.imu[i];
    if (imu.tick != first_tick + i) {
      return "IMU sample " + std::to_string(i) + " has tick " + std::to_string(imu.tick) + ", expected " +
             std::to_string(first_tick + i);
    }
    if (!finite3(imu.angular_velocity_body_radps) || !finite3(imu.specific_force_body_mps2)) {
      return "IMU sample of tick " + std::to_string(imu.tick) + " is not finite";
    }
  }
  const std::uint64_t last_tick = first_tick + batch.imu.size() - 1;
  std::uint64_t previous_delivery = first_tick;
  for (const auto& a : batch.aiding) {
    const auto& z = a.measurement;
    if (a.delivery_tick < previous_delivery || a.delivery_tick > last_tick) {
      return "aiding measurement delivered at tick " + std::to_string(a.delivery_tick) + ", outside ticks " +
             std::to_string(previous_delivery) + ".." + std::to_string(last_tick) + " or out of order";
    }
    previous_delivery = a.delivery_tick;
    if (z.sample_tick > a.delivery_tick) {
      return "aiding measurement sampled at tick " + std::to_string(z.sample_tick) + " after its delivery at " +
             std::to_string(a.delivery_tick);
    }
    if (static_cast<int>(z.kind) > static_cast<int>(sensors::AidingKind::kYaw)) {
      return "aiding measurement of unknown kind " + std::to_string(static_cast<int>(z.kind));
    }
    if (!finite3(z.value) || !finite3(z.noise_std) || !(z.noise_std.minCoeff() > 0.0)) {
      return "aiding measurement at tick " + std::to_string(z.sample_tick) + " is not finite or has no positive noise";
    }
  }
  for (double w : batch.rotor_speed_radps) {
    if (!std::isfinite(w)) return "rotor speed is not finite";
  }
  return "";
}

void EstimatorRole::consume(const sensors::SensorBatch& batch) {
  if (const std::string problem = batch_problem(batch); !problem.empty()) throw std::invalid_argument(problem);
  // The acceleration held over each IMU period comes from the sample at its start.
  Eigen::Vector3d acceleration_sum = Eigen::Vector3d::Zero();
  std::size_t next_aiding = 0;
  for (const auto& imu : batch.imu) {
    if (steps_ > 0) acceleration_sum += estimator_.filter().acceleration_ned_mps2();
    estimator_.on_imu(imu);
    while (next_aiding < batch.aiding.size() && batch.aiding[next_aiding].delivery_tick == imu.tick) {
      estimator_.on_aiding(batch.aiding[next_aiding].measurement);
      ++next_aiding;
    }
  }
  extras_.acceleration_ned_mps2 = steps_ == 0 ? estimator_.filter().acceleration_ned_mps2()
                                              : Eigen::Vector3d(acceleration_sum / static_cast<double>(batch.imu.size()));
  extras_.rotor_speed_radps = batch.rotor_speed_radps;
  extras_.on_ground = batch.on_ground;
  estimate_ = estimator_.estimate();
  last_imu_ = batch.imu.back();
  next_tick_ += batch.imu.size();
  ++steps_;
}

}  // namespace tf::sim
