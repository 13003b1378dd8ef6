#pragma once
// The steps of build_motion(), one file each. Each checks the rules of its part of the spec
// and throws SpecError through source.fail(); warnings are appended to `warnings`.

#include <scriptmotion/bspline.hpp>
#include <scriptmotion/error.hpp>
#include <scriptmotion/piecewise.hpp>
#include <scriptmotion/spec.hpp>
#include <scriptmotion/timing.hpp>

#include <scriptmotion/number_format.hpp>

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

/// Cusps, near cusps and stops of the path: exact minimum of |C'| on every piece (math.md 2.3).
/// Pieces of zero length are removed (with a warning).
void check_path_speed(PiecewisePolynomial<3>& path, const std::string& key, const SourceMap& source,
                      Diagnostics& warnings);

/// The timing as a velocity curve (t, s) in path units, checked: t'(v) > 0 on every piece,
/// s within [0, length]; reversals are warnings.
Timing build_timing(const TimingSpec& spec, double length, const SourceMap& source, Diagnostics& warnings);

}  // namespace scriptmotion
