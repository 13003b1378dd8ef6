#pragma once
// Sampled states written straight into caller-owned columns (structure of arrays, one row per
// time), for one motion or many at once on every core: what the Python module's
// sample(out=...) and sample_many() fill, with no allocation per sample.

#include <scriptmotion/motion/motion.hpp>

#include <cstddef>
#include <optional>
#include <span>

namespace scriptmotion {

/// Where each quantity of row k goes: t[k], position[3k..3k+2], orientation[4k..4k+3] (w, x, y, z), ...
struct StateColumns {
    double* t;
    double* position;
    double* velocity;
    double* acceleration;
    double* orientation;
    double* angular_velocity;
    double* angular_acceleration;
    double* distance;
    double* path_parameter;
};

/// Writes state as row k; body_frame: the angular rates in the body frame (eval --body-frame).
void put_state_row(const StateColumns& out, std::size_t k, const State& state, bool body_frame);

/// The states of motion at times, as Sampler gives them (sign-continuous q; step velocities
/// with a step), into rows 0 to times.size() - 1. Every time is checked to be in the motion's
/// range first (ArgumentError naming times[k]), so nothing is written for a refused call.
void sample_into(const Motion& motion, std::span<const double> times, std::optional<double> step, bool body_frame,
                 const StateColumns& out);

/// sample_into for each motion m, into rows m * times.size() onwards, on `threads` threads (0:
/// one per core, at most one per motion). Each motion is sampled whole by one thread with its
/// own Sampler, so the bits are those of sampling it alone, whatever the threads. The times are
/// checked against every motion before any is sampled.
void sample_many_into(std::span<const Motion* const> motions, std::span<const double> times,
                      std::optional<double> step, bool body_frame, const StateColumns& out, unsigned threads = 0);

}  // namespace scriptmotion
