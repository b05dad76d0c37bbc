#pragma once
// C^4 transition function used to blend trajectories and to build rest-to-rest moves.
#include <array>

namespace tf::trajectory {

/// sigma(s) = 126 s^5 - 420 s^6 + 540 s^7 - 315 s^8 + 70 s^9 on [0, 1]: the unique
/// 9th-order polynomial with sigma(0) = 0, sigma(1) = 1 and derivatives 1..4 equal to
/// zero at both ends. Outside [0, 1] it is clamped (0 or 1, derivatives 0), so it is
/// C^4 on the whole real line.
///
/// Returns {sigma, sigma', sigma'', sigma''', sigma''''} with respect to s.
std::array<double, 5> smooth_step_c4(double s);

/// Same, with respect to time for a transition that starts at t0 and lasts T (> 0):
/// s = (t - t0) / T, derivatives scaled by T^-k.
std::array<double, 5> smooth_step_c4_in_time(double t_s, double t0_s, double duration_s);

/// Peak of sigma'(s) (at s = 1/2): 315/128. A rest-to-rest move of length L over T
/// seconds reaches the peak speed L * 315 / (128 T).
inline constexpr double kSmoothStepPeakSlope = 315.0 / 128.0;

}  // namespace tf::trajectory
