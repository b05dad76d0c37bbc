#include "tf/disturbance/ground_effect.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "validation.hpp"

namespace tf::disturbance {

GroundEffectModel ground_effect_model_from_id(int id) {
  switch (id) {
    case 0: return GroundEffectModel::kNone;
    case 1: return GroundEffectModel::kCheesemanBennett;
    case 2: return GroundEffectModel::kConyers;
    default:
      throw std::invalid_argument("ground effect model id must be 0 (none), 1 "
                                  "(Cheeseman-Bennett) or 2 (Conyers) (got " +
                                  std::to_string(id) + ")");
  }
}

double cheeseman_bennett_ratio(double z_over_r) {
  const double r_over_4z = 1.0 / (4.0 * z_over_r);
  return 1.0 / (1.0 - r_over_4z * r_over_4z);
}

namespace {
// One row of the coefficient table: c_L2 L^2 + c_L L + c_R2 R^2 + c_R R + c_0.
struct Row {
  double c_L2, c_L, c_R2, c_R, c_0;
  [[nodiscard]] double at(double L_mm, double R_mm) const {
    return c_L2 * L_mm * L_mm + c_L * L_mm + c_R2 * R_mm * R_mm + c_R * R_mm + c_0;
  }
};
constexpr Row kP1{-2.794e-7, 3.761e-4, 3.197e-5, -7.5479e-3, 0.3357119};
constexpr Row kP2{5.3178e-6, -7.1388e-3, -6.703e-4, 0.1643906, -7.0388236};
constexpr Row kP3{-2.2529e-5, 0.0219849, 0.0104943, -2.6402066, 163.3198037};
constexpr Row kP4{3.2426e-5, -0.0289233, -0.0156903, 3.9426111, -248.2897537};
constexpr Row kP5{-1.8056e-4, 0.2518899, 0.0458834, -11.4527617, 636.8788317};
constexpr Row kQ1{1.0736e-5, -0.0231523, 0.0053983, -1.3630188, 96.3637597};
constexpr Row kQ2{-4.4379e-5, 0.0780762, -0.0024483, 0.6141837, -71.9829075};
constexpr Row kQ3{-1.3482e-4, 0.1883013, 0.0359764, -8.9660684, 500.2544495};
}  // namespace

ConyersCoefficients ConyersCoefficients::from_geometry(double L_mm, double R_mm) {
  ConyersCoefficients c;
  c.p1 = kP1.at(L_mm, R_mm);
  c.p2 = kP2.at(L_mm, R_mm);
  c.p3 = kP3.at(L_mm, R_mm);
  c.p4 = kP4.at(L_mm, R_mm);
  c.p5 = kP5.at(L_mm, R_mm);
  c.q1 = kQ1.at(L_mm, R_mm);
  c.q2 = kQ2.at(L_mm, R_mm);
  c.q3 = kQ3.at(L_mm, R_mm);
  return c;
}

double conyers_ratio(double x, const ConyersCoefficients& c) {
  // Horner form of (A.2).
  const double num = (((c.p1 * x + c.p2) * x + c.p3) * x + c.p4) * x + c.p5;
  const double den = ((x + c.q1) * x + c.q2) * x + c.q3;
  return num / den;
}

void GroundEffectParams::validate() const {
  const int id = static_cast<int>(model);
  if (id < 0 || id > 2) {
    detail::fail("GroundEffectParams.model", "0, 1 or 2", static_cast<double>(id));
  }
  params::check_fields<GroundEffectParams>(*this, kGroundEffectFields, "GroundEffectParams.");
  if (!(std::isinf(max_thrust_ratio) && max_thrust_ratio > 0.0) && !kMaxThrustRatioRange.contains(max_thrust_ratio)) {
    params::fail_range("GroundEffectParams.max_thrust_ratio", kMaxThrustRatioRange.expected_value() + " (or +inf)",
                       max_thrust_ratio);
  }
}

GroundEffect::GroundEffect(const GroundEffectParams& params) : params_(params) {
  params_.validate();
  // The fit is in millimetres.
  conyers_ = ConyersCoefficients::from_geometry(1000.0 * params_.prop_spacing_m,
                                                1000.0 * params_.prop_radius_m);
}

void GroundEffect::set_model(GroundEffectModel model) {
  GroundEffectParams p = params_;
  p.model = model;
  p.validate();
  params_.model = model;
}

void GroundEffect::set_model_id(int model_id) { set_model(ground_effect_model_from_id(model_id)); }

double GroundEffect::thrust_ratio_at_height(double height_above_ground_m) const {
  if (params_.model == GroundEffectModel::kNone) return 1.0;
  const double x = height_above_ground_m / params_.prop_radius_m;
  if (!(x >= kGroundEffectMinZOverR && x <= kGroundEffectMaxZOverR)) return 1.0;  // NaN too
  double ratio = 1.0;
  if (params_.model == GroundEffectModel::kCheesemanBennett) {
    if (x <= kGroundEffectMinZOverR) return 1.0;  // A.1 requires Z/R > 0.25 (pole at 0.25)
    ratio = cheeseman_bennett_ratio(x);
  } else {
    ratio = conyers_ratio(x, conyers_);
  }
  return std::min(ratio, params_.max_thrust_ratio);
}

double GroundEffect::height_above_ground_m(const dynamics::RigidBodyState& state) const {
  return -state.position_ned_m.z() + params_.rotor_height_above_com_m;
}

double GroundEffect::thrust_ratio(const dynamics::RigidBodyState& state) const {
  return thrust_ratio_at_height(height_above_ground_m(state));
}

}  // namespace tf::disturbance
