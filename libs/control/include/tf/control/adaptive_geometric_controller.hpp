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
//   Deviation (large attitude errors): T = sigma |f| + (1 - sigma) min(|f|, m_bar g),
//   theta_f = angle between the body thrust axis -R e3 and f; sigma = 1 up to
//   thrust_axis_error_blend_start_rad (45 deg: (4.7) unchanged near R_d), a raised-cosine
//   blend to 0 at thrust_axis_error_blend_end_rad (90 deg) and 0 beyond. See the field.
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
// Optional deviation (scale_attitude_gains_with_inertia_estimate, default off): K_r, K_w
// scheduled with J_bar per axis, K_r,ii = (K_r0,ii / J_bar0,ii) J_bar_ii (same for K_w),
// and (4.18) extended by the exactly matching regressor terms; see the field comment and
// libs/control/README.md.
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
#include "tf/params/fields.hpp"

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

  /// DEVIATION from (4.17)/(4.18), off by default (then the thesis law is unchanged).
  /// When on, the attitude gains follow the inertia estimate per axis:
  ///   K_r = diag(k_r) diag(J_bar),  K_w = diag(k_w) diag(J_bar),
  ///   k_r,i = Kr_Nm_per_rad(i,i) / initial_inertia_kgm2(i,i)  (w_n^2 for for_vehicle's gains),
  ///   k_w,i = Kw_Nms_per_rad(i,i) / initial_inertia_kgm2(i,i) (2 zeta w_n),
  /// so the attitude loop keeps its bandwidth and damping when the true J changes (thesis
  /// 4.6.3: 51x) instead of dropping to w_n / sqrt(51) with zeta / sqrt(51). Writing
  /// K(J_bar) = K(J) - K(J~) (J~ = J - J_bar) the closed loop is that of Thm 4.5.1 with the
  /// constant gains K(J) of the TRUE inertia plus terms linear in J~; (4.18) is extended by
  /// their exact regressor, on the diagonal:
  ///   G_ii += k_r,i (J_l(r~)^-1 e)_i r~_i + k_w,i e_i w~_i,
  /// so dV5/dt keeps the thesis form with K(J) (4.19 checked at both ends of the inertia
  /// set). These terms are the feedback acceleration times e, large whenever the loop rings:
  /// unlike (4.18), which sees only desired accelerations and gyroscopic terms, the
  /// extended law identifies J from the errors a wrong J causes. Requires diagonal
  /// Kr_Nm_per_rad and Kw_Nms_per_rad (validate()). The thesis does not analyse time-
  /// varying gains; with adapt_inertia off J_bar = J_bar(0) and the gains are the fixed ones.
  bool scale_attitude_gains_with_inertia_estimate = false;

  /// DEVIATION from (4.18), off by default: identify the diagonal of J_bar from the torque
  /// and the angular acceleration it produced (an indirect law, the alternative the thesis's
  /// remark after Thm 4.5.1 names) instead of from the tracking errors. Per body axis i,
  /// with F(s) = a / (s + a) (a = inertia_identification_filter_radps) applied to every
  /// signal and theta = diag(J):
  ///   F[tau_i] = Phi_i theta,  Phi_x = [F[w_x'], -F[w_y w_z], F[w_y w_z]],
  ///   Phi_y = [F[w_x w_z], F[w_y'], -F[w_x w_z]],  Phi_z = [-F[w_x w_y], F[w_x w_y], F[w_z']]
  /// (rigid body (2.1d) with diagonal J; F[w'] = a (w - F[w]) needs no differentiation), and
  ///   J_bar_ii' = -rate Phi_ii (Phi_i theta_bar - F[tau_i]) / (nu + Phi_ii^2),
  ///   nu = inertia_identification_excitation_radps2^2
  /// (axis i's equation moves J_bar_ii only; the off-diagonal entries keep J_bar(0)'s),
  /// projected per column as (4.18) (Prop. 4.5.2). tau is the torque commanded at the
  /// previous update (it acts over the period since), lagged by
  /// inertia_identification_torque_lag_s (the rotors' time constant). Why: the error-driven
  /// law (4.18), and with scheduled gains its extension above, reads every error the model
  /// (4.14) does not explain as a wrong J: on an estimated state the filter's start error
  /// and the rotor lag made the scheduled loop ring in hover, the extension's k_w w~^2 >= 0
  /// pushed J_bar up, the gains with it, the ringing grew, and J_bar reached its 51x bound
  /// within 0.5 s (docs/estimation.md). The prediction error Phi theta_bar - F[tau] is not
  /// sign-definite and is zero for J_bar = J whatever the tracking errors; the
  /// normalisation makes the convergence rate `rate` (1/s) independent of the signal size,
  /// and nu makes angular accelerations well below its root (noise) move J_bar little. No
  /// Lyapunov argument of the thesis covers this law (certainty equivalence with a
  /// normalised-gradient estimator and projection: J_bar bounded, the prediction error
  /// square-integrable). Torque that does not act as commanded (the allocator's cuts, a
  /// disturbance torque) enters the prediction error and biases J_bar. Off: (4.18) as above.
  bool identify_inertia_from_torque = false;
  double inertia_identification_rate_per_s = 2.0;
  double inertia_identification_filter_radps = 10.0;
  double inertia_identification_excitation_radps2 = 0.2;
  double inertia_identification_torque_lag_s = 0.0;

  /// Collective thrust at large attitude errors (deviation from T = |f| (4.7)). theta_f is
  /// the angle between the body thrust axis -R e3 and the commanded force f:
  ///   T = sigma |f| + (1 - sigma) min(|f|, m_bar g),
  ///   sigma = 1                                                theta_f <= start
  ///   sigma = (1 + cos(pi (theta_f - start) / (end - start))) / 2  start < theta_f < end
  ///   sigma = 0                                                theta_f >= end.
  /// Why: with T = |f| an upside-down vehicle pushes itself towards the ground while its
  /// position loop asks for ever more thrust; with thrust-first allocation that leaves
  /// ~10 % of the rotor range for the torque that must turn it back (179 deg test: +-160
  /// deg oscillation, never braked). The floor min(|f|, m_bar g) is deliberate: at T = 0
  /// (e.g. T = max(0, f . (-R e3))) every rotor sits at its minimum speed and the same
  /// allocator has NO room for differential thrust; the hover collective is near the
  /// middle of the rotor range, where the roll/pitch authority is largest, and pushes the
  /// inverted vehicle down by at most 1 g. Near R_d (theta_f <= 45 deg, every nominal flight) the
  /// thesis law is unchanged; the stability result of Thm 4.4.1/4.5.1 is local in the
  /// attitude anyway (V5 > 0 needs |r~| < pi and (4.19) is derived on that set), so the
  /// blend only changes the recovery from attitudes where no guarantee exists. The mass
  /// law pauses while T < |f| (f not realised, as for the clamp). Position mode only.
  /// Radians, 0 < start < end <= pi.
  double thrust_axis_error_blend_start_rad = 0.7853981633974483;  // 45 deg
  double thrust_axis_error_blend_end_rad = 1.5707963267948966;    // 90 deg

  /// Saturation of the proportional attitude term (deviation from (4.17) for large
  /// errors): K_r r~ is replaced by K_r r~ min(1, attitude_error_saturation_rad / |r~|).
  /// Why: from 179 deg the unsaturated term asks ~10x the rotors' torque; the vehicle
  /// accelerates to ~36 rad/s before the sign change of K_r r~ + K_w w~ calls for braking,
  /// and the 20/30 ms rotor lag then reverses the differential thrust ~3 rad too late
  /// (it swung through level to -160 deg). With the saturation the rate at which the
  /// damping term balances the proportional one is ~ (K_r / K_w) attitude_error_saturation_rad,
  /// which the rotors can brake. For |r~| <= attitude_error_saturation_rad the thesis law
  /// is unchanged (V5, Thm 4.5.1: local result). Radians, in (0, pi]; pi = off.
  double attitude_error_saturation_rad = 3.141592653589793;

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
  /// yaw_bandwidth_radps > 0 replaces w_n on the yaw axis (K_r,zz, K_w,zz); 0 = w_n. Yaw
  /// authority is the rotors' drag torque, ~20x less than roll/pitch on the Parrot: a
  /// 40 rad/s yaw loop saturates on any yaw error and its J_l^-T coupling then disturbs
  /// roll/pitch (179 deg recovery, 4.6.3 helix with scheduled gains: 10 rad/s works).
  static AdaptiveGeometricParams for_vehicle(double mass_kg, const Eigen::Matrix3d& inertia_kgm2,
                                             double mass_min_kg, double mass_max_kg,
                                             const Eigen::Vector3d& inertia_max_diag_kgm2,
                                             double attitude_bandwidth_radps = kDefaultAttitudeBandwidthRadps,
                                             double position_gain_per_s = kDefaultPositionGainPerS,
                                             double yaw_bandwidth_radps = 0.0);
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

/// controllers.adaptive: the members a scenario file sets directly, after for_vehicle (or
/// the preset) gave them. Also the gains' design (kAdaptiveGainDesignFields),
/// `mass_bounds_kg` ([min, max], 0 < min < max; default half and twice the vehicle's mass)
/// and a preset.
inline constexpr params::Field<AdaptiveGeometricParams> kAdaptiveFields[] = {
    {"gamma_mass", "kg s^2/m^2", &AdaptiveGeometricParams::gamma_mass, params::open_closed(0.0, 1e6),
     "gamma_m, the mass adaptation rate (4.2)", false, "0.2 m (k^2 + 1) / g^2"},
    {"gamma_inertia", "kg m^2 s^2", &AdaptiveGeometricParams::gamma_inertia, params::open_closed(0.0, 1e6),
     "gamma_J, the inertia adaptation rate (4.18)", false, "0.1 lambda_min(J)"},
    {"c_per_s", "1/s", &AdaptiveGeometricParams::c_per_s, params::open_closed(0.0, 1e3),
     "c of e = w~ + c r~ (Thm 4.5.1); must satisfy the gain condition (4.19)", false, "half the (4.19) bound"},
    {"scale_attitude_gains_with_inertia_estimate", "", &AdaptiveGeometricParams::scale_attitude_gains_with_inertia_estimate,
     {}, "deviation: K_r, K_w follow the inertia estimate per axis (libs/control/README.md)"},
    {"attitude_error_saturation_rad", "rad", &AdaptiveGeometricParams::attitude_error_saturation_rad,
     params::closed(1e-3, 3.141592653589793), "deviation: K_r r~ saturated at this |r~| (pi: off)"},
    {"identify_inertia_from_torque", "", &AdaptiveGeometricParams::identify_inertia_from_torque, {},
     "deviation: J_bar from torque and angular acceleration instead of (4.18) (libs/control/README.md)"},
    {"inertia_identification_rate_per_s", "1/s", &AdaptiveGeometricParams::inertia_identification_rate_per_s,
     params::open_closed(0.0, 1e3), "convergence rate of the torque-based inertia law"},
    {"inertia_identification_filter_radps", "rad/s", &AdaptiveGeometricParams::inertia_identification_filter_radps,
     params::open_closed(0.0, 1e4), "bandwidth a of the filter F = a / (s + a) of the torque-based inertia law"},
    {"inertia_identification_excitation_radps2", "rad/s^2",
     &AdaptiveGeometricParams::inertia_identification_excitation_radps2, params::open_closed(0.0, 1e6),
     "angular acceleration below which the torque-based inertia law slows down (its noise floor)"},
    {"inertia_identification_torque_lag_s", "s", &AdaptiveGeometricParams::inertia_identification_torque_lag_s,
     params::closed(0.0, 10.0), "time constant from the commanded to the applied torque (rotor lag) in that law"},
};

/// What AdaptiveGeometricParams::for_vehicle designs the gains from (with the mass bounds).
struct AdaptiveGainDesign {
  double attitude_bandwidth_radps = AdaptiveGeometricParams::kDefaultAttitudeBandwidthRadps;
  double position_gain_per_s = AdaptiveGeometricParams::kDefaultPositionGainPerS;
  double yaw_bandwidth_radps = 0.0;  ///< 0: attitude_bandwidth_radps
  Eigen::Vector3d inertia_max_diag_kgm2 = Eigen::Vector3d::Ones();
  void validate() const;
};
inline constexpr params::Field<AdaptiveGainDesign> kAdaptiveGainDesignFields[] = {
    {"attitude_bandwidth_radps", "rad/s", &AdaptiveGainDesign::attitude_bandwidth_radps, params::closed(0.1, 1000.0),
     "w_n: K_r = w_n^2 J, K_w = 1.8 w_n J", false, "min(20, 0.2 / control_period_s)"},
    {"position_gain_per_s", "1/s", &AdaptiveGainDesign::position_gain_per_s, params::closed(0.01, 100.0),
     "k: K_p = K_v = k I", false, "min(3, 0.15 attitude_bandwidth_radps)"},
    {"yaw_bandwidth_radps", "rad/s", &AdaptiveGainDesign::yaw_bandwidth_radps, params::closed(0.0, 1000.0),
     "replaces w_n on the yaw axis (0: w_n)"},
    {"inertia_max_diag_kgm2", "kg m^2", &AdaptiveGainDesign::inertia_max_diag_kgm2, params::positive(),
     "largest true inertia per axis the projection sets and (4.19) cover (>= the vehicle's)", false,
     "2 x the vehicle's diagonal"},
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
  /// Right-hand side of (4.18) before projection at the last update (for tests); with
  /// scale_attitude_gains_with_inertia_estimate it includes the extension terms.
  const Eigen::Matrix3d& last_inertia_regressor() const { return last_inertia_regressor_; }
  /// K_r, K_w used at the last update (the fixed ones unless the gains are scheduled).
  const Eigen::Matrix3d& last_Kr_Nm_per_rad() const { return last_Kr_; }
  const Eigen::Matrix3d& last_Kw_Nms_per_rad() const { return last_Kw_; }
  /// sigma(theta) of the thrust blend (1 for theta <= start, 0 for theta >= end).
  static double thrust_axis_error_scale(double theta_rad, double start_rad, double end_rad);

 private:
  AdaptiveGeometricParams params_;
  double mass_estimate_kg_;
  Eigen::Matrix3d inertia_estimate_kgm2_;
  Eigen::Matrix3d last_inertia_regressor_ = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d last_Kr_ = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d last_Kw_ = Eigen::Matrix3d::Zero();
  /// State of the torque-based inertia law (identify_inertia_from_torque): the filter
  /// F of the rates, of the gyroscopic products [w_y w_z, w_x w_z, w_x w_y], of the lagged
  /// torque, and the torque commanded at the last update.
  struct InertiaIdentification {
    bool started = false;
    Eigen::Vector3d rate_filtered_radps = Eigen::Vector3d::Zero();
    Eigen::Vector3d products_filtered_rad2ps2 = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque_lagged_Nm = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque_filtered_Nm = Eigen::Vector3d::Zero();
    Eigen::Vector3d last_torque_Nm = Eigen::Vector3d::Zero();
  };
  /// One step of that law: the filters, then the rate of diag(J_bar) (before projection).
  Eigen::Vector3d identify_inertia_rate(const Eigen::Vector3d& w_radps, double dt_s);
  InertiaIdentification identification_;
  DisturbanceCompensation compensation_;
  ControllerStatus status_;
};

}  // namespace tf::control
