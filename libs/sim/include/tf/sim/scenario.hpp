#pragma once
// A scenario: everything needed to fly one experiment, as plain values. Built from YAML
// by tf::scenario (libs/scenario), or by hand in tests. Nothing here does I/O.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tf/control/adaptive_geometric_controller.hpp"
#include "tf/control/controller.hpp"
#include "tf/control/reference_envelope.hpp"
#include "tf/disturbance/disturbance_set.hpp"
#include "tf/disturbance/source.hpp"
#include "tf/dynamics/plant.hpp"
#include "tf/dynamics/sensors.hpp"
#include "tf/dynamics/vehicle_params.hpp"
#include "tf/estimation/onboard_estimator.hpp"
#include "tf/params/fields.hpp"
#include "tf/sensors/sensor_params.hpp"
#include "tf/sim/learning_controller.hpp"
#include "tf/trajectory/trajectory.hpp"

namespace tf::sim {

/// Builds one disturbance source; called once per run so that stateful sources start fresh.
struct DisturbanceSourceSpec {
  std::string name;
  std::string type;  ///< as written in the scenario file, for logs
  std::function<std::unique_ptr<disturbance::DisturbanceSource>()> make;
};

/// A scheduled run-time switch of the ground-effect model (simSetGroundEffect).
struct GroundEffectSwitch {
  double time_s = 0.0;
  disturbance::GroundEffectModel model = disturbance::GroundEffectModel::kNone;
};

/// What a controller may need to know about the run it flies, beyond its gains.
struct ControllerContext {
  /// The run seed; a learning controller seeds its reservoir with learner_seed(run_seed).
  std::uint64_t run_seed = 1;
  /// T_s, the control period (the ESN labels (5.5) use it), s.
  double control_period_s = 0.01;
  /// True when a learner service trains the readout (the learning controller then only
  /// compensates and checks the snapshots offered to it).
  bool external_learner = false;
  /// Model file of the `fnn` controller (ControllerSettings::residual_model_path).
  std::string residual_model_path{};
  /// Frozen readout of the `esn-offline` controller (ControllerSettings::offline_readout_path).
  std::string offline_readout_path{};
};

/// Every controller a scenario may be flown with (`controllers.default`, `trustfly sim
/// --controller`, a fleet vehicle's `controller:`).
inline constexpr std::array<std::string_view, 8> kControllerNames{"none", "nominal",      "adaptive", "logmap",
                                                                  "esn",  "adaptive+esn", "fnn",      "esn-offline"};

/// The gains of every controller the scenario may be flown with; `trustfly sim
/// --controller` picks one by name, so comparisons use identical settings.
struct ControllerSettings {
  /// Default controller when none is named on the command line.
  std::string default_controller = "nominal";
  /// Gains and nominal model of the nominal law (5.6-5.9), stored as the adaptive
  /// controller's parameter set and interpreted by the controller factory.
  std::function<std::unique_ptr<control::Controller>(const std::string& name)> make;
  /// The factory with the run's context; ControllerRole uses it when set (else `make`).
  /// Needed by controllers with their own random stream or sample-time model (`esn`,
  /// `adaptive+esn`), which `make` refuses.
  std::function<std::unique_ptr<control::Controller>(const std::string& name, const ControllerContext& context)>
      make_for_run;
  /// The offline residual model the `fnn` controller loads (controllers.fnn.model, or
  /// `trustfly sim --model`); empty: none given.
  std::string residual_model_path;
  /// The frozen ESN readout the `esn-offline` controller loads (controllers.esn_offline.model,
  /// or `trustfly sim --readout-model`); empty: none given.
  std::string offline_readout_path;
  /// Rotor speeds for `controller: none` (open loop), rad/s.
  dynamics::RotorSpeeds open_loop_rotor_speed_radps{};
  /// controllers.esn as loaded (reservoir seed and T_s not yet set for a run): what
  /// make_for_run builds `esn` / `adaptive+esn` from, and what a learner service trains.
  LearningControllerParams learning;
};

/// The learning parameters of one run: controllers.esn with the reservoir seed
/// learner_seed(run_seed), T_s = the context's period and the learner placement. The
/// controller's local reservoir and a learner service both come from here, so their
/// fingerprints agree.
LearningControllerParams learning_params_for_run(const ControllerSettings& settings, const ControllerContext& context);

/// A result published for this scenario (e.g. the thesis's Table 5.2), printed beside ours.
struct PublishedResult {
  std::string controller;
  std::array<double, 3> mae_m{};
  std::string source;
};

/// A time span the summary reports separately (report_spans), e.g. in- and
/// out-of-distribution parts of a test period.
struct ReportSpan {
  double from_s = 0.0;
  double to_s = 0.0;
  std::string label;
};

/// What the controllers and the learner fly on (scenario key `state_source`).
enum class StateSource {
  kMeasured,   ///< the `sensors` model's output (the truth when `sensors: none`)
  kTruth,      ///< the true state, whatever sensors are modelled
  kEstimated,  ///< the error-state Kalman filter fed by `sensor_suite` (libs/estimation)
};

struct ScenarioSpec {
  std::string name;
  std::string source_file;  ///< where it came from (for messages and logs)
  std::uint32_t vehicle_id = 1;
  /// Where the whole flight was moved to (key offset_ned_m; already applied to the
  /// initial state and the trajectory), m.
  std::array<double, 3> offset_ned_m{};
  std::uint64_t seed = 1;
  std::uint32_t seed_count = 1;  ///< `trustfly sim` runs seed, seed+1, ...

  double duration_s = 10.0;
  double control_period_s = 0.01;

  std::string vehicle_name;
  dynamics::VehicleParams vehicle;
  dynamics::PlantOptions plant;
  dynamics::RigidBodyState initial_state;
  /// The envelope of external setpoints (the vehicle's `reference_envelope`, then the
  /// scenario's): the controller service refuses setpoints outside it.
  control::ReferenceEnvelopeParams reference_envelope;
  /// Unset: the controller sees the true state.
  std::optional<dynamics::SensorParams> sensors;
  /// The IMU, position source, barometer and yaw source of `state_source: estimated`.
  std::optional<sensors::SensorSuiteParams> sensor_suite;
  StateSource state_source = StateSource::kMeasured;
  /// The estimator's initial uncertainty (key `estimator`); its initial error is drawn
  /// from it.
  estimation::InitialUncertainty estimator_initial;

  disturbance::GroundEffectParams ground_effect;
  std::vector<GroundEffectSwitch> ground_effect_switches;
  std::vector<DisturbanceSourceSpec> disturbances;

  std::shared_ptr<const trajectory::Trajectory> trajectory;
  ControllerSettings controllers;

  std::vector<PublishedResult> published_results;
  /// Spans with their own MAE in the summary (empty: none).
  std::vector<ReportSpan> report_spans;

  /// Lockstep: how long the plant waits for a peer's sample before it gives up, s.
  double peer_timeout_s = 10.0;

  /// Number of control steps (duration / period, rounded).
  std::uint64_t step_count() const;
  /// Every declared field (kScenarioFields, kLockstepFields) in range; the plant options,
  /// sensors and controllers are validated by their own structs. Throws
  /// std::invalid_argument naming the key.
  void validate() const;
};

/// The scenario file's top-level numbers (the sections have their own declarations).
/// A scenario key belongs here, or in the table of the struct it fills.
inline constexpr params::Field<ScenarioSpec> kScenarioFields[] = {
    {"vehicle_id", "", &ScenarioSpec::vehicle_id, params::closed(0, 4294967295.0),
     "DDS key of the vehicle this run flies as"},
    {"seed", "", &ScenarioSpec::seed, params::non_negative(), "first run seed; run k uses seed + k"},
    {"seeds", "", &ScenarioSpec::seed_count, params::closed(1, 10000),
     "number of seeds `trustfly sim` flies and averages over"},
    {"duration_s", "s", &ScenarioSpec::duration_s, params::closed(1e-3, 1e6), "run length", true},
    {"control_period_s", "s", &ScenarioSpec::control_period_s, params::closed(1e-5, 1.0), "control period T_s",
     true},
};
/// lockstep: {...}
inline constexpr params::Field<ScenarioSpec> kLockstepFields[] = {
    {"peer_timeout_s", "s", &ScenarioSpec::peer_timeout_s, params::closed(0.01, 3600),
     "how long the plant waits for a peer's sample before it gives up"},
};

/// Derived per-purpose seeds, so one scenario seed fixes the whole run while the
/// random streams (sensors, turbulence, learner) stay independent.
std::uint64_t sensor_seed(std::uint64_t run_seed);
std::uint64_t disturbance_seed(std::uint64_t run_seed);
std::uint64_t learner_seed(std::uint64_t run_seed);
/// The sensor suite's noise and biases, and the estimator's initial error.
std::uint64_t sensor_suite_seed(std::uint64_t run_seed);
std::uint64_t estimator_seed(std::uint64_t run_seed);

}  // namespace tf::sim
