#include "tf/sim/embedded_run.hpp"

#include <chrono>

#include "tf/math/so3.hpp"
#include "tf/sim/roles.hpp"
#include "tf/sim/tracking_accumulator.hpp"

namespace tf::sim {

StepRecord make_step_record(std::uint64_t step, double time_s, const dynamics::RigidBodyState& truth,
                            const dynamics::RigidBodyState& measured, const trajectory::ReferencePoint& reference) {
  StepRecord r;
  r.step = step;
  r.time_s = time_s;
  r.truth = truth;
  r.measured = measured;
  r.reference_position_ned_m = reference.position_ned_m;
  r.reference_yaw_rad = reference.yaw_rad;
  return r;
}

RunResult run_embedded(const ScenarioSpec& spec, const std::string& controller, std::uint64_t run_seed,
                       StepObserver* observer, KeepRows keep_rows) {
  const auto wall_start = std::chrono::steady_clock::now();
  RunResult result;
  result.controller = controller;
  result.seed = run_seed;

  PlantRole plant(spec, run_seed);
  DisturbanceRole disturbance(spec, run_seed);
  ControllerRole control(spec, controller, run_seed);

  const std::uint64_t steps = spec.step_count();
  const bool keep = keep_rows == KeepRows::kAll;
  if (keep) result.rows.reserve(steps + 1);
  TrackingAccumulator tracking;
  for (std::uint64_t k = 0; k <= steps; ++k) {
    const double t = plant.time_s();
    const auto& wrench = disturbance.compute(t, plant.truth());
    const Eigen::Vector3d measured_acceleration_ned_mps2 = plant.measured_extras().acceleration_ned_mps2;
    const auto& command = control.compute(t, plant.measured(), nullptr, &measured_acceleration_ned_mps2);
    if (observer != nullptr) observer->on_step(StepView{k, t, k == steps, plant, wrench, control, command});
    StepRecord row = make_step_record(k, t, plant.truth(), plant.measured(), control.reference());
    row.rotor_speed_radps = plant.plant().rotor_speed_radps();
    row.true_mass_kg = plant.plant().mass_kg();
    if (const auto* status = control.status()) {
      row.mass_estimate_kg = status->mass_estimate_kg;
      row.inertia_estimate_diag_kgm2 = status->inertia_estimate_kgm2.diagonal();
      row.attitude_error_angle_rad = status->attitude_error_angle_rad;
    }
    if (const auto* learning = control.learning()) {
      const auto& ls = learning->learning_status();
      row.compensation_force_ned_N = ls.compensation.force_ned_N;
      row.compensation_torque_body_Nm = ls.compensation.torque_body_Nm;
      row.esn_prediction_force_ned_N = ls.prediction.head<3>();
      row.esn_prediction_torque_body_Nm = ls.prediction.tail<3>();
      row.esn_version = ls.compensating ? ls.applied_version : 0;
      // The label of step k-1 arrives with the state of step k.
      if (keep && ls.label_valid && ls.label_step + 1 == k) {
        auto& previous = result.rows.back();
        previous.esn_label_valid = true;
        previous.esn_label_force_ned_N = ls.label.head<3>();
        previous.esn_label_torque_body_Nm = ls.label.tail<3>();
      }
    }
    if (const auto* model = control.residual_model()) {
      const auto& rs = model->residual_status();
      row.compensation_force_ned_N = rs.compensation.force_ned_N;
      row.compensation_torque_body_Nm = rs.compensation.torque_body_Nm;
    }
    if (k < steps) {
      row.command = command;
      row.disturbance = wrench.total;
    }
    tracking.add(row);
    if (keep) result.rows.push_back(std::move(row));
    if (k == steps) break;
    plant.advance(command.rotor_speed_cmd_radps, wrench.total);
  }
  result.metrics = tracking.metrics();
  result.crash = plant.plant().crash();
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace tf::sim
