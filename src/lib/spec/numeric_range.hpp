#pragma once
// The numeric range of a spec: the bounds every builder checks its part against.

#include <scriptmotion/base/math.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <string>

namespace scriptmotion {

// The numeric range of a spec (scriptmotion-spec(5), NUMERIC RANGE): what
// a double can hold of a motion. Each bound keeps the quantities that the evaluation squares,
// cubes or divides by within the normal range of a double (about 1e-308 to 1e308), with room
// to spare for the constant factors and sums around them.

/// |coordinate| of any point: the chords and derivatives of the path are squared.
inline constexpr double kLargestCoordinate = 1e150;
/// |dC/dx| on a piece (x its own variable in [0, 1]): |C'|^2 and 1/|C'|^2 stay normal.
inline constexpr double kLargestPathSpeed = 1e150, kSmallestPathSpeed = 1e-150;
/// The same with follow_path, whose dK/ds takes 1/|C'|^3.
inline constexpr double kLargestFollowPathSpeed = 1e100, kSmallestFollowPathSpeed = 1e-100;
/// A nonzero span between consecutive knots of a B-spline: its conversion to polynomial pieces
/// takes 1/span^degree (degree <= 5), so with points within 1e150 the spans stay within these.
inline constexpr double kShortestKnotSpan = 1e-30, kLongestKnotSpan = 1e30;
/// dt/dx of a timing piece or the spacing of rotation keys [T]: Timing::at takes 1/(dt/dx)^5
/// for the jerk (normal from 1.7e-62 to 3.4e61), the rotation spline 1/h^3.
inline constexpr double kShortestTime = 1e-60, kLongestTime = 1e60;
/// |angular velocity| given at the ends of rotation.through [rad/T]: the curve's angular
/// acceleration goes up to 64 |W|^2 (the bounds of its basis derivatives, times the end step
/// h |W| / 6 squared, over h^2), which must stay within kLargestRate. Within this and the key
/// spacing bound the rotation's rates stay there (steps the solver finds are angles).
inline constexpr double kLargestAngularVelocity = 1e70;
/// The largest speed, acceleration, jerk, angular velocity and angular acceleration the motion
/// may reach: each is squared somewhere (|v| = sqrt(v.v) in the speed column and the summary,
/// S'^2 in |K| S'^2), so below 1e154 with room to spare.
inline constexpr double kLargestRate = 1e150;
/// The largest distance s the motion may reach [L] (it is not squared).
inline constexpr double kLargestDistance = 1e300;

/// "about 1e+200": the order of magnitude of a value (long double: it may lie outside the
/// range of a double); "beyond the range of a double" for an infinity or NaN. For scale messages.
std::string magnitude_text(long double value);

/// Every coordinate of p within kLargestCoordinate, or an error at `key`.
void check_point_range(const Vec3& p, const std::string& key, const SourceMap& source);

}  // namespace scriptmotion
