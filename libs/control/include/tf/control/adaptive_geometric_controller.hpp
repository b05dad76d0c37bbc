#pragma once
// Robust adaptive geometric tracking controller on SE(3), thesis Ch. 4 (Theorems 4.4.1
// and 4.5.1, Propositions 4.4.1 and 4.5.2). With both adaptations switched off it is
// the non-adaptive log-map controller of [95] used as the comparison baseline.
//
// Position loop (backstepping, NED, thrust force vector f):
//   p~ = p - p_ref (4.4),  v_r = p_ref' - K_p p~ (4.3),  v~ = v - v_r (4.5)
//   f  = m_bar (-K_v v~ - p~ - g e3 + v_r') - f_a_hat                      (4.1), (5.10)
//   m_bar' = Proj_gamma_m(m_bar, v~^T (K_v v~ + p~ + g e3 - v_r'))        (4.2), Prop. 4.4.1
//   T = |f| (4.7),  z_d = -f/|f| (4.8 in our sign convention),  R_d from z_d and psi_ref.
// w_d, w_d' are the flatness feed-forward: derivatives of R_d with f' and f'' replaced
// by their reference parts m_bar j_ref, m_bar s_ref (Mellinger & Kumar [105]); see
// libs/control/README.md. While the thrust is clamped (f not realised) the mass law is
// paused (anti-windup: (4.2) assumes the thrust vector is applied).
//
// Attitude loop (log map, body frame, R_d^b = R^T R_d):
//   r~ = log(R^T R_d)^vee (4.11),  w~ = R_d^b w_d - w (4.12)
//   tau = J_bar a_d - J_bar hat(w) w_d + hat(w) J_bar w + J_l(r~)^-T K_r r~ + K_w w~
//         - tau_a_hat                                                       (4.17), (5.11)
//   J_bar' = Proj_gamma_J(J_bar, e a_d^T + e w_d^T hat(w) - hat(w) e w^T), e = w~ + c r~
//                                                    (4.18) re-derived, Prop. 4.5.2 per column
// with w_d = R_d^b (D w_d), a_d = R_d^b (D w_d') in the body frame.
//
// Attitude-only mode (reference.mode == kAttitude, thesis 4.6.2): the position loop and
// the mass adaptation are off; R_d, w_d, w_d' come from the reference and the thrust is
// reference.attitude.thrust_N or the hover thrust m_bar g.
#include <array>
#include <limits>

#include <Eigen/Core>

#include "tf/control/controller.hpp"
#include "tf/control/projection.hpp"

namespace tf::control {

struct AdaptiveGeometricParams {
  double gravity_mps2 = 9.81;
  /// m_bar(0) and J_bar(0): the nominal values the controller starts from.
  double initial_mass_kg = 1.0;
  Eigen::Matrix3d initial_inertia_kgm2 = Eigen::Matrix3d::Identity();

  /// Gains, symmetric positive definite. Units follow (4.1)-(4.3): K_p and K_v are
  /// rates (1/s) because f is m_bar times an acceleration; K_r in N m/rad, K_w in N m s/rad.
  Eigen::Matrix3d Kp_per_s = 3.0 * Eigen::Matrix3d::Identity();
  Eigen::Matrix3d Kv_per_s = 3.0 * Eigen::Matrix3d::Identity();
  Eigen::Matrix3d Kr_Nm_per_rad = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d Kw_Nms_per_rad = Eigen::Matrix3d::Identity();
  /// c of the composite error e = w~ + c r~ (Thm 4.5.1), 1/s; must satisfy (4.19).
  double c_per_s = 0.1;
  /// gamma_m of (4.2), kg s^2 / m^2, and gamma_J of (4.18), kg m^2 s^2.
  double gamma_mass = 0.05;
  double gamma_inertia = 0.01;

  bool adapt_mass = true;
  bool adapt_inertia = true;

  /// Prop. 4.4.1: m_bar stays within |m_bar - centre| <= radius + epsilon. The thesis
  /// centre is 0; we centre at a nominal value so the set excludes m_bar <= 0
  /// (validate() requires centre - radius - epsilon > 0).
  double mass_projection_center_kg = 1.0;
  BallProjectionParams mass_projection{0.5, 0.1};
  /// Prop. 4.5.2: column i of J_bar stays within radius_i + epsilon_i of column i of the
  /// centre (thesis: centre 0, radius j0(i), epsilon eps_J(i)). validate() requires
  /// centre(i, i) - radius_i - epsilon_i > 0, so the thesis's centre 0 is rejected: it
  /// admits J_bar_ii <= 0 (see for_vehicle).
  Eigen::Matrix3d inertia_projection_center_kgm2 = 2.0 * Eigen::Matrix3d::Identity();
  std::array<BallProjectionParams, 3> inertia_projection{
      BallProjectionParams{1.5, 0.25}, BallProjectionParams{1.5, 0.25}, BallProjectionParams{1.5, 0.25}};

  /// Range of the eigenvalues of the TRUE inertia that the gain check (4.19) must cover
  /// (lambda_m, lambda_M), kg m^2. Only checked when adapt_inertia is on.
  double gain_check_inertia_min_eigenvalue_kgm2 = 1.0;
  double gain_check_inertia_max_eigenvalue_kgm2 = 1.0;

  /// Thrust output limits, N (0 <= min < max; max may be +infinity).
  double min_thrust_N = 0.0;
  double max_thrust_N = std::numeric_limits<double>::infinity();
  /// |f| below which the thrust direction is undefined (desired_attitude.hpp), N.
  double min_force_N = 1e-6;

  /// Throws std::invalid_argument naming the field and the expected range; also checks
  /// that the initial estimates lie in their projection sets. Does NOT check (4.19)
  /// (the controller constructor does, with a dedicated message).
  void validate() const;

  /// Defaults of for_vehicle's bandwidths (thesis 4.6, 500 Hz control).
  static constexpr double kDefaultAttitudeBandwidthRadps = 20.0;
  static constexpr double kDefaultPositionGainPerS = 3.0;
  /// Share of the position stiffness k^2 + 1 that the mass law (4.2) adds near hover
  /// (for_vehicle's gamma_mass = share m (k^2 + 1) / g^2).
  static constexpr double kMassAdaptationStiffnessShare = 0.2;

  /// Gains scaled to a vehicle: attitude K_r = w_n^2 J, K_w = 2 zeta w_n J with
  /// w_n = attitude_bandwidth_radps, zeta = 0.9; K_p = K_v = k I with
  /// k = position_gain_per_s (closed-loop eigenvalues -k +- i). Rates:
  /// gamma_m = 0.2 m (k^2 + 1) / g^2, gamma_J = 0.1 lambda_min(J). Projection sets: mass in
  /// [mass_min_kg, mass_max_kg] (centre the midpoint, epsilon 10 % of the half width);
  /// column i of J_bar within a ball around diag entry (J_ii / 2 + inertia_max_diag_i) / 2
  /// of radius (inertia_max_diag_i - J_ii / 2) / 2 (so J_bar_ii stays > J_ii / 4 > 0;
  /// the thesis centres it at 0); the gain check covers
  /// [lambda_min(J), max(inertia_max_diag)]. Throws std::invalid_argument if
  /// inertia_max_diag_i < J_ii. For a slow control loop pick the bandwidths with
  /// recommended_attitude_bandwidth_radps / recommended_position_gain_per_s.
  static AdaptiveGeometricParams for_vehicle(double mass_kg, const Eigen::Matrix3d& inertia_kgm2,
                                             double mass_min_kg, double mass_max_kg,
                                             const Eigen::Vector3d& inertia_max_diag_kgm2,
                                             double attitude_bandwidth_radps = kDefaultAttitudeBandwidthRadps,
                                             double position_gain_per_s = kDefaultPositionGainPerS);
  /// min(20, 0.2 / control_period_s) rad/s: w_n Ts <= 0.2 for a discrete (zero-order
  /// hold) attitude loop. 10 rad/s at 50 Hz (thesis 5.6.3), 20 rad/s at 500 Hz.
  static double recommended_attitude_bandwidth_radps(double control_period_s);
  /// min(3, 0.15 attitude_bandwidth_radps) 1/s: the position loop's natural frequency
  /// sqrt(k^2 + 1) stays ~5x below the attitude bandwidth.
  static double recommended_position_gain_per_s(double attitude_bandwidth_radps);
  /// Thesis Ch. 4 Parrot mini-drone (m 0.063 kg, J 1e-4 diag(0.5829, 0.7169, 1),
  /// g 9.8) with bounds covering the 4.6.3 changes (m to 0.093 kg,
  /// J to diag(0.0030, 0.0037, 0.0051)).
  static AdaptiveGeometricParams thesis_parrot_mini();
  /// The same parameters with both adaptations off: the log-map baseline [95].
  AdaptiveGeometricParams without_adaptation() const;
};

class AdaptiveGeometricController final : public Controller {
 public:
  /// Validates the parameters and, when adapt_inertia is on, the gain condition (4.19);
  /// throws std::invalid_argument with the offending field or both bounds of (4.19).
  explicit AdaptiveGeometricController(const AdaptiveGeometricParams& params);

  dynamics::ThrustTorque update(const dynamics::RigidBodyState& state, const ReferencePoint& reference,
                                double dt_s) override;
  const ControllerStatus& status() const override { return status_; }
  void set_compensation(const DisturbanceCompensation& compensation) override {
    compensation_ = compensation;
  }
  void reset() override;

  const AdaptiveGeometricParams& params() const { return params_; }
  double mass_estimate_kg() const { return mass_estimate_kg_; }
  const Eigen::Matrix3d& inertia_estimate_kgm2() const { return inertia_estimate_kgm2_; }
  /// Right-hand side of (4.18) before projection at the last update (for tests).
  const Eigen::Matrix3d& last_inertia_regressor() const { return last_inertia_regressor_; }

 private:
  AdaptiveGeometricParams params_;
  double mass_estimate_kg_;
  Eigen::Matrix3d inertia_estimate_kgm2_;
  Eigen::Matrix3d last_inertia_regressor_ = Eigen::Matrix3d::Zero();
  DisturbanceCompensation compensation_;
  ControllerStatus status_;
};

}  // namespace tf::control
