#pragma once
// sensor_suite: and state_source: of a scenario file (docs/estimation.md).
//
//   sensor_suite:
//     imu: icm42688                 # a preset, or {preset?, sample_rate_hz, gyro_..., accel_...}
//     position: rtk_gnss            # rtk_gnss | motion_capture | none | {preset?, rate_hz, latency_s, ...}
//     barometer: bmp388             # bmp388 | none | {preset?, rate_hz, noise_std_m, ...}
//     yaw: magnetometer             # magnetometer | none | {preset?, rate_hz, noise_std_rad}
//   state_source: estimated         # truth | measured | estimated
//   estimator:                      # initial 1-sigma uncertainty (and error) of the filter
//     {initial_position_std_m, initial_velocity_std_mps, initial_tilt_std_rad, initial_yaw_std_rad}
#include "tf/config/yaml_node.hpp"
#include "tf/sensors/sensor_params.hpp"
#include "tf/sim/scenario.hpp"

namespace tf::scenario {

sensors::SensorSuiteParams load_sensor_suite(const config::Node& node);
sim::StateSource load_state_source(const config::Node& node);
estimation::InitialUncertainty load_estimator_initial(const config::Node& node);

}  // namespace tf::scenario
