#pragma once
// The accepted ranges of the disturbance parameters (scenario keys and validate()).
// They are plausibility bounds for a small multirotor scenario, wide enough for every
// thesis profile and narrow enough to catch unit slips (degrees for radians, km/h for
// m/s, ms for s). libs/disturbance/README.md ("Scenario keys") lists the same numbers.
#include <numbers>

#include "tf/params/fields.hpp"

namespace tf::disturbance::ranges {

inline constexpr params::Range kAirSpeedMps = params::closed(-60.0, 60.0);  // wind components, mean/amplitude
inline constexpr params::Range kForceN = params::closed(-1000.0, 1000.0);
inline constexpr params::Range kTorqueNm = params::closed(-100.0, 100.0);
inline constexpr params::Range kFrequencyHz = params::closed(0.0, 100.0);
inline constexpr params::Range kPhaseRad = params::closed(-2.0 * std::numbers::pi, 2.0 * std::numbers::pi);
inline constexpr params::Range kDirection = params::closed(-1000.0, 1000.0);  // normalised by the source
inline constexpr params::Range kTimeS = params::closed(0.0, 86400.0);         // instants after the start
inline constexpr params::Range kDurationS = params::closed(0.0, 86400.0);
inline constexpr params::Range kPulseMeanS = params::closed(-86400.0, 86400.0);  // a pulse may peak before t = 0
inline constexpr params::Range kPulseSigmaS = params::closed(1e-3, 86400.0);
inline constexpr params::Range kDrydenW20Mps = params::closed(0.0, 60.0);
inline constexpr params::Range kDrydenSigmaMps = params::closed(0.0, 30.0);
inline constexpr params::Range kDrydenLengthM = params::closed(1.0, 10000.0);
inline constexpr params::Range kDrydenMinAirspeedMps = params::closed(0.01, 60.0);
inline constexpr params::Range kDrydenMinAltitudeM = params::closed(0.1, 304.8);  // up to 1000 ft, the model's ceiling

}  // namespace tf::disturbance::ranges
