// Step velocities (scriptmotion(1) STEP VELOCITIES): the velocity and angular velocity that
// carry the body from its exact pose at the step's start to its exact pose at the step's end
// in the step's time, which is what a fixed-step engine moving a scripted body needs.
#include <scriptmotion/motion/motion.hpp>

#include "motion/step_velocity.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/rotation/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace scriptmotion {


// The step's velocities into `row`, from the exact states at its ends. b - a is exact or within
// half an ulp; r(b) - r(a) of two nearby positions is exact (Sterbenz), so the mean velocity's
// only error beyond a division's rounding is that of the positions themselves, divided by h.
void set_step_velocities(State& row, const State& begin, const State& end, const Motion::Step& step) {
    const double h = step.end - step.begin;
    const Vec3 velocity = (end.position - begin.position) / h;
    Quat turn = end.orientation * conjugate(begin.orientation);
    if (turn.w < 0) turn = -turn;  // the shorter way round: log's |v| <= pi/2, an angle <= pi
    const Vec3 angular_velocity = quat_log(turn) * 2 / h;
    row.velocity = velocity;
    row.angular_velocity = angular_velocity;
}


double Motion::time_spacing() const {
    const double largest = std::max(std::abs(start_time()), std::abs(end_time()));
    return std::nextafter(largest, std::numeric_limits<double>::infinity()) - largest;
}

void Motion::check_step(double h) const {
    if (!std::isfinite(h)) throw ArgumentError({parameter("step"), " must be a finite number of seconds"});
    if (!(h >= time_spacing())) {
        throw ArgumentError({parameter("step"), " = " + number_text(h) + " is shorter than " +
                                                    number_text(time_spacing()) +
                                                    ", the spacing of doubles at the motion's time range [" +
                                                    number_text(start_time()) + ", " + number_text(end_time()) + "]"});
    }
}

Motion::Step Motion::step(double t, double h) const {
    const double t0 = start_time(), t1 = end_time();
    const double at = std::clamp(t, t0, t1);
    if (at < t1) return {at, std::min(at + h, t1)};
    return {std::max(t1 - h, t0), t1};  // the very end: the step before it
}

State Motion::step_state(double t, double h) const {
    SampleHint hint;
    return step_state(t, h, hint);
}

State Motion::step_state(double t, double h, SampleHint& hint) const {
    check_step(h);
    State row = at(t, hint);
    const Step step = this->step(t, h);
    const bool forward = step.begin == std::clamp(t, start_time(), end_time());
    const State other = at(forward ? step.end : step.begin, hint);
    set_step_velocities(row, forward ? row : other, forward ? other : row, step);
    return row;
}

void Motion::sample_steps(std::span<const double> times, double h, std::span<State> out) const {
    SampleHint hint;
    sample_steps(times, h, out, hint);
}

void Motion::sample_steps(std::span<const double> times, double h, std::span<State> out, SampleHint& hint) const {
    if (times.size() != out.size()) {
        throw std::invalid_argument("Motion::sample_steps: " + std::to_string(times.size()) + " times but room for " +
                                    std::to_string(out.size()) + " states");
    }
    check_step(h);
    // The rows through the batch call, then the steps' other ends through it: the same states
    // as at(), so the same bits as step_state(). Where a step's other end is exactly the next
    // row's time (or, at the end, the row before's: with H the sampling step, often; with a dt
    // that is a power of two, always), that row's state is taken instead of evaluating the same
    // time twice (at() does not depend on the hint).
    constexpr std::size_t kBlock = 64;
    Step steps[kBlock];
    double other_times[kBlock];
    State others[kBlock];
    const State* other_of[kBlock];  // the state at each row's other end (nullptr: in others, in order)
    bool forward[kBlock];
    for (std::size_t first = 0; first < times.size(); first += kBlock) {
        const std::size_t n = std::min(kBlock, times.size() - first);
        const std::span<State> rows = out.subspan(first, n);
        sample(times.subspan(first, n), rows, hint);
        std::size_t count = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const double t = times[first + i];
            steps[i] = step(t, h);
            forward[i] = steps[i].begin == std::clamp(t, start_time(), end_time());
            const double other = forward[i] ? steps[i].end : steps[i].begin;
            if (i + 1 < n && times[first + i + 1] == other) {
                other_of[i] = &rows[i + 1];
            } else if (i > 0 && times[first + i - 1] == other) {
                other_of[i] = &rows[i - 1];
            } else {
                other_of[i] = nullptr;
                other_times[count++] = other;
            }
        }
        sample({other_times, count}, {others, count}, hint);
        for (std::size_t i = 0, j = 0; i < n; ++i)
            if (!other_of[i]) other_of[i] = &others[j++];
        // The velocities last: every row's position and orientation are read before any is written
        // (set_step_velocities writes only velocities, which no other end reads).
        for (std::size_t i = 0; i < n; ++i) {
            State& row = rows[i];
            const State& other = *other_of[i];
            set_step_velocities(row, forward[i] ? row : other, forward[i] ? other : row, steps[i]);
        }
    }
}

}  // namespace scriptmotion
