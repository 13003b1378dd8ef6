#pragma once
// The knot vector of a B-spline spec (the path's and the timing's), checked.

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <string>
#include <vector>

namespace scriptmotion {

/// Checks degree, control point count and knot vector of a B-spline spec (scriptmotion-spec(5)
/// PATH) and returns the knots, defaulting to clamped uniform ones.
std::vector<double> checked_knots(int degree, std::size_t point_count, const std::vector<double>& knots,
                                  const std::string& key, const SourceMap& source, Diagnostics& warnings);

}  // namespace scriptmotion
