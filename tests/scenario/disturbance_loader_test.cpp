// The scenario-file form of every disturbance source and of ground effect: each type
// loads into the same source a hand-built parameter struct gives, the thesis scenario
// A written as YAML equals the presets, and every kind of mistake names file:line and
// the key path.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>

#include "../support/config_error.hpp"
#include "tf/config/yaml_node.hpp"
#include "tf/disturbance/constant_wrench.hpp"
#include "tf/disturbance/dryden_turbulence.hpp"
#include "tf/disturbance/gaussian_force.hpp"
#include "tf/disturbance/ground_effect.hpp"
#include "tf/disturbance/sinusoidal_wrench.hpp"
#include "tf/disturbance/thesis_scenarios.hpp"
#include "tf/scenario/disturbance_loader.hpp"

using tf::testing::config_error_of;

namespace {

using tf::config::ConfigError;
using tf::config::Node;
using tf::disturbance::GroundEffectModel;
using tf::disturbance::SourceOutput;
using tf::dynamics::RigidBodyState;
using tf::scenario::load_disturbances;
using tf::scenario::load_ground_effect;

constexpr double kPi = std::numbers::pi;

std::vector<tf::sim::DisturbanceSourceSpec> load(const std::string& text) {
  const Node root = Node::load_string(text, "x.yaml");
  return load_disturbances(root.child("disturbances"));
}

tf::scenario::GroundEffectConfig load_ge(const std::string& text, double radius_m = 0.1143,
                                         double spacing_m = 0.690) {
  const Node root = Node::load_string(text, "x.yaml");
  return load_ground_effect(root.child("ground_effect"), radius_m, spacing_m);
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "'" << (needle) << "' not in: " << (haystack)

SourceOutput eval_once(const tf::sim::DisturbanceSourceSpec& spec, double t_s) {
  return spec.make()->evaluate(t_s, RigidBodyState{});
}

void expect_vec_near(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol = 1e-12) {
  EXPECT_LT((a - b).norm(), tol) << "got " << a.transpose() << ", expected " << b.transpose();
}

// ---------------------------------------------------------------- each type loads

TEST(DisturbanceLoader, ConstantWind) {
  const auto specs = load(
      "disturbances:\n"
      "  - {name: breeze, type: constant_wind, wind_ned_mps: [3, -1.5, 0.25]}\n");
  ASSERT_EQ(specs.size(), 1u);
  EXPECT_EQ(specs[0].name, "breeze");
  EXPECT_EQ(specs[0].type, "constant_wind");
  const SourceOutput out = eval_once(specs[0], 7.0);
  expect_vec_near(out.wind_velocity_ned_mps, {3.0, -1.5, 0.25});
  expect_vec_near(out.force_ned_N, Eigen::Vector3d::Zero());
}

TEST(DisturbanceLoader, PeriodicWindNormalisesDirectionAndDefaultsPhase) {
  const auto specs = load(
      "disturbances:\n"
      "  - name: w\n"
      "    type: periodic_wind\n"
      "    direction_ned: [0, 3, 4]\n"
      "    mean_speed_mps: 1.0\n"
      "    amplitude_mps: 2.0\n"
      "    frequency_hz: 0.5\n");
  for (double t : {0.0, 0.3, 1.1, 4.75}) {
    const double speed = 1.0 + 2.0 * std::sin(2.0 * kPi * 0.5 * t);
    expect_vec_near(eval_once(specs[0], t).wind_velocity_ned_mps, speed * Eigen::Vector3d(0.0, 0.6, 0.8));
  }
  const auto phased = load(
      "disturbances:\n"
      "  - {name: w, type: periodic_wind, direction_ned: [1, 0, 0], mean_speed_mps: 0,\n"
      "     amplitude_mps: 1, frequency_hz: 1, phase_rad: 1.5707963267948966}\n");
  EXPECT_NEAR(eval_once(phased[0], 0.0).wind_velocity_ned_mps.x(), 1.0, 1e-12);  // sin(pi/2)
}

TEST(DisturbanceLoader, StepGustWithRampAndForever) {
  const auto specs = load(
      "disturbances:\n"
      "  - {name: g, type: step_gust, gust_ned_mps: [0, 4, 0], start_time_s: 2, ramp_time_s: 1,\n"
      "     hold_time_s: 3}\n"
      "  - {name: step, type: step_gust, gust_ned_mps: [2, 0, 0], start_time_s: 1, hold_time_s: forever}\n");
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_NEAR(eval_once(specs[0], 1.9).wind_velocity_ned_mps.y(), 0.0, 1e-12);
  EXPECT_NEAR(eval_once(specs[0], 2.5).wind_velocity_ned_mps.y(), 2.0, 1e-12);  // (1 - cos(pi/2)) / 2
  EXPECT_NEAR(eval_once(specs[0], 4.0).wind_velocity_ned_mps.y(), 4.0, 1e-12);
  EXPECT_NEAR(eval_once(specs[0], 6.5).wind_velocity_ned_mps.y(), 2.0, 1e-12);  // ramp down from 6 s
  EXPECT_NEAR(eval_once(specs[0], 7.5).wind_velocity_ned_mps.y(), 0.0, 1e-12);
  EXPECT_NEAR(eval_once(specs[1], 0.5).wind_velocity_ned_mps.x(), 0.0, 1e-12);
  EXPECT_NEAR(eval_once(specs[1], 1e4).wind_velocity_ned_mps.x(), 2.0, 1e-12);
}

TEST(DisturbanceLoader, DrydenLowAltitudeMatchesHandBuiltSource) {
  const auto specs = load(
      "disturbances:\n"
      "  - name: turb\n"
      "    type: dryden\n"
      "    wind_speed_at_6m_mps: 15.4\n"
      "    mean_wind_ned_mps: [2, 1, 0]\n"
      "    min_airspeed_mps: 0.5\n");
  tf::disturbance::DrydenParams p;
  p.wind_speed_at_6m_mps = 15.4;
  p.mean_wind_ned_mps = Eigen::Vector3d(2.0, 1.0, 0.0);
  p.min_airspeed_mps = 0.5;
  tf::disturbance::DrydenTurbulence expected(p);
  auto made = specs[0].make();
  auto* dryden = dynamic_cast<tf::disturbance::DrydenTurbulence*>(made.get());
  ASSERT_NE(dryden, nullptr);

  RigidBodyState state;
  state.position_ned_m = Eigen::Vector3d(0.0, 0.0, -20.0);
  const auto scales = dryden->scales(state);
  const auto reference = tf::disturbance::dryden_low_altitude_scales(20.0, 15.4);
  expect_vec_near(scales.sigma_uvw_mps, reference.sigma_uvw_mps);
  expect_vec_near(scales.length_uvw_m, reference.length_uvw_m);

  // Same parameters, same seed: the same sample path.
  made->reseed(42);
  expected.reseed(42);
  for (int k = 0; k < 50; ++k) {
    made->advance(0.01, state);
    expected.advance(0.01, state);
  }
  expect_vec_near(made->evaluate(0.5, state).wind_velocity_ned_mps,
                  expected.evaluate(0.5, state).wind_velocity_ned_mps, 0.0 + 1e-15);
}

TEST(DisturbanceLoader, DrydenFixedScalesAndFreshSourcePerMake) {
  const auto specs = load(
      "disturbances:\n"
      "  - name: turb\n"
      "    type: dryden\n"
      "    mode: fixed\n"
      "    sigma_uvw_mps: [1.5, 1.0, 0.5]\n"
      "    length_uvw_m: [533.4, 533.4, 300]\n");
  auto first = specs[0].make();
  auto* dryden = dynamic_cast<tf::disturbance::DrydenTurbulence*>(first.get());
  ASSERT_NE(dryden, nullptr);
  const auto scales = dryden->scales(RigidBodyState{});
  expect_vec_near(scales.sigma_uvw_mps, {1.5, 1.0, 0.5});
  expect_vec_near(scales.length_uvw_m, {533.4, 533.4, 300.0});

  // make() must not hand out a shared, already advanced source.
  const RigidBodyState state;
  first->reseed(3);
  const Eigen::Vector3d at_start = first->evaluate(0.0, state).wind_velocity_ned_mps;
  for (int k = 0; k < 20; ++k) first->advance(0.05, state);
  EXPECT_GT((first->evaluate(1.0, state).wind_velocity_ned_mps - at_start).norm(), 1e-6);
  auto second = specs[0].make();
  second->reseed(3);
  expect_vec_near(second->evaluate(0.0, state).wind_velocity_ned_mps, at_start, 0.0 + 1e-15);
}

TEST(DisturbanceLoader, ConstantWrenchEitherPartOptional) {
  const auto specs = load(
      "disturbances:\n"
      "  - {name: both, type: constant_wrench, force_ned_N: [1, 2, 3], torque_body_Nm: [0.1, 0, -0.2]}\n"
      "  - {name: torque_only, type: constant_wrench, torque_body_Nm: [0, 0.5, 0]}\n");
  const SourceOutput both = eval_once(specs[0], 3.0);
  expect_vec_near(both.force_ned_N, {1.0, 2.0, 3.0});
  expect_vec_near(both.torque_body_Nm, {0.1, 0.0, -0.2});
  const SourceOutput torque_only = eval_once(specs[1], 3.0);
  expect_vec_near(torque_only.force_ned_N, Eigen::Vector3d::Zero());
  expect_vec_near(torque_only.torque_body_Nm, {0.0, 0.5, 0.0});
}

TEST(DisturbanceLoader, SinusoidalWrenchPerAxis) {
  const auto specs = load(
      "disturbances:\n"
      "  - name: s\n"
      "    type: sinusoidal_wrench\n"
      "    force_ned_N:\n"
      "      offset: [1, 0, -1]\n"
      "      amplitude: [2, 3, 0]\n"
      "      frequency_hz: [0.5, 2, 0]\n"
      "      phase_rad: [0, 1, 0]\n");
  for (double t : {0.0, 0.21, 1.3}) {
    const Eigen::Vector3d expected(1.0 + 2.0 * std::sin(2.0 * kPi * 0.5 * t),
                                   3.0 * std::sin(2.0 * kPi * 2.0 * t + 1.0), -1.0);
    const SourceOutput out = eval_once(specs[0], t);
    expect_vec_near(out.force_ned_N, expected);
    expect_vec_near(out.torque_body_Nm, Eigen::Vector3d::Zero());
  }
}

TEST(DisturbanceLoader, GaussianForceEqualsScenarioBPreset) {
  const auto specs = load(
      "disturbances:\n"
      "  - name: wind_force\n"
      "    type: gaussian_force\n"
      "    pulses_ned:\n"
      "      x:\n"
      "        - {amplitude_N: 35, mean_s: 3, sigma_s: 10}\n"
      "        - {amplitude_N: 20, mean_s: 5, sigma_s: 5}\n"
      "      y:\n"
      "        - {amplitude_N: 20, mean_s: 10, sigma_s: 5}\n"
      "        - {amplitude_N: 30, mean_s: 35, sigma_s: 4}\n");
  const tf::disturbance::GaussianForce preset(tf::disturbance::thesis_scenario_b_force());
  for (double t : {0.0, 3.0, 9.5, 20.0, 35.0, 38.2}) {
    expect_vec_near(eval_once(specs[0], t).force_ned_N, preset.force_ned_N(t));
  }
  // Independent check of (5.15) at the x peak region: t = 3.
  const double fx = 35.0 + 20.0 * std::exp(-4.0 / 50.0);
  EXPECT_NEAR(eval_once(specs[0], 3.0).force_ned_N.x(), fx, 1e-12);
}

TEST(DisturbanceLoader, ScenarioAYamlEqualsThesisPresets) {
  // Thesis 5.6.3: f_a = [5, 3, 0] N, tau_a = [2 sin(2 pi t), -2 sin(2 pi t), 0] N m.
  const auto specs = load(
      "disturbances:\n"
      "  - name: force\n"
      "    type: constant_wrench\n"
      "    force_ned_N: [5, 3, 0]\n"
      "  - name: torque\n"
      "    type: sinusoidal_wrench\n"
      "    torque_body_Nm:\n"
      "      amplitude: [2, -2, 0]\n"
      "      frequency_hz: [1, 1, 0]\n");
  ASSERT_EQ(specs.size(), 2u);
  EXPECT_EQ(specs[0].name, "force");
  EXPECT_EQ(specs[1].name, "torque");
  const tf::disturbance::ConstantWrench force(tf::disturbance::thesis_scenario_a_force());
  const tf::disturbance::SinusoidalWrench torque(tf::disturbance::thesis_scenario_a_torque());
  const RigidBodyState state;
  for (double t : {0.0, 0.125, 0.25, 0.6, 1.75, 12.345}) {
    const SourceOutput f = eval_once(specs[0], t);
    const SourceOutput tau = eval_once(specs[1], t);
    expect_vec_near(f.force_ned_N, force.evaluate(t, state).force_ned_N);
    expect_vec_near(f.torque_body_Nm, force.evaluate(t, state).torque_body_Nm);
    expect_vec_near(tau.torque_body_Nm, torque.evaluate(t, state).torque_body_Nm);
    expect_vec_near(tau.force_ned_N, torque.evaluate(t, state).force_ned_N);
    const double s = std::sin(2.0 * kPi * t);
    expect_vec_near(tau.torque_body_Nm, {2.0 * s, -2.0 * s, 0.0});
    expect_vec_near(f.force_ned_N, {5.0, 3.0, 0.0});
  }
}

TEST(DisturbanceLoader, EmptyListIsNoDisturbance) {
  EXPECT_TRUE(load("disturbances: []\n").empty());
}

// ---------------------------------------------------------------- errors

TEST(DisturbanceLoaderErrors, UnknownType) {
  const std::string e = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - name: a\n"
        "    type: hurricane\n");
  });
  EXPECT_CONTAINS(e, "x.yaml:3:");
  EXPECT_CONTAINS(e, "'disturbances[0].type'");
  EXPECT_CONTAINS(e, "hurricane");
  EXPECT_CONTAINS(e, "constant_wrench");
}

TEST(DisturbanceLoaderErrors, UnknownKeyNamesLineAndSuggests) {
  const std::string e = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - name: ok\n"
        "    type: constant_wind\n"
        "    wind_ned_mps: [1, 0, 0]\n"
        "  - name: force\n"
        "    type: constant_wrench\n"
        "    forse_ned_N: [5, 3, 0]\n");
  });
  EXPECT_CONTAINS(e, "x.yaml:7:");
  EXPECT_CONTAINS(e, "unknown key 'forse_ned_N'");
  EXPECT_CONTAINS(e, "'disturbances[1]'");
  EXPECT_CONTAINS(e, "did you mean 'force_ned_N'");
}

TEST(DisturbanceLoaderErrors, KeyOfTheOtherDrydenModeIsUnknown) {
  const std::string e = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - name: t\n"
        "    type: dryden\n"
        "    wind_speed_at_6m_mps: 7.7\n"
        "    sigma_uvw_mps: [1, 1, 1]\n");
  });
  EXPECT_CONTAINS(e, "x.yaml:5:");
  EXPECT_CONTAINS(e, "unknown key 'sigma_uvw_mps'");
}

TEST(DisturbanceLoaderErrors, OutOfRangeScalar) {
  const std::string e = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - name: w\n"
        "    type: periodic_wind\n"
        "    direction_ned: [1, 0, 0]\n"
        "    mean_speed_mps: 2.5\n"
        "    amplitude_mps: 2.5\n"
        "    frequency_hz: 500\n");
  });
  EXPECT_CONTAINS(e, "x.yaml:7:");
  EXPECT_CONTAINS(e, "'disturbances[0].frequency_hz'");
  EXPECT_CONTAINS(e, "expected a number in [0, 100], got 500");
}

TEST(DisturbanceLoaderErrors, OutOfRangeVectorEntryNamesTheEntry) {
  const std::string e = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - name: w\n"
        "    type: constant_wind\n"
        "    wind_ned_mps: [1, 0, 70]\n");
  });
  EXPECT_CONTAINS(e, "x.yaml:4:");
  EXPECT_CONTAINS(e, "'disturbances[0].wind_ned_mps[2]'");
  EXPECT_CONTAINS(e, "got 70");
}

TEST(DisturbanceLoaderErrors, PhaseInDegreesIsOutOfRange) {
  const std::string e = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - name: s\n"
        "    type: sinusoidal_wrench\n"
        "    torque_body_Nm:\n"
        "      amplitude: [1, 1, 1]\n"
        "      frequency_hz: [1, 1, 1]\n"
        "      phase_rad: [0, 90, 0]\n");
  });
  EXPECT_CONTAINS(e, "x.yaml:7:");
  EXPECT_CONTAINS(e, "'disturbances[0].torque_body_Nm.phase_rad[1]'");
}

TEST(DisturbanceLoaderErrors, WrongVectorLength) {
  const std::string e = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - name: f\n"
        "    type: constant_wrench\n"
        "    force_ned_N: [5, 3]\n");
  });
  EXPECT_CONTAINS(e, "x.yaml:4:");
  EXPECT_CONTAINS(e, "'disturbances[0].force_ned_N'");
  EXPECT_CONTAINS(e, "expected 3 numbers, got 2");
}

TEST(DisturbanceLoaderErrors, DuplicateNameAtTheSecondElement) {
  const std::string e = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - name: force\n"
        "    type: constant_wrench\n"
        "    force_ned_N: [5, 3, 0]\n"
        "  - name: force\n"
        "    type: constant_wrench\n"
        "    torque_body_Nm: [0, 0, 1]\n");
  });
  EXPECT_CONTAINS(e, "x.yaml:5:");
  EXPECT_CONTAINS(e, "'disturbances[1].name'");
  EXPECT_CONTAINS(e, "duplicate disturbance name 'force'");
  EXPECT_CONTAINS(e, "x.yaml:2:");  // where the first one is
}

TEST(DisturbanceLoaderErrors, MissingOrEmptyName) {
  const std::string missing = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - type: constant_wind\n"
        "    wind_ned_mps: [1, 0, 0]\n");
  });
  EXPECT_CONTAINS(missing, "x.yaml:2:");
  EXPECT_CONTAINS(missing, "'disturbances[0].name': required key is missing");
  const std::string empty = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - {name: '', type: constant_wind, wind_ned_mps: [1, 0, 0]}\n");
  });
  EXPECT_CONTAINS(empty, "x.yaml:2:");
  EXPECT_CONTAINS(empty, "'disturbances[0].name'");
  EXPECT_CONTAINS(empty, "non-empty");
}

TEST(DisturbanceLoaderErrors, ValidateFailureIsReportedAtTheElement) {
  // Every entry is in range, but a zero direction has no meaning: PeriodicWindParams::validate.
  const std::string e = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - name: a\n"
        "    type: constant_wind\n"
        "    wind_ned_mps: [0, 0, 0]\n"
        "  - name: w\n"
        "    type: periodic_wind\n"
        "    direction_ned: [0, 0, 0]\n"
        "    mean_speed_mps: 1\n"
        "    amplitude_mps: 1\n"
        "    frequency_hz: 1\n");
  });
  EXPECT_CONTAINS(e, "x.yaml:5:");
  EXPECT_CONTAINS(e, "'disturbances[1]'");
  EXPECT_CONTAINS(e, "PeriodicWindParams.direction_ned");
}

TEST(DisturbanceLoaderErrors, WrenchWithNeitherPartAndGaussianWithoutPulses) {
  const std::string wrench = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - {name: f, type: constant_wrench}\n");
  });
  EXPECT_CONTAINS(wrench, "x.yaml:2:");
  EXPECT_CONTAINS(wrench, "'force_ned_N' and/or 'torque_body_Nm'");
  const std::string gaussian = config_error_of([] {
    (void)load(
        "disturbances:\n"
        "  - name: g\n"
        "    type: gaussian_force\n"
        "    pulses_ned:\n"
        "      x: []\n");
  });
  EXPECT_CONTAINS(gaussian, "x.yaml:5:");
  EXPECT_CONTAINS(gaussian, "'disturbances[0].pulses_ned'");
  EXPECT_CONTAINS(gaussian, "at least one pulse");
}

TEST(DisturbanceLoaderErrors, NotASequence) {
  const std::string e = config_error_of([] { (void)load("disturbances:\n  force: 1\n"); });
  EXPECT_CONTAINS(e, "x.yaml:2:");
  EXPECT_CONTAINS(e, "'disturbances'");
  EXPECT_CONTAINS(e, "expected a sequence");
}

// ---------------------------------------------------------------- ground effect

TEST(GroundEffectLoader, ConyersWithVehicleGeometry) {
  const auto ge = load_ge(
      "ground_effect:\n"
      "  model: conyers\n"
      "  rotor_height_above_com_m: 0.05\n"
      "  max_thrust_ratio: 1.5\n",
      0.12, 0.5);
  EXPECT_EQ(ge.params.model, GroundEffectModel::kConyers);
  EXPECT_DOUBLE_EQ(ge.params.prop_radius_m, 0.12);
  EXPECT_DOUBLE_EQ(ge.params.prop_spacing_m, 0.5);
  EXPECT_DOUBLE_EQ(ge.params.rotor_height_above_com_m, 0.05);
  EXPECT_DOUBLE_EQ(ge.params.max_thrust_ratio, 1.5);
  EXPECT_TRUE(ge.switches.empty());

  // The loaded parameters drive the model exactly as hand-set ones do.
  tf::disturbance::GroundEffectParams p;
  p.model = GroundEffectModel::kConyers;
  p.prop_radius_m = 0.12;
  p.prop_spacing_m = 0.5;
  p.rotor_height_above_com_m = 0.05;
  p.max_thrust_ratio = 1.5;
  const tf::disturbance::GroundEffect direct(p);
  const tf::disturbance::GroundEffect loaded(ge.params);
  for (double z : {0.04, 0.1, 0.3, 1.0}) {
    EXPECT_DOUBLE_EQ(loaded.thrust_ratio_at_height(z), direct.thrust_ratio_at_height(z));
  }
}

TEST(GroundEffectLoader, DefaultsAndGeometryOverride) {
  const auto none = load_ge("ground_effect: {model: none}\n");
  EXPECT_EQ(none.params.model, GroundEffectModel::kNone);
  EXPECT_DOUBLE_EQ(none.params.rotor_height_above_com_m, 0.0);
  EXPECT_TRUE(std::isinf(none.params.max_thrust_ratio));
  EXPECT_DOUBLE_EQ(none.params.prop_radius_m, 0.1143);

  const auto cb = load_ge("ground_effect: {model: cheeseman_bennett, prop_radius_m: 0.2, prop_spacing_m: 0.9}\n",
                          0.1143, 0.690);
  EXPECT_EQ(cb.params.model, GroundEffectModel::kCheesemanBennett);
  EXPECT_DOUBLE_EQ(cb.params.prop_radius_m, 0.2);
  EXPECT_DOUBLE_EQ(cb.params.prop_spacing_m, 0.9);
  // (A.1) at Z/R = 1: 1 / (1 - 1/16) = 16/15.
  EXPECT_NEAR(tf::disturbance::GroundEffect(cb.params).thrust_ratio_at_height(0.2), 16.0 / 15.0, 1e-12);
}

TEST(GroundEffectLoader, SwitchesParseInOrder) {
  const auto ge = load_ge(
      "ground_effect:\n"
      "  model: none\n"
      "  switches:\n"
      "    - {time_s: 5.0, model: conyers}\n"
      "    - {time_s: 7.5, model: cheeseman_bennett}\n"
      "    - {time_s: 12, model: none}\n");
  ASSERT_EQ(ge.switches.size(), 3u);
  EXPECT_DOUBLE_EQ(ge.switches[0].time_s, 5.0);
  EXPECT_EQ(ge.switches[0].model, GroundEffectModel::kConyers);
  EXPECT_DOUBLE_EQ(ge.switches[1].time_s, 7.5);
  EXPECT_EQ(ge.switches[1].model, GroundEffectModel::kCheesemanBennett);
  EXPECT_DOUBLE_EQ(ge.switches[2].time_s, 12.0);
  EXPECT_EQ(ge.switches[2].model, GroundEffectModel::kNone);
}

TEST(GroundEffectLoaderErrors, BadModel) {
  const std::string e = config_error_of([] { (void)load_ge("ground_effect:\n  model: airsim\n"); });
  EXPECT_CONTAINS(e, "x.yaml:2:");
  EXPECT_CONTAINS(e, "'ground_effect.model'");
  EXPECT_CONTAINS(e, "cheeseman_bennett");
  const std::string in_switch = config_error_of([] {
    (void)load_ge(
        "ground_effect:\n"
        "  model: none\n"
        "  switches:\n"
        "    - {time_s: 1, model: 2}\n");
  });
  EXPECT_CONTAINS(in_switch, "x.yaml:4:");
  EXPECT_CONTAINS(in_switch, "'ground_effect.switches[0].model'");
}

TEST(GroundEffectLoaderErrors, SwitchTimesMustIncreaseStrictly) {
  const std::string decreasing = config_error_of([] {
    (void)load_ge(
        "ground_effect:\n"
        "  model: none\n"
        "  switches:\n"
        "    - {time_s: 5, model: conyers}\n"
        "    - {time_s: 3, model: none}\n");
  });
  EXPECT_CONTAINS(decreasing, "x.yaml:5:");
  EXPECT_CONTAINS(decreasing, "'ground_effect.switches[1].time_s'");
  EXPECT_CONTAINS(decreasing, "increase strictly");
  const std::string equal = config_error_of([] {
    (void)load_ge(
        "ground_effect:\n"
        "  model: none\n"
        "  switches:\n"
        "    - {time_s: 5, model: conyers}\n"
        "    - {time_s: 5, model: none}\n");
  });
  EXPECT_CONTAINS(equal, "x.yaml:5:");
  const std::string negative = config_error_of([] {
    (void)load_ge(
        "ground_effect:\n"
        "  model: none\n"
        "  switches:\n"
        "    - {time_s: -1, model: conyers}\n");
  });
  EXPECT_CONTAINS(negative, "x.yaml:4:");
  EXPECT_CONTAINS(negative, "'ground_effect.switches[0].time_s'");
}

TEST(GroundEffectLoaderErrors, UnknownKeyOutOfRangeAndBadVehicleGeometry) {
  const std::string typo =
      config_error_of([] { (void)load_ge("ground_effect:\n  model: none\n  max_thrust_ratoi: 2\n"); });
  EXPECT_CONTAINS(typo, "x.yaml:3:");
  EXPECT_CONTAINS(typo, "'ground_effect'");
  EXPECT_CONTAINS(typo, "did you mean 'max_thrust_ratio'");
  const std::string range =
      config_error_of([] { (void)load_ge("ground_effect:\n  model: none\n  max_thrust_ratio: 0.5\n"); });
  EXPECT_CONTAINS(range, "x.yaml:3:");
  EXPECT_CONTAINS(range, "'ground_effect.max_thrust_ratio'");
  // A bad radius from the vehicle is caught by GroundEffectParams::validate at the mapping.
  const std::string geometry = config_error_of([] { (void)load_ge("ground_effect:\n  model: conyers\n", -0.1, 0.69); });
  EXPECT_CONTAINS(geometry, "x.yaml:2:");
  EXPECT_CONTAINS(geometry, "'ground_effect'");
  EXPECT_CONTAINS(geometry, "GroundEffectParams.prop_radius_m");
}

TEST(GroundEffectLoader, ModelNames) {
  EXPECT_EQ(tf::scenario::ground_effect_model_name(GroundEffectModel::kNone), "none");
  EXPECT_EQ(tf::scenario::ground_effect_model_name(GroundEffectModel::kCheesemanBennett), "cheeseman_bennett");
  EXPECT_EQ(tf::scenario::ground_effect_model_name(GroundEffectModel::kConyers), "conyers");
}

}  // namespace
