#pragma once
// Nominal geometric tracking controller, thesis Ch. 5 (5.6)-(5.9), from Mellinger &
// Kumar [105]; the base the ESN learner augments (5.10)-(5.12).
//
//   p~ = p - p_ref, v~ = v - v_ref                                          (5.8a,b)
//   f_bar = -K_p p~ - K_v v~ - m g e3 + m a_ref                             (5.6)
//   f_u   = f_bar - f_a_hat                                                 (5.10)
//   k_b,d = -f_u / |f_u|, R_ref from k_b,d and psi_ref (j_c = [-sin psi, cos psi, 0]) (5.9)
//   r~ = 1/2 (R_ref^T R - R^T R_ref)^vee,  w~ = w - R^T R_ref w_ref          (5.8c,d)
//   tau_bar = -K_r r~ - K_w w~                                              (5.7)
//   tau_u = tau_bar - tau_a_hat                                             (5.11)
//   T = f_u . (-R e3)  (Mellinger's projection of the force on the current thrust axis)
// w_ref is the flatness feed-forward angular velocity of R_ref (f' ~ m j_ref,
// f'' ~ m s_ref, Mellinger & Kumar [105]), transported into the current body frame;
// (5.8d) writes w - w_ref with both in the body frame at R = R_ref.
// (5.7) has no gyroscopic or angular-acceleration feed-forward, so neither do we.
//
// Optional (feed_forward_compensation_rate, off by default): R_ref follows -f_u, and
// f_u contains -f_a_hat (5.10), so the angular velocity of R_ref also has the rate of
// the compensation. With this option that rate, a low-pass filtered difference of
// consecutive compensations, enters f' and hence w_ref; without it, a compensation that
// changes (a time-varying wind, scenario B) is tracked by the attitude loop with a lag
// of about K_w / K_r times the tilt rate, and the thrust then points slightly wrong.
//
// Attitude-only mode: R_ref, w_ref from the reference, T = reference thrust or m g.
#include <limits>

#include <Eigen/Core>

#include "tf/control/controller.hpp"
#include "tf/params/fields.hpp"

namespace tf::control {

struct NominalGeometricParams {
  double gravity_mps2 = 9.81;
  double mass_kg = 1.0;                                          ///< m in (5.6)
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Identity();    ///< reported only
  /// Gains, symmetric positive definite: K_p in N/m, K_v in N s/m, K_r in N m/rad,
  /// K_w in N m s/rad.
  Eigen::Matrix3d Kp_N_per_m = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d Kv_N_per_mps = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d Kr_Nm_per_rad = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d Kw_Nms_per_rad = Eigen::Matrix3d::Identity();
  double min_thrust_N = 0.0;
  double max_thrust_N = std::numeric_limits<double>::infinity();
  double min_force_N = 1e-6;
  /// Add the rate of the force compensation to f' (see the file comment); off by default.
  bool feed_forward_compensation_rate = false;
  /// Time constant of the first-order filter on that rate, s (>= 0; 0: the raw
  /// difference of two consecutive compensations over dt).
  double compensation_rate_filter_s = 0.0;

  void validate() const;

  /// K_p = m w_p^2, K_v = 2 zeta_p m w_p; K_r = w_a^2 J, K_w = 2 zeta_a w_a J
  /// (critically damped linearisations, zeta = 1 for position, 0.9 for attitude).
  static NominalGeometricParams for_vehicle(double mass_kg, const Eigen::Matrix3d& inertia_kgm2,
                                            double position_bandwidth_radps,
                                            double attitude_bandwidth_radps);
  /// Thesis Ch. 5 vehicle (m 2.95 kg, J diag(0.5, 0.5, 0.5) kg m^2): K_p = 10.7 N/m,
  /// K_v = 9.5 N s/m (w_p = 1.9 rad/s, zeta 0.85), K_r = 50 N m/rad, K_w = 9 N m s/rad
  /// (w_a = 10 rad/s, zeta 0.9). K_p makes the steady offsets under the scenario A
  /// force [5, 3, 0] N about 0.47 / 0.28 m, the size of the thesis's nominal MAE.
  static NominalGeometricParams thesis_ch5();
};

/// controllers.nominal: the members a scenario file sets directly. Also the gains' design
/// (kNominalGainDesignFields), a preset, and the diagonals of the gain matrices
/// (Kp_N_per_m, Kv_N_per_mps, Kr_Nm_per_rad, Kw_Nms_per_rad: 3 numbers each).
inline constexpr params::Field<NominalGeometricParams> kNominalFields[] = {
    {"compensation_rate_filter_s", "s", &NominalGeometricParams::compensation_rate_filter_s, params::closed(0.0, 10.0),
     "present: feed the compensation's rate forward into w_ref, filtered with this time constant (0: unfiltered)",
     false, "absent: off"},
};

/// The bandwidths NominalGeometricParams::for_vehicle designs the gains from.
struct NominalGainDesign {
  double position_bandwidth_radps = 1.84;
  double attitude_bandwidth_radps = 10.0;
  void validate() const;
};
inline constexpr params::Field<NominalGainDesign> kNominalGainDesignFields[] = {
    {"position_bandwidth_radps", "rad/s", &NominalGainDesign::position_bandwidth_radps, params::closed(0.01, 100.0),
     "w_p: K_p = m w_p^2, K_v = 2 m w_p"},
    {"attitude_bandwidth_radps", "rad/s", &NominalGainDesign::attitude_bandwidth_radps, params::closed(0.1, 1000.0),
     "w_a: K_r = w_a^2 J, K_w = 1.8 w_a J"},
};

class NominalGeometricController final : public Controller {
 public:
  explicit NominalGeometricController(const NominalGeometricParams& params);

  dynamics::ThrustTorque update(const dynamics::RigidBodyState& state, const ReferencePoint& reference,
                                double dt_s) override;
  const ControllerStatus& status() const override { return status_; }
  void set_compensation(const DisturbanceCompensation& compensation) override {
    compensation_ = compensation;
  }
  void reset() override;
  const NominalGeometricParams& params() const { return params_; }

 private:
  NominalGeometricParams params_;
  DisturbanceCompensation compensation_;
  ControllerStatus status_;
  // feed_forward_compensation_rate: the force compensation of the previous update and
  // the filtered rate of the compensation, N/s.
  bool has_previous_compensation_ = false;
  Eigen::Vector3d previous_compensation_force_ned_N_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d compensation_rate_ned_Nps_ = Eigen::Vector3d::Zero();
};

}  // namespace tf::control
