#pragma once
// Which times to sample (scriptmotion(1) eval, NUMBERS AND SAMPLING RULES) and the loop that samples a motion in order,
// warm-starting every sample from the one before and keeping the quaternion's sign continuous.

#include <scriptmotion/base/progress.hpp>
#include <scriptmotion/base/time_range.hpp>
#include <scriptmotion/motion/motion.hpp>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace scriptmotion {

/// A list of sample times, computed on demand (never accumulated) so memory does not grow.
class SampleTimes {
public:
    /// t_k = t0 + k dt while t_k <= t1; the last time is exactly t1 when |t0 + n dt - t1| <= 1e-9 dt.
    /// A dt longer than t1 - t0 > 0 gives t0 and t1.
    static SampleTimes every(double t0, double t1, double dt);
    /// How many times every(t0, t1, dt) gives, exactly, as a double (a tiny dt may ask for more
    /// than a size_t counts); past 2^52 steps, floor((t1 - t0) / dt) + 1, or infinity.
    static double count_every(double t0, double t1, double dt);
    /// n >= 2 times evenly spaced over [t0, t1], the first exactly t0, the last exactly t1.
    static SampleTimes evenly(double t0, double t1, std::size_t n);
    /// Exactly these times, in this order.
    static SampleTimes listed(std::vector<double> times);

    std::size_t size() const { return count_; }
    double operator[](std::size_t k) const;

private:
    enum class Kind { step, even, list } kind_ = Kind::list;
    double t0_ = 0, t1_ = 0, step_ = 0;
    std::size_t count_ = 0;
    bool exact_end_ = false;
    std::vector<double> list_;
};

/// Which velocities sampled states carry (scriptmotion(1) STEP VELOCITIES).
enum class Velocities {
    exact,  ///< v(t) and omega(t)
    step,   ///< the mean velocity and the constant angular velocity over [t, t + H]
};

/// The step H of step velocities: `step` when given, else `sampling_step` (the step between
/// samples); nullopt for exact velocities. Throws ArgumentError when a step is given with exact
/// velocities, or when neither gives H.
std::optional<double> velocity_step(Velocities velocities, std::optional<double> step,
                                    std::optional<double> sampling_step);

/// Receives states in order, each with the index of its body (writers implement it).
class SampleSink {
public:
    virtual ~SampleSink() = default;
    /// body: the index of the state's body in Scene::bodies(); 0 for one body's output.
    virtual void write(const State& state, std::size_t body) = 0;
};

/// Samples the motion at each time in order and hands each state to `sink`. The first
/// quaternion has w >= 0; each later one is the sign closest to the one before. With a step h,
/// the states are Motion::step_state(t, h)'s (step velocities; h is checked by check_step).
class Sampler {
public:
    explicit Sampler(const Motion& motion) : motion_(&motion) {}
    Sampler(const Motion& motion, std::optional<double> step);
    /// The state at t, sign-continuous with the previous sample.
    State next(double t);
    /// out[k] = the state next(times[k]) would give, for each k in turn, through the batch call
    /// (Motion::sample, or Motion::sample_steps with a step). Throws std::invalid_argument
    /// unless the sizes are equal.
    void sample(std::span<const double> times, std::span<State> out);
    /// All of `times`, to sink: the states next() would give, computed a block at a time, each
    /// block's end told to `progress` (times done of all) when given.
    void run(const SampleTimes& times, SampleSink& sink, Progress* progress = nullptr);

private:
    void continue_sign(State& state);  // the sign of q closest to the previous sample's

    const Motion* motion_;
    std::optional<double> step_;  // step velocities over this step, else the exact ones
    SampleHint hint_;
    Quat previous_;
    bool first_ = true;
};

}  // namespace scriptmotion
