#pragma once
// What binds a fastest timing (`scriptmotion info`, scriptmotion(1) INFO): for each limit the
// spec's `timing.fastest` gives, its maximum over the built motion, where and when, and the
// fraction of the time it is active.
//
// Measured on the motion itself (its own motion, in its parent's frame, for a scene's body),
// not taken from the solver: each maximum by info's extreme finder (summary.hpp), with 64
// samples between consecutive breakpoints (at least 4096 in all), each sampled local maximum
// refined by golden-section search to 1e-12 of the duration; the active fraction by the
// midpoint rule on 64 equal parts of each piece between breakpoints, a part counting as active
// when the quantity at its middle is within
// kActiveTolerance (relative) of the limit. The jerk is the whole vector da/dt, from the path's
// third derivative and the timing's (tests/test_timing_report.cpp checks it by differences).

#include <scriptmotion/base/math.hpp>
#include <scriptmotion/motion/motion.hpp>

#include <optional>
#include <string>
#include <vector>

namespace scriptmotion {

/// A quantity within this fraction of its limit is active (value >= limit (1 - kActiveTolerance)).
inline constexpr double kActiveTolerance = 1e-6;

/// One limit of `timing.fastest` measured on the motion.
struct LimitReport {
    std::string key;         ///< the spec's key: "max_speed", "axis_speed" (with axis 0..2), ...
    int axis = -1;           ///< the world axis of axis_speed and axis_acceleration, else -1
    double limit = 0;        ///< the limit's value
    double value = 0;        ///< its quantity's maximum over the motion
    double time = 0;         ///< [T] where the maximum is
    double distance = 0;     ///< s along the path there [L]
    double path_parameter = 0;  ///< u, the path spline's parameter there
    Vec3 position;           ///< [L] the body's position there (its own motion's)
    double active_fraction = 0;  ///< of the duration, where the quantity is within kActiveTolerance of the limit
};

/// The limits of a fastest timing measured on its motion, in the spec's key order.
struct TimingReport {
    double duration = 0;               ///< [T] the solved timing's
    std::vector<LimitReport> limits;   ///< max_speed, max_acceleration, max_jerk, axis_speed x3, axis_acceleration x3, angular
};

/// The report of a motion whose timing is `fastest`, or nullopt for another timing form.
std::optional<TimingReport> timing_report(const Motion& motion);

/// {"duration":..,"tolerance":1e-06,"max_speed":L,"axis_speed":[L,L,L],..} on one line: each
/// given limit under its spec key (axis limits as arrays by axis), each L
/// {"limit":..,"value":..,"t":..,"s":..,"u":..,"position":[x,y,z],"active_fraction":..};
/// numbers shortest round trip (number_format.hpp).
std::string timing_report_json(const TimingReport& report);

}  // namespace scriptmotion
