#pragma once
// The angular limits of `timing.fastest` (max_angular_speed, max_angular_acceleration;
// scriptmotion-spec(5) TIMING): where the rotation aims a direction D(s) that depends on the
// place along the path alone (follow_path: D = T; look_at a fixed point P: D = (P - C) / |P - C|),
// the frame turns at Omega(s) per unit arc length, so omega = Omega s' and
// alpha = Omega s'' + Omega_s s'^2: a cap W^2 / |Omega|^2 on x = s'^2 and a convex band
// |Omega u + Omega_s x| <= Al in (x, u = s''), beside the other limits of the phase plane.

#include "timing/fastest_interval.hpp"
#include "timing/fastest_limits.hpp"

#include <scriptmotion/curve/arclength.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <vector>

namespace scriptmotion {

/// The frame the angular limits of spec bound (none where they are absent, or where the rotation
/// does not turn: none and fixed keep omega = alpha = 0); refuses the forms whose rotation does not
/// depend on s alone, with the key.
AngularFrame angular_frame(const FastestSpec& fastest, const RotationSpec& rotation, const SourceMap& source);

/// Omega and Omega_s at one place (the grid's point values), set in g; at a joint of the path also
/// those of the piece that ends there (the phase plane takes both) and whether Omega jumps.
void add_frame_rates(const AngularFrame& frame, const ArcLength& arc_length, double s, PathGeometry& g);

/// The speed cap of max_angular_speed at one place: W sqrt(g.angular_cap) / |Omega| (infinite
/// where Omega = 0).
double angular_speed_bound(const FastestLimits& limits, const PathGeometry& g);

/// r narrowed to the s'' allowed by max_angular_acceleration at x = s'^2 (emptied where none is).
void narrow_by_angular_acceleration(const FastestLimits& limits, const PathGeometry& g, double x, AccelerationRange& r);

/// Extra grid nodes for the angular limits between the nodes s: the extremes of |Omega| (a peak
/// is a dip of the cap; at a zero the band's cap |Omega_s| x <= Al alone binds) and halvings where
/// the frame turns by more than 0.02 rad over an interval or Omega changes fast, or (where an
/// angular limit may bind) Omega or Omega_s departs from linear by more than 1e-5.
std::vector<double> angular_nodes(const FastestLimits& limits, const ArcLength& arc_length, const std::vector<double>& s);

/// Checks the frame along the grid before solving: defined (|up x D| above sin 1e-6, D = P - C
/// nonzero) and continuous (a corner of the path where the follow_path frame would jump), else
/// throws SpecError through source.fail() naming the limit and the place; then lowers each node's
/// angular speed cap by the cap's bend over its intervals (x is linear in s on each: its chord
/// then stays under the cap at the middle, where it would pass above a convex cap most).
void prepare_angular_grid(const AngularFrame& frame, const FastestLimits& limits, const ArcLength& arc_length,
                          const std::vector<double>& s, std::vector<PathGeometry>& grid, const SourceMap& source);

/// omega, alpha and d alpha / dt enclosed over a box: the path piece over u, the timing's
/// s', s'', s''' over the box (the whole line where an enclosure is undefined).
struct AngularBox {
    IntervalVec omega, alpha, jerk;
};
AngularBox enclose_angular(const AngularFrame& frame, const PolynomialPiece<3>& path, Interval u, Interval s1, Interval s2,
                           Interval s3);

/// |omega| and |alpha| at one place and speed (s', s''), for the certificate's quick estimate.
std::array<double, 2> angular_rates(const AngularFrame& frame, const ArcLength& arc_length, double s, bool left, double speed,
                                    double acceleration);

}  // namespace scriptmotion
