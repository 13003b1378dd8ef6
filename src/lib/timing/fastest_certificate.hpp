#pragma once
// The certificate of a fastest timing: an upper bound, proven by interval arithmetic, of each
// given limit's quantity over continuous time along the built timing and path
// (scriptmotion-spec(5) TIMING, "Certificate").

#include "timing/fastest_limits.hpp"

#include <scriptmotion/curve/arclength.hpp>
#include <scriptmotion/timing/fastest.hpp>
#include <scriptmotion/timing/timing.hpp>

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace scriptmotion {

/// The proven upper bound / limit of each kind of limit, and every limit's largest value found.
struct FastestCertificate {
    double speed_ratio = 0;         ///< max_speed, axis_speed
    double acceleration_ratio = 0;  ///< max_acceleration, axis_acceleration
    double jerk_ratio = 0;          ///< max_jerk
    std::vector<FastestMaximum> maxima;
};

/// The path at a location by arc length (T = C_s, K = C_ss), as Motion computes them.
PathGeometry path_geometry(const ArcLength& arc_length, const PathLocation& where);

/// The location at arc length s by Newton's method on the exact S(u) of its piece (bisection
/// kept): what ArcLength::locate() gives to rounding, without building its fits. `left`: at a
/// joint, the piece that ends there.
PathLocation arc_location(const ArcLength& arc_length, double s, bool left = false);

/// Bounds |v|, |v_i|, |a|, |a_i| and |j| over every piece of the timing, where the built pieces
/// are polynomials (t(x), s(x)) and the path's pieces polynomials C(u): on a box of x, interval
/// arithmetic encloses the quantity and its time derivative; where the derivative keeps its
/// sign the largest value is at an end of the box (evaluated), else the mean value theorem
/// bounds it from the middle, and a box that bounds too loosely is halved (branch and bound,
/// up to 2^-40 of a piece). `ends`: where each piece of the timing starts on the path and the
/// last ends (pieces + 1 locations), or empty to locate them. `line`: the unit tangent of a
/// straight path (zero curvature at three or more points of each cubic piece, hence
/// everywhere), whose acceleration and jerk are then T s'' and T s''' exactly.
FastestCertificate certify_fastest(const FastestLimits& limits, const Timing& timing, const ArcLength& arc_length,
                                   std::span<const PathLocation> ends = {},
                                   const std::optional<std::array<double, 3>>& line = std::nullopt);

/// A quick estimate of the certificate's ratios (not a bound): the values at the ends and the
/// middle of every piece of the timing, so that a grid solution's excess between its nodes is
/// stretched away before the certificate's one pass. `ends`: the path where each piece starts
/// and the last ends (pieces + 1, the grid's own), or empty to locate them.
FastestCertificate estimate_fastest(const FastestLimits& limits, const Timing& timing, const ArcLength& arc_length,
                                   std::span<const PathGeometry> ends = {});

}  // namespace scriptmotion
