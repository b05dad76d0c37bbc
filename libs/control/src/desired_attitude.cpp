// Desired attitude and its derivatives from the thrust vector, see desired_attitude.hpp.
#include "tf/control/desired_attitude.hpp"

#include <cmath>

#include "tf/math/so3.hpp"

namespace tf::control {
namespace {

using Vec3 = Eigen::Vector3d;

/// A vector-valued signal and its first two time derivatives.
struct Jet {
  Vec3 v = Vec3::Zero();
  Vec3 d1 = Vec3::Zero();
  Vec3 d2 = Vec3::Zero();
};

Jet cross(const Jet& a, const Jet& b) {
  return {a.v.cross(b.v), a.d1.cross(b.v) + a.v.cross(b.d1),
          a.d2.cross(b.v) + 2.0 * a.d1.cross(b.d1) + a.v.cross(b.d2)};
}

Jet negate(const Jet& a) { return {-a.v, -a.d1, -a.d2}; }

/// n = w / |w| and derivatives: with l = |w|, l' = n.w', l'' = n'.w' + n.w'':
///   n' = (w' - l' n) / l,   n'' = (w'' - l'' n - 2 l' n') / l.
Jet normalized(const Jet& w) {
  const double l = w.v.norm();
  Jet n;
  n.v = w.v / l;
  const double l1 = n.v.dot(w.d1);
  n.d1 = (w.d1 - l1 * n.v) / l;
  const double l2 = n.d1.dot(w.d1) + n.v.dot(w.d2);
  n.d2 = (w.d2 - l2 * n.v - 2.0 * l1 * n.d1) / l;
  return n;
}

/// Heading vector [-sin psi, cos psi, 0] (or [cos psi, sin psi, 0]) and derivatives.
Jet heading_jet(double psi, double psi1, double psi2, bool y_axis) {
  const double s = std::sin(psi);
  const double c = std::cos(psi);
  Jet h;
  if (y_axis) {
    h.v = Vec3(-s, c, 0.0);
    h.d1 = Vec3(-c, -s, 0.0) * psi1;
    h.d2 = Vec3(s, -c, 0.0) * (psi1 * psi1) + Vec3(-c, -s, 0.0) * psi2;
  } else {
    h.v = Vec3(c, s, 0.0);
    h.d1 = Vec3(-s, c, 0.0) * psi1;
    h.d2 = Vec3(-c, -s, 0.0) * (psi1 * psi1) + Vec3(-s, c, 0.0) * psi2;
  }
  return h;
}

// Below this |y_c x z_d| (sine of the angle between them) the main branch is
// ill-conditioned and the x_c branch takes over.
constexpr double kMinHeadingSine = 1e-3;

}  // namespace

DesiredAttitude desired_attitude_from_thrust(const ThrustVectorDerivatives& thrust, double yaw_rad,
                                             double yaw_rate_radps, double yaw_acceleration_radps2,
                                             const Vec3& fallback_body_z_ned, double min_force_N) {
  DesiredAttitude out;
  Jet z;
  if (thrust.force_ned_N.norm() < min_force_N) {
    out.degenerate = true;
    z.v = fallback_body_z_ned.normalized();
  } else {
    const Jet force{thrust.force_ned_N, thrust.force_rate_ned_Nps, thrust.force_acceleration_ned_Nps2};
    z = negate(normalized(force));  // z_d = -F/|F|
  }

  Jet x;
  Jet y;
  const Jet y_c = heading_jet(yaw_rad, yaw_rate_radps, yaw_acceleration_radps2, true);
  const Jet y_c_cross_z = cross(y_c, z);
  if (y_c_cross_z.v.norm() >= kMinHeadingSine) {
    x = normalized(y_c_cross_z);  // (5.9b)
    y = cross(z, x);              // (5.9c), unit because z, x are orthonormal
  } else {
    const Jet x_c = heading_jet(yaw_rad, yaw_rate_radps, yaw_acceleration_radps2, false);
    y = normalized(cross(z, x_c));
    x = cross(y, z);
  }

  Eigen::Matrix3d R;
  Eigen::Matrix3d dR;
  Eigen::Matrix3d ddR;
  R << x.v, y.v, z.v;
  dR << x.d1, y.d1, z.d1;
  ddR << x.d2, y.d2, z.d2;
  out.R_ned_from_desired = R;
  // R' = R hat(w) => w = vee(R^T R'); R^T R'' = hat(w)^2 + hat(w'), and hat(w)^2 is
  // symmetric, so vee (which keeps the skew part) extracts w'.
  out.angular_velocity_desired_radps = math::vee(R.transpose() * dR);
  out.angular_acceleration_desired_radps2 = math::vee(R.transpose() * ddR);
  return out;
}

}  // namespace tf::control
