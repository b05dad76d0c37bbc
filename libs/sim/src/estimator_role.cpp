#include "tf/sim/estimator_role.hpp"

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
      estimator_(*spec.sensor_suite, spec.vehicle.gravity_mps2, start_pose(spec), estimator_seed(run_seed),
                 spec.estimator_initial) {
  extras_.mass_kg = spec.vehicle.mass_kg;
}

namespace {

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

}  // namespace

std::string EstimatorRole::batch_problem(const sensors::SensorBatch& batch) const {
  const std::size_t expected = steps_ == 0 ? 1 : imu_ticks_per_step_;
  if (batch.imu.size() != expected) {
    return "sensor batch of step " + std::to_string(steps_) + " holds " + std::to_string(batch.imu.size()) +
           " IMU samples, expected " + std::to_string(expected);
  }
  for (std::size_t i = 0; i < batch.imu.size(); ++i) {
    const auto& imu = batch.imu[i];
    if (imu.tick != next_tick_ + i) {
      return "IMU sample " + std::to_string(i) + " has tick " + std::to_string(imu.tick) + ", expected " +
             std::to_string(next_tick_ + i);
    }
    if (!finite3(imu.angular_velocity_body_radps) || !finite3(imu.specific_force_body_mps2)) {
      return "IMU sample of tick " + std::to_string(imu.tick) + " is not finite";
    }
  }
  const std::uint64_t last_tick = next_tick_ + batch.imu.size() - 1;
  std::uint64_t previous_delivery = next_tick_;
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
  next_tick_ += batch.imu.size();
  ++steps_;
}

}  // namespace tf::sim
