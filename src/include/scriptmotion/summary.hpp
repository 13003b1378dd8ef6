#pragma once
// What a user needs to know about a motion before sampling it (`scriptmotion info`): its time
// range, path length, spans, and the extremes of speed, acceleration, angular speed and
// angular acceleration, each with the time where it occurs.
//
// The extremes are found by sampling (at least 64 samples per timing piece and 4096 in all)
// and then refining every sampled local extreme by golden-section search on its bracket, to
// 1e-12 of the duration in time: for a smooth quantity that is far below 1e-9 relative in
// value. Where a quantity jumps (at a knot) the extreme is its one-sided limit there.

#include <scriptmotion/motion.hpp>

#include <cstddef>

namespace scriptmotion {

/// An extreme value of a quantity and where it occurs.
struct Extreme {
    double value = 0;  ///< the extreme value
    double time = 0;   ///< [T] where it occurs
    Vec3 position;     ///< [L] the body's position then
};

/// The summary of a motion.
struct MotionSummary {
    double start_time = 0, end_time = 0;  ///< [T]
    double path_length = 0;               ///< [L]
    std::size_t path_spans = 0;           ///< polynomial pieces of the path
    std::size_t timing_spans = 0;         ///< polynomial pieces of one timing cycle
    int repeat = 1;                       ///< timing cycles
    Extreme min_speed, max_speed;         ///< |v| [L/T]
    Extreme max_acceleration;             ///< |a| [L/T^2]
    Extreme max_angular_speed;            ///< |omega| [rad/T]
    Extreme max_angular_acceleration;     ///< |alpha| [rad/T^2]
    Extreme max_curvature;                ///< curvature of the path at the body's position [1/L]
};

/// Summarises a motion (see the header comment for how the extremes are found).
MotionSummary summarize(const Motion& motion);

}  // namespace scriptmotion
