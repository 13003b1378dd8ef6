#pragma once
// The time derivative of |j|^2 along a built timing and path, enclosed over a box, for the
// certificate's jerk check (scriptmotion-spec(5) TIMING, "Certificate"): with it the mean value
// bound of |j| tightens quadratically near a maximum, as those of the other limits do.

#include "timing/fastest_interval.hpp"

#include <scriptmotion/curve/piecewise.hpp>

#include <array>
#include <optional>

namespace scriptmotion {

/// Velocity, acceleration, jerk and snap (d^k r / dt^k, k = 1..4) of the motion over a box: x in
/// X of a timing piece (t(x), s(x)) and u in U of a path piece C(u), by interval Taylor series
/// (the timing's inverted to s(t), the arc length's inverted to u(s), then composed). `line`:
/// the unit tangent of a straight path (then r'' = T s'' and so on exactly).
std::array<IntervalVec, 4> motion_derivatives(const PolynomialPiece<2>& timing, Interval x, const PolynomialPiece<3>& path,
                                              Interval u, const std::optional<std::array<double, 3>>& line);

/// d|j|^2/dt = 2 j . snap over the box (motion_derivatives()).
Interval jerk_squared_rate(const PolynomialPiece<2>& timing, Interval x, const PolynomialPiece<3>& path, Interval u,
                           const std::optional<std::array<double, 3>>& line);

}  // namespace scriptmotion
