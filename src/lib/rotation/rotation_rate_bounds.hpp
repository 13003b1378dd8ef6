#pragma once
// Certified bounds on the angular rates of a motion's own rotation over its whole time range,
// which the look_at check composes up a chain of parents (scriptmotion-spec(5) ROTATION,
// look_at): a bound, never a sampled maximum.

#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/rotation/kks_spline.hpp>

#include <optional>

namespace scriptmotion {

/// Bounds on |omega(t)| and |alpha(t)| [rad/T, rad/T^2].
struct AngularRateBounds {
    double velocity = 0;
    double acceleration = 0;
};

/// The KKS curve's rates from its closed form (kks_spline.hpp) and the cumulative basis'
/// derivatives, Btilde_i' = 3 N_{i,2} / (t_{i+3} - t_i) and Btilde_i'' = 3 N_{i,2}' / (t_{i+3} - t_i)
/// with 0 <= N_{i,2} <= 1 and |N_{i,2}'| <= 2 / (the shorter of its two knot spans): per span,
/// |omega| <= sum 2 |Btilde_i'| |omega_i| and |alpha| <= sum 2 |Btilde_i''| |omega_i| +
/// sum_{j<i} 4 |Btilde_j'| |Btilde_i'| |omega_j| |omega_i|.
AngularRateBounds kks_rate_bounds(const QuaternionSpline& spline);

/// The bounds of the motion's rotation: 0 for none and fixed, kks_rate_bounds for through,
/// Motion::bounds() for follow_path; nullopt for a look_at point (a body aimed by the scene
/// has its rotation left out of its motion, and the scene has no bound for it).
std::optional<AngularRateBounds> rotation_rate_bounds(const Motion& motion);

}  // namespace scriptmotion
