#pragma once
// Ground effect as a thrust ratio T_IGE / T_OGE (thesis App. A), applied by the plant to
// the current total rotor thrust. Models, selectable at run time like the AirSim-GE
// plugin's simSetGroundEffect(model): 0 none, 1 Cheeseman-Bennett (A.1), 2 Conyers
// parametric (A.2). Outside 0.25 <= Z/R <= 10 the ratio is 1 (the plugin's clamp).
#include <limits>

#include "tf/dynamics/types.hpp"
#include "tf/params/fields.hpp"

namespace tf::disturbance {

enum class GroundEffectModel : int {
  kNone = 0,
  kCheesemanBennett = 1,
  kConyers = 2,
};

/// Maps the run-time id (0, 1, 2) to the model; throws std::invalid_argument otherwise.
[[nodiscard]] GroundEffectModel ground_effect_model_from_id(int id);

/// The plugin's validity window for Z/R (inclusive); the ratio is 1 outside it.
inline constexpr double kGroundEffectMinZOverR = 0.25;
inline constexpr double kGroundEffectMaxZOverR = 10.0;

/// (A.1) Cheeseman-Bennett: 1 / (1 - (R / (4 Z))^2) = 1 / (1 - 1/(16 x^2)), x = Z/R.
/// Raw formula, defined for x > 0.25 only (no clamp here).
[[nodiscard]] double cheeseman_bennett_ratio(double z_over_r);

/// Coefficients of the Conyers rational fit (A.2); each one is
/// c_L2 L^2 + c_L L + c_R2 R^2 + c_R R + c_0 with L = prop spacing (2 x arm) and R = prop
/// radius in millimetres (Conyers 2019, eqs. 6.7-6.8, as in AirSim-GE).
struct ConyersCoefficients {
  double p1 = 0.0, p2 = 0.0, p3 = 0.0, p4 = 0.0, p5 = 0.0;
  double q1 = 0.0, q2 = 0.0, q3 = 0.0;
  [[nodiscard]] static ConyersCoefficients from_geometry(double prop_spacing_mm,
                                                         double prop_radius_mm);
};

/// (A.2) (p1 x^4 + p2 x^3 + p3 x^2 + p4 x + p5) / (x^3 + q1 x^2 + q2 x + q3). Raw formula.
[[nodiscard]] double conyers_ratio(double z_over_r, const ConyersCoefficients& c);

struct GroundEffectParams {
  GroundEffectModel model = GroundEffectModel::kNone;
  /// Defaults: the AirSim quad of Table 3.1 (diameter 0.2286 m, spacing 2l = 0.690 m).
  double prop_radius_m = 0.1143;
  double prop_spacing_m = 0.690;  ///< two times the arm
  /// Height of the rotor plane above the centre of mass, m (Z = -p_z + this).
  double rotor_height_above_com_m = 0.0;
  /// Optional cap on the ratio (Cheeseman-Bennett diverges as Z/R -> 0.25+), in
  /// kMaxThrustRatioRange; the default +inf (no cap) reproduces the plugin.
  double max_thrust_ratio = std::numeric_limits<double>::infinity();
  void validate() const;
};
/// The accepted caps (+inf, the default, also: no cap).
inline constexpr params::Range kMaxThrustRatioRange = params::closed(1.0, 100.0);
/// ground_effect: {model, ...}; also max_thrust_ratio (kMaxThrustRatioRange) and switches.
inline constexpr params::Field<GroundEffectParams> kGroundEffectFields[] = {
    {"rotor_height_above_com_m", "m", &GroundEffectParams::rotor_height_above_com_m, params::closed(-1.0, 1.0),
     "height of the rotor plane above the centre of mass (Z = -p_z + this)"},
    {"prop_radius_m", "m", &GroundEffectParams::prop_radius_m, params::closed(0.005, 2.0),
     "propeller radius R of Z/R", false, "the vehicle's rotor.prop_radius_m"},
    {"prop_spacing_m", "m", &GroundEffectParams::prop_spacing_m, params::closed(0.01, 10.0),
     "propeller spacing L of the Conyers fit (A.2), two times the arm", false, "2 x the vehicle's moment_arm_m"},
};

class GroundEffect {
 public:
  explicit GroundEffect(const GroundEffectParams& params = {});

  void set_model(GroundEffectModel model);
  /// Run-time switch by id (0 none, 1 Cheeseman-Bennett, 2 Conyers); throws on others.
  void set_model_id(int model_id);
  [[nodiscard]] GroundEffectModel model() const { return params_.model; }
  [[nodiscard]] const GroundEffectParams& params() const { return params_; }

  /// Thrust ratio for the rotor plane at `height_above_ground_m` (Z); 1 outside the
  /// window 0.25 <= Z/R <= 10 (and 1 at exactly Z/R = 0.25 for A.1, which requires >).
  [[nodiscard]] double thrust_ratio_at_height(double height_above_ground_m) const;
  /// Same, with Z = -position_ned_m.z() + rotor_height_above_com_m (ground plane z = 0).
  [[nodiscard]] double thrust_ratio(const dynamics::RigidBodyState& state) const;
  [[nodiscard]] double height_above_ground_m(const dynamics::RigidBodyState& state) const;

 private:
  GroundEffectParams params_;
  ConyersCoefficients conyers_;
};

}  // namespace tf::disturbance
