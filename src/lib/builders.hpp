#pragma once
// The steps of build_motion(), one file each. Each checks the rules of its part of the spec
// and throws SpecError through source.fail(); warnings are appended to `warnings`.

#include <scriptmotion/bspline.hpp>
#include <scriptmotion/error.hpp>
#include <scriptmotion/piecewise.hpp>
#include <scriptmotion/spec.hpp>
#include <scriptmotion/timing.hpp>

#include <scriptmotion/number_format.hpp>

#include <functional>
#include <string>
#include <vector>

namespace scriptmotion {

using Diagnostics = std::vector<Diagnostic>;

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

/// The timing as a velocity curve (t, s) in path units, checked: t'(v) > 0 on every piece,
/// s within [0, length] unless the path is closed, the rules of `through` and `repeat`;
/// reversals and repeats that join with a jump are warnings. through_key names the (t, s)
/// keys of a `through` timing in messages: "timing.through", or "keys" for the keys form.
Timing build_timing(const TimingSpec& spec, double length, bool closed_path, const SourceMap& source,
                    Diagnostics& warnings, const std::string& through_key = "timing.through");

}  // namespace scriptmotion
