// Ground effect (App. A): reference values of the digest, clamps, run-time switching.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tf/disturbance/ground_effect.hpp"

namespace tf::disturbance {
namespace {

// L = 690 mm, R = 114.3 mm (AirSim quad, Table 3.1): values of the digest, 4 decimals.
struct Reference {
  double x;
  double conyers;
  double cheeseman_bennett;
};
constexpr Reference kReference[] = {
    {0.3, 1.2134, 3.2727}, {0.5, 1.1404, 1.3333}, {1.0, 1.0236, 1.0667},
    {2.0, 1.0092, 1.0159}, {5.0, 1.0395, 1.0025},
};
constexpr double kRefTol = 1e-4;  // the reference values are rounded to 4 decimals

GroundEffect make(GroundEffectModel model) {
  GroundEffectParams p;
  p.model = model;
  p.prop_radius_m = 0.1143;
  p.prop_spacing_m = 0.690;
  return GroundEffect(p);
}

TEST(GroundEffect, RawFormulasMatchReferenceValues) {
  const auto c = ConyersCoefficients::from_geometry(690.0, 114.3);
  for (const auto& r : kReference) {
    EXPECT_NEAR(conyers_ratio(r.x, c), r.conyers, kRefTol) << "x " << r.x;
    EXPECT_NEAR(cheeseman_bennett_ratio(r.x), r.cheeseman_bennett, kRefTol) << "x " << r.x;
  }
}

TEST(GroundEffect, CheesemanBennettClosedForm) {
  // (A.1) at x = Z/R: 16 x^2 / (16 x^2 - 1); exact values at x = 0.5 and 1.
  EXPECT_DOUBLE_EQ(cheeseman_bennett_ratio(0.5), 4.0 / 3.0);
  EXPECT_DOUBLE_EQ(cheeseman_bennett_ratio(1.0), 16.0 / 15.0);
}

TEST(GroundEffect, ModelsThroughHeightMatchReferenceValues) {
  const GroundEffect conyers = make(GroundEffectModel::kConyers);
  const GroundEffect cb = make(GroundEffectModel::kCheesemanBennett);
  const GroundEffect none = make(GroundEffectModel::kNone);
  for (const auto& r : kReference) {
    const double Z_m = r.x * 0.1143;
    EXPECT_NEAR(conyers.thrust_ratio_at_height(Z_m), r.conyers, kRefTol);
    EXPECT_NEAR(cb.thrust_ratio_at_height(Z_m), r.cheeseman_bennett, kRefTol);
    EXPECT_EQ(none.thrust_ratio_at_height(Z_m), 1.0);
  }
}

TEST(GroundEffect, RatioIsOneOutsideWindow) {
  const double R = 0.1143;
  for (auto model : {GroundEffectModel::kConyers, GroundEffectModel::kCheesemanBennett}) {
    const GroundEffect ge = make(model);
    for (double x : {-1.0, 0.0, 0.1, 0.2499, 10.0001, 20.0, 1e6}) {
      EXPECT_EQ(ge.thrust_ratio_at_height(x * R), 1.0) << "x " << x;
    }
    EXPECT_EQ(ge.thrust_ratio_at_height(std::nan("")), 1.0);
    EXPECT_NE(ge.thrust_ratio_at_height(9.999 * R), 1.0);
  }
  // Edges: Conyers is evaluated at 0.25 and 10 (inclusive window); A.1 has its pole at
  // 0.25 and requires Z/R > 0.25, so it returns 1 there.
  const GroundEffect conyers = make(GroundEffectModel::kConyers);
  const auto c = ConyersCoefficients::from_geometry(690.0, 114.3);
  EXPECT_DOUBLE_EQ(conyers.thrust_ratio_at_height(0.25 * R), conyers_ratio(0.25, c));
  EXPECT_DOUBLE_EQ(conyers.thrust_ratio_at_height(10.0 * R), conyers_ratio(10.0, c));
  EXPECT_EQ(make(GroundEffectModel::kCheesemanBennett).thrust_ratio_at_height(0.25 * R), 1.0);
}

TEST(GroundEffect, HeightFromNedStateAndCap) {
  GroundEffectParams p;
  p.model = GroundEffectModel::kCheesemanBennett;
  p.rotor_height_above_com_m = 0.02;
  p.max_thrust_ratio = 2.0;
  const GroundEffect ge(p);
  dynamics::RigidBodyState s;
  s.position_ned_m = Eigen::Vector3d(3.0, -4.0, -(0.5 * 0.1143 - 0.02));  // Z/R = 0.5
  EXPECT_NEAR(ge.height_above_ground_m(s), 0.5 * 0.1143, 1e-15);
  EXPECT_NEAR(ge.thrust_ratio(s), 4.0 / 3.0, 1e-12);
  s.position_ned_m.z() = -(0.3 * 0.1143 - 0.02);  // Z/R = 0.3: 3.27 capped at 2
  EXPECT_EQ(ge.thrust_ratio(s), 2.0);
}

TEST(GroundEffect, RunTimeSwitchById) {
  GroundEffect ge = make(GroundEffectModel::kNone);
  const double Z_m = 0.5 * 0.1143;
  EXPECT_EQ(ge.thrust_ratio_at_height(Z_m), 1.0);
  ge.set_model_id(1);
  EXPECT_EQ(ge.model(), GroundEffectModel::kCheesemanBennett);
  EXPECT_NEAR(ge.thrust_ratio_at_height(Z_m), 1.3333, kRefTol);
  ge.set_model_id(2);
  EXPECT_NEAR(ge.thrust_ratio_at_height(Z_m), 1.1404, kRefTol);
  ge.set_model_id(0);
  EXPECT_EQ(ge.thrust_ratio_at_height(Z_m), 1.0);
  EXPECT_THROW(ge.set_model_id(3), std::invalid_argument);
  EXPECT_THROW(ge.set_model_id(-1), std::invalid_argument);
  EXPECT_EQ(ge.model(), GroundEffectModel::kNone);  // unchanged after a rejected id
}

TEST(GroundEffect, ValidateNamesField) {
  GroundEffectParams p;
  p.prop_radius_m = 0.0;
  try {
    p.validate();
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("prop_radius_m"), std::string::npos);
  }
  p = GroundEffectParams{};
  p.max_thrust_ratio = 0.5;
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = GroundEffectParams{};
  p.model = static_cast<GroundEffectModel>(7);
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace tf::disturbance
