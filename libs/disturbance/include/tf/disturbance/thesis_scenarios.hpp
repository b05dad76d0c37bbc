#pragma once
// Disturbance profiles used in the thesis, as parameter sets and ready-made sets.
#include "tf/disturbance/constant_wrench.hpp"
#include "tf/disturbance/disturbance_set.hpp"
#include "tf/disturbance/gaussian_force.hpp"
#include "tf/disturbance/periodic_wind.hpp"
#include "tf/disturbance/sinusoidal_wrench.hpp"

namespace tf::disturbance {

/// Fig. 3.6: forward (north) wind 2.5 sin(pi t / 5) + 2.5 m/s, through drag.
[[nodiscard]] PeriodicWindParams thesis_periodic_wind_fig_3_6();

/// 5.6.3 (Table 5.2 scenario A): f_a = [5, 3, 0] N (NED).
[[nodiscard]] ConstantWrenchParams thesis_scenario_a_force();
/// 5.6.3: tau_a = [2 sin(2 pi t), -2 sin(2 pi t), 0] N m (body).
[[nodiscard]] SinusoidalWrenchParams thesis_scenario_a_torque();
/// 5.6.4 (scenario B), (5.15)-(5.16): f_x = g(35, 3, 10) + g(20, 5, 5), f_z = 0, and our
/// choice for the illegible f_y = g(20, 10, 5) + g(30, 35, 4) (see README.md: it makes
/// 31-39 s the only window where the force leaves the range seen in 0-28 s, as the
/// thesis describes for its out-of-distribution test window).
[[nodiscard]] GaussianForceParams thesis_scenario_b_force();

/// Sources "force" and "torque" of scenario A, no ground effect.
[[nodiscard]] DisturbanceSet make_thesis_scenario_a();
/// Source "wind_force" of scenario B, no ground effect.
[[nodiscard]] DisturbanceSet make_thesis_scenario_b();

}  // namespace tf::disturbance
