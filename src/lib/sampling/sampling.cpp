#include <scriptmotion/sampling/sampling.hpp>

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace scriptmotion {

namespace {

// How many times every() gives, and whether the last one is t1 itself.
struct StepCount {
    double count;
    bool exact_end;
};

StepCount step_count(double t0, double t1, double dt) {
    if (dt > t1 - t0 && t1 > t0) return {2, true};  // a step longer than the range still gives both ends
    const double steps = (t1 - t0) / dt;
    // Past 2^52 steps t0 + k dt no longer tells k from k + 1: a count far above any sampling limit.
    if (!(steps < 0x1p52)) return {std::floor(steps) + 1, false};
    const double n = std::round(steps);
    if (std::abs(t0 + n * dt - t1) <= 1e-9 * dt) return {n + 1, true};
    double k = std::floor(steps);
    while (k > 0 && t0 + k * dt > t1) k -= 1;
    while (t0 + (k + 1) * dt <= t1) k += 1;
    return {k + 1, false};
}

}  // namespace

double SampleTimes::count_every(double t0, double t1, double dt) { return step_count(t0, t1, dt).count; }

SampleTimes SampleTimes::every(double t0, double t1, double dt) {
    SampleTimes s;
    s.kind_ = Kind::step;
    s.t0_ = t0;
    s.t1_ = t1;
    s.step_ = dt;
    const StepCount c = step_count(t0, t1, dt);
    s.count_ = static_cast<std::size_t>(c.count);
    s.exact_end_ = c.exact_end;
    return s;
}

SampleTimes SampleTimes::evenly(double t0, double t1, std::size_t n) {
    SampleTimes s;
    s.kind_ = Kind::even;
    s.t0_ = t0;
    s.t1_ = t1;
    s.count_ = n;
    return s;
}

SampleTimes SampleTimes::listed(std::vector<double> times) {
    SampleTimes s;
    s.kind_ = Kind::list;
    s.count_ = times.size();
    s.list_ = std::move(times);
    return s;
}

double SampleTimes::operator[](std::size_t k) const {
    switch (kind_) {
        case Kind::step:
            if (exact_end_ && k + 1 == count_) return t1_;
            return t0_ + static_cast<double>(k) * step_;
        case Kind::even:
            if (k + 1 == count_) return t1_;
            return t0_ + (t1_ - t0_) * (static_cast<double>(k) / static_cast<double>(count_ - 1));
        case Kind::list:
            break;
    }
    return list_[k];
}

std::optional<double> velocity_step(Velocities velocities, std::optional<double> step,
                                    std::optional<double> sampling_step) {
    if (velocities == Velocities::exact) {
        if (step) throw ArgumentError({parameter("step"), " applies to ", parameter("velocity"), " step only"});
        return std::nullopt;
    }
    if (!step && !sampling_step) {
        throw ArgumentError({parameter("velocity"), " step needs ", parameter("step"),
                             " H: there is no sampling step to take it from"});
    }
    return step ? step : sampling_step;
}

void Sampler::continue_sign(State& state) {
    if (first_ ? state.orientation.w < 0 : dot(state.orientation, previous_) < 0) {
        state.orientation = -state.orientation;
    }
    previous_ = state.orientation;
    first_ = false;
}

Sampler::Sampler(const Motion& motion, std::optional<double> step) : motion_(&motion), step_(step) {
    if (step_) motion.check_step(*step_);
}

State Sampler::next(double t) {
    State state = step_ ? motion_->step_state(t, *step_, hint_) : motion_->at(t, hint_);
    continue_sign(state);
    return state;
}

void Sampler::sample(std::span<const double> times, std::span<State> out) {
    if (step_) {
        motion_->sample_steps(times, *step_, out, hint_);
    } else {
        motion_->sample(times, out, hint_);
    }
    for (State& state : out) continue_sign(state);
}

void Sampler::run(const SampleTimes& times, SampleSink& sink, Progress* progress) {
    // A block of times at a time through the batch call, in a buffer of fixed size: the same
    // states as next() gives one by one, faster, and memory does not grow with the count.
    constexpr std::size_t kBlock = 128;
    double block_times[kBlock];
    State block[kBlock];
    for (std::size_t first = 0; first < times.size(); first += kBlock) {
        const std::size_t n = std::min(kBlock, times.size() - first);
        for (std::size_t i = 0; i < n; ++i) block_times[i] = times[first + i];
        sample({block_times, n}, {block, n});
        for (std::size_t i = 0; i < n; ++i) sink.write(block[i], 0);
        advance(progress, double(first + n), double(times.size()));
    }
}

}  // namespace scriptmotion
