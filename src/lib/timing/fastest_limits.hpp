#pragma once
// The limits of `timing.fastest` as the solvers take them (scriptmotion-spec(5) TIMING), and
// the path's geometry by arc length at one place: the unit tangent T = C_s and K = C_ss.

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace scriptmotion {

/// The rotation the angular limits bound (fastest_angular.hpp): none, the follow_path frame
/// (aiming D = T) or look_at a fixed point (D = target - C, normalised), with world up.
struct AngularFrame {
    enum class Aim { none, tangent, point } aim = Aim::none;
    std::array<double, 3> up{0, 0, 1}, target{};
};

/// The limits of one fastest timing, in path units; an absent limit is infinite.
struct FastestLimits {
    double max_speed = INFINITY, max_acceleration = INFINITY, max_jerk = INFINITY;
    std::array<double, 3> axis_speed{INFINITY, INFINITY, INFINITY};
    std::array<double, 3> axis_acceleration{INFINITY, INFINITY, INFINITY};
    double start_speed = 0, end_speed = 0;
    double max_angular_speed = INFINITY, max_angular_acceleration = INFINITY;
    AngularFrame frame;  ///< what the angular limits bound
};

/// The path at arc length s: T = C_s (unit) and K = C_ss (the curvature vector); with angular
/// limits, the frame's Omega and Omega_s per unit arc length (zero without), at a joint of the
/// path the Omega_s of the piece that ends there and whether Omega jumps, and the fraction of the
/// angular speed's cap W^2 / |Omega|^2 the node takes (fastest_angular.hpp).
struct PathGeometry {
    std::array<double, 3> tangent{}, curvature{};
    std::array<double, 3> angular{}, angular_rate{}, angular_before{}, angular_rate_before{};
    bool angular_jump = false;
    double angular_cap = 1;
};

/// The speed limit of the path at one place alone: min(max_speed, axis_speed_i / |T_i|).
double speed_bound(const FastestLimits& limits, const PathGeometry& g);

/// The interval [lo, hi] of s'' allowed at squared speed x = s'^2 by the acceleration limits;
/// empty (lo > hi) where none is.
struct AccelerationRange {
    double lo = -INFINITY, hi = INFINITY;
};
AccelerationRange acceleration_range(const FastestLimits& limits, const PathGeometry& g, double x);

/// The squared speed x_j = s'^2 at the grid's s_j.
struct PhasePlaneProfile {
    std::vector<double> squared_speed;
};

/// Where the forward/backward passes found the limits cannot be met, for a located message.
struct PhasePlaneFailure {
    bool failed = false;
    bool at_start = false;  ///< the start speed is the problem (else the end speed)
    double s = 0;           ///< where
    double reachable = 0;   ///< the highest speed possible there
};

/// The time-optimal squared speed on the grid s (increasing, grid[j] the path at s[j]; no jerk limit): the
/// backward pass (the largest x_j from which the end is reachable decelerating as hard as allowed,
/// the limits taken at s_j) and the forward pass (accelerating as hard as allowed, capped by
/// the backward pass), u constant on each interval: s(t) piecewise quadratic.
PhasePlaneProfile solve_phase_plane(const FastestLimits& limits, const std::vector<PathGeometry>& grid,
                                    const std::vector<double>& s, PhasePlaneFailure& failure);

}  // namespace scriptmotion
