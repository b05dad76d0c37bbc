// Composition: totals equal the sum of the reported components; ground effect switch;
// thesis scenarios; evaluate/advance ordering and seeding.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <stdexcept>

#include "tf/disturbance/constant_wind.hpp"
#include "tf/disturbance/disturbance_set.hpp"
#include "tf/disturbance/dryden_turbulence.hpp"
#include "tf/disturbance/periodic_wind.hpp"
#include "tf/disturbance/step_gust.hpp"
#include "tf/disturbance/thesis_scenarios.hpp"

namespace tf::disturbance {
namespace {

constexpr double kPi = std::numbers::pi;

DisturbanceSet make_mixed_set(std::uint64_t seed) {
  GroundEffectParams ge;
  ge.model = GroundEffectModel::kConyers;
  DisturbanceSet set(ge);
  set.add("periodic", std::make_unique<PeriodicWind>(thesis_periodic_wind_fig_3_6()));
  ConstantWindParams cw;
  cw.wind_ned_mps = Eigen::Vector3d(0.0, 1.0, 0.0);
  set.add("steady", std::make_unique<ConstantWind>(cw));
  set.add("force", std::make_unique<ConstantWrench>(thesis_scenario_a_force()));
  set.add("torque", std::make_unique<SinusoidalWrench>(thesis_scenario_a_torque()));
  set.add("gust", std::make_unique<StepGust>(StepGustParams{}));
  DrydenParams dp;
  dp.seed = seed;
  set.add("dryden", std::make_unique<DrydenTurbulence>(dp));
  return set;
}

dynamics::RigidBodyState state_at_height(double z_up_m) {
  dynamics::RigidBodyState s;
  s.position_ned_m = Eigen::Vector3d(1.0, 2.0, -z_up_m);
  s.velocity_ned_mps = Eigen::Vector3d(2.0, 0.0, 0.0);
  return s;
}

TEST(DisturbanceSet, TotalIsSumOfComponents) {
  DisturbanceSet set = make_mixed_set(5);
  DisturbanceSample sample;
  const auto s = state_at_height(0.5 * 0.1143);
  for (int k = 0; k < 500; ++k) {
    const double t = 0.02 * k;
    set.step(t, 0.02, s, sample);
    ASSERT_EQ(sample.components.size(), 6u);
    Eigen::Vector3d f = Eigen::Vector3d::Zero(), tau = f, w = f;
    for (const auto& c : sample.components) {
      f += c.output.force_ned_N;
      tau += c.output.torque_body_Nm;
      w += c.output.wind_velocity_ned_mps;
    }
    EXPECT_EQ(sample.total.force_ned_N, f);
    EXPECT_EQ(sample.total.torque_body_Nm, tau);
    EXPECT_EQ(sample.total.wind_velocity_ned_mps, w);
    EXPECT_NEAR(sample.total.thrust_ratio, 1.1404, 1e-4);  // Conyers at Z/R = 0.5
    // Per-source values where they are known in closed form.
    EXPECT_NEAR(sample.components[0].output.wind_velocity_ned_mps.x(),
                2.5 * std::sin(kPi * t / 5.0) + 2.5, 1e-13);
    EXPECT_EQ(sample.components[1].output.wind_velocity_ned_mps, Eigen::Vector3d(0, 1, 0));
    EXPECT_NEAR(sample.components[3].output.torque_body_Nm.x(), 2.0 * std::sin(2.0 * kPi * t),
                1e-12);
  }
  EXPECT_EQ(sample.components[5].name, "dryden");
  EXPECT_EQ(set.names().size(), 6u);
  EXPECT_NEAR(sample.height_above_ground_m, 0.5 * 0.1143, 1e-15);
  EXPECT_EQ(sample.ground_effect_model, GroundEffectModel::kConyers);
}

TEST(DisturbanceSet, GroundEffectSwitchAtRunTime) {
  DisturbanceSet set = make_thesis_scenario_a();
  const auto s = state_at_height(0.3 * 0.1143);
  EXPECT_EQ(set.evaluate(0.0, s).total.thrust_ratio, 1.0);
  set.set_ground_effect_model_id(1);
  EXPECT_NEAR(set.evaluate(0.0, s).total.thrust_ratio, 3.2727, 1e-4);
  set.set_ground_effect_model_id(2);
  EXPECT_NEAR(set.evaluate(0.0, s).total.thrust_ratio, 1.2134, 1e-4);
  set.set_ground_effect_model(GroundEffectModel::kNone);
  EXPECT_EQ(set.evaluate(0.0, s).total.thrust_ratio, 1.0);
  EXPECT_THROW(set.set_ground_effect_model_id(9), std::invalid_argument);
}

TEST(DisturbanceSet, ThesisScenarios) {
  const auto s = state_at_height(5.0);
  const DisturbanceSet a = make_thesis_scenario_a();
  const DisturbanceSample sa = a.evaluate(0.125, s);
  EXPECT_EQ(sa.total.force_ned_N, Eigen::Vector3d(5.0, 3.0, 0.0));
  EXPECT_NEAR(sa.total.torque_body_Nm.x(), 2.0 * std::sin(kPi / 4.0), 1e-14);
  EXPECT_NEAR(sa.total.torque_body_Nm.y(), -2.0 * std::sin(kPi / 4.0), 1e-14);
  EXPECT_EQ(sa.total.wind_velocity_ned_mps.norm(), 0.0);
  const DisturbanceSet b = make_thesis_scenario_b();
  const DisturbanceSample sb = b.evaluate(3.0, s);
  EXPECT_NEAR(sb.total.force_ned_N.x(), 35.0 + 20.0 * std::exp(-4.0 / 50.0), 1e-12);
  EXPECT_EQ(sb.total.force_ned_N.z(), 0.0);
}

TEST(DisturbanceSet, StepEvaluatesBeforeAdvancing) {
  DisturbanceSet set = make_mixed_set(9);
  const auto s = state_at_height(10.0);
  const DisturbanceSample before = set.evaluate(0.0, s);
  DisturbanceSample stepped;
  set.step(0.0, 0.02, s, stepped);
  EXPECT_EQ(stepped.total.wind_velocity_ned_mps, before.total.wind_velocity_ned_mps);
  const DisturbanceSample after = set.evaluate(0.0, s);
  EXPECT_NE(after.components[5].output.wind_velocity_ned_mps,
            before.components[5].output.wind_velocity_ned_mps);  // Dryden moved on
  EXPECT_THROW(set.advance(0.0, s), std::invalid_argument);
}

TEST(DisturbanceSet, SeedDeterminism) {
  const auto s = state_at_height(10.0);
  auto trace = [&](DisturbanceSet& set) {
    std::vector<Eigen::Vector3d> out;
    DisturbanceSample sample;
    for (int k = 0; k < 1000; ++k) {
      set.step(0.01 * k, 0.01, s, sample);
      out.push_back(sample.total.wind_velocity_ned_mps);
    }
    return out;
  };
  DisturbanceSet a = make_mixed_set(1);
  DisturbanceSet b = make_mixed_set(1);
  DisturbanceSet c = make_mixed_set(2);
  const auto ta = trace(a);
  EXPECT_EQ(ta, trace(b));
  EXPECT_NE(ta, trace(c));
  // Set-level reseed: same seed, same trace; differs from the construction seed.
  a.reseed(77);
  b.reseed(77);
  const auto ra = trace(a);
  EXPECT_EQ(ra, trace(b));
  EXPECT_NE(ra, ta);
  EXPECT_NE(splitmix64(77), splitmix64(78));
}

TEST(DisturbanceSet, RejectsBadNames) {
  DisturbanceSet set;
  set.add("a", std::make_unique<ConstantWind>(ConstantWindParams{}));
  EXPECT_THROW(set.add("a", std::make_unique<ConstantWind>(ConstantWindParams{})),
               std::invalid_argument);
  EXPECT_THROW(set.add("", std::make_unique<ConstantWind>(ConstantWindParams{})),
               std::invalid_argument);
  EXPECT_THROW(set.add("b", nullptr), std::invalid_argument);
  EXPECT_NE(set.find("a"), nullptr);
  EXPECT_EQ(set.find("zzz"), nullptr);
  EXPECT_EQ(set.size(), 1u);
}

}  // namespace
}  // namespace tf::disturbance
