#pragma once
// The numeric range of the finished motion (scriptmotion-spec(5), NUMERIC RANGE): the rates
// it can reach, bounded before anything samples it.

#include "curve/path_builder.hpp"

#include <scriptmotion/curve/piecewise.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/timing/timing.hpp>

#include <optional>
#include <string>
#include <vector>

namespace scriptmotion {

/// A double at least x, with a relative margin of 1e-12 for the arithmetic that computed x and
/// the double arithmetic of what x bounds: how every bound of the look_at check is rounded.
double upward_bound(long double x);

/// The rates the finished motion can reach (NUMERIC RANGE), bounded from its polynomial pieces:
/// the distance over all cycles, the speed, the acceleration (with the centripetal |K| S'^2
/// of the path's sharpest bend), the jerk and, with follow_path (follow_path_up: the rotation's
/// up, when it is follow_path), the angular velocity and acceleration, and the path's |dC/dx|
/// within [1e-100, 1e100]. An error at timing_key (the timing: "timing.through", "keys", ...) or path_key for what exceeds them.
/// speeds: the extremes of |dC/dx| on each piece (CheckedPath::speeds, path_piece_speeds).
/// Returns the bounds the look_at check uses to prove clearance between its samples (and, for a
/// body carried by this motion's body, to bound its world acceleration).
MotionBounds check_motion_rates(const PiecewisePolynomial<3>& path, const std::vector<PieceSpeeds>& speeds, const Timing& timing,
                        const std::optional<Vec3>& follow_path_up, const std::string& path_key, const std::string& timing_key,
                        const SourceMap& source);

}  // namespace scriptmotion
