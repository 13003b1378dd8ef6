#pragma once
// The steps of build_motion(), one file each. Each checks the rules of its part of the spec
// and throws SpecError through source.fail(); warnings are appended to `warnings`.

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/curve/bspline.hpp>
#include <scriptmotion/curve/piecewise.hpp>
#include <scriptmotion/rotation/rotation.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/timing/timing.hpp>

#include <scriptmotion/base/number_format.hpp>

#include <functional>
#include <string>
#include <vector>

namespace scriptmotion {

using Diagnostics = std::vector<Diagnostic>;

// The numeric range of a spec (scriptmotion-spec(5), NUMERIC RANGE; scale_bounds.cpp): what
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

/// Checks degree, control point count and knot vector of a B-spline spec (spec-format.md,
/// "Degrees" and "Knots") and returns the knots, defaulting to clamped uniform ones.
std::vector<double> checked_knots(int degree, std::size_t point_count, const std::vector<double>& knots,
                                  const std::string& key, const SourceMap& source, Diagnostics& warnings);

/// The path as polynomial pieces, checked (cusps are errors, near cusps warnings).
PiecewisePolynomial<3> build_path(const PathSpec& spec, const SourceMap& source, Diagnostics& warnings);

/// The parameters u_i of a `through` path: u_0 = 0, u_{i+1} = u_i + |p_{i+1} - p_i|^alpha;
/// closed adds the parameter of the closing segment back to p_0 (size points + 1).
std::vector<double> through_parameters(const std::vector<Vec3>& points, Parameterization parameterization, bool closed);

/// The C2 cubic through `points` (natural ends, or a periodic loop when closed), checked:
/// enough points, no two consecutive equal. `key` names the list in messages ("path.through"),
/// point_key(i) its point i ("path.through[3]", "keys[3].p").
PiecewisePolynomial<3> build_through_path(const std::vector<Vec3>& points, Parameterization parameterization,
                                          bool closed, const std::string& key,
                                          const std::function<std::string(std::size_t)>& point_key,
                                          const SourceMap& source, Diagnostics& warnings);

/// Cusps, near cusps and stops of the path: exact minimum of |C'| on every piece (math.md 2.3).
/// Pieces of zero length are removed (with a warning). `key` names the list of points in
/// messages, e.g. "path.bspline.points".
void check_path_speed(PiecewisePolynomial<3>& path, const std::string& key, const SourceMap& source,
                      Diagnostics& warnings);

/// |dC/dx| on a piece of the path: its extremes, exact (math.md 2.3), in long double so that
/// their squares and cubes neither overflow nor underflow.
struct PieceSpeeds {
    long double smallest = 0, largest = 0;
};
std::vector<PieceSpeeds> path_piece_speeds(const PiecewisePolynomial<3>& path);

/// The rates the finished motion can reach (NUMERIC RANGE), bounded from its polynomial pieces:
/// the distance over all cycles, the speed, the acceleration (with the centripetal |K| S'^2
/// of the path's sharpest bend), the jerk and, with follow_path, the angular velocity and
/// acceleration; and with follow_path the path's |dC/dx| within [1e-100, 1e100]. An error at
/// timing_key (the timing: "timing.through", "keys", ...) or path_key for what exceeds them.
void check_motion_rates(const PiecewisePolynomial<3>& path, const Timing& timing, bool follow_path,
                        const std::string& path_key, const std::string& timing_key, const SourceMap& source);

/// The timing as a velocity curve (t, s) in path units, checked: t'(v) > 0 on every piece,
/// s within [0, length] unless the path is closed, the rules of `through` and `repeat`;
/// reversals and repeats that join with a jump are warnings. through_key names the (t, s)
/// keys of a `through` timing in messages: "timing.through", or "keys" for the keys form.
Timing build_timing(const TimingSpec& spec, double length, bool closed_path, const SourceMap& source,
                    Diagnostics& warnings, const std::string& through_key = "timing.through");

}  // namespace scriptmotion
