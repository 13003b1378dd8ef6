#pragma once
// The scripted motion function Y(t) = {r, v, a, q, omega, alpha} of one body.
//
// build_motion() (build_motion.hpp) checks every rule of the spec (scriptmotion-spec(5)) and
// precomputes all that sampling needs; the result is immutable. Motion::at() never fails: a
// time outside [start_time(), end_time()] is clamped. After prepare(), which builds the inverse
// arc length's fits on every core (else each is built on first use, thread-safely, the same
// bits in any order), at() never allocates: a simulator calls it at start-up. Where a quantity
// jumps (the acceleration at a knot of a degree-2 path, say) at() returns the limit from the
// right, except at end_time() where it returns the limit from the left. at() returns q with
// either sign; Sampler (sampling.hpp) makes the sign continuous.
//
// r = C(U(S(t))) (the article's eq. 1.4.10), v = T S', a = T S'' + K S'^2, T the unit tangent,
// K = dT/ds the curvature vector. The rotation (rotation.hpp; w, x, y, z, world frame,
// q' = omega q / 2) is fixed, through key orientations, or follow_path, whose alpha needs C'''
// of the path: with a cubic path it is continuous between the path's knots and may jump at them.

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/math.hpp>
#include <scriptmotion/base/time_range.hpp>
#include <scriptmotion/base/units.hpp>
#include <scriptmotion/curve/arclength.hpp>
#include <scriptmotion/rotation/rotation.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/timing/timing.hpp>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace scriptmotion {

/// The state of the body at one time. Vectors are in the world frame of the spec.
struct State {
    double time = 0;              ///< t [T]
    Vec3 position;                ///< r(t) [L]
    Vec3 velocity;                ///< v(t) = dr/dt [L/T]
    Vec3 acceleration;            ///< a(t) = dv/dt [L/T^2]
    Quat orientation;             ///< q(t), body to world, w x y z, unit
    Vec3 angular_velocity;        ///< omega(t), world frame, q' = omega q / 2 [rad/T]
    Vec3 angular_acceleration;    ///< alpha(t) = d omega/dt, world frame [rad/T^2]
    double distance = 0;          ///< s = S(t), distance along the path [L]
    double path_parameter = 0;    ///< u = U(s), the path spline's own parameter

    /// |v(t)| [L/T], computed in the library (as eval's speed column, whatever the caller's flags).
    double speed() const;
};

/// The angular velocity and acceleration of a state in the body frame.
struct BodyFrameRates {
    Vec3 angular_velocity;      ///< q* omega q [rad/T]
    Vec3 angular_acceleration;  ///< q* alpha q [rad/T^2]
};
/// omega and alpha of `state` in its body frame (eval --body-frame), computed in the library.
BodyFrameRates body_frame_rates(const State& state);

/// What a sequential sampler carries from one sample to the next (warm starts).
struct SampleHint {
    TimingHint timing;
    ArcLengthHint arc_length;
};

/// Bounds over the whole motion, each at least the largest value it bounds.
struct MotionBounds {
    double acceleration = 0;          ///< |a(t)|: S'' with the centripetal |K| S'^2 [L/T^2]
    double speed = 0;                 ///< |v(t)| = |S'| [L/T]
    double reach = 0;                 ///< |r(t)|: the path's largest |C| [L]
    double angular_velocity = 0;      ///< |omega(t)| of follow_path (0 for other forms: see rotation_rate_bounds) [rad/T]
    double angular_acceleration = 0;  ///< |alpha(t)| of follow_path (0 for other forms: see rotation_rate_bounds) [rad/T^2]
};

/// An immutable, ready-to-sample motion.
class Motion {
public:
    /// Y(t); t is clamped into [start_time(), end_time()].
    State at(double t) const;
    /// Y(t), warm-started from the previous call with the same hint (much faster in order).
    State at(double t, SampleHint& hint) const;
    /// out[k] = at(times[k]) for every k, the same bits, a block of samples at a time (fastest
    /// when the times increase). Throws std::invalid_argument unless the sizes are equal.
    void sample(std::span<const double> times, std::span<State> out) const;
    /// The same, warm-started from `hint` and leaving it as at(t, hint) in turn would.
    void sample(std::span<const double> times, std::span<State> out, SampleHint& hint) const;

    /// The step [begin, end] of the step velocities at t with the step h: [t, min(t + h,
    /// end_time())], or [max(t - h, start_time()), t] when t is end_time(); t is clamped first.
    struct Step {
        double begin = 0, end = 0;  ///< [T]
    };
    Step step(double t, double h) const;
    /// at(t) with step velocities (scriptmotion(1) STEP VELOCITIES): over the step [a, b] =
    /// step(t, h), velocity = (r(b) - r(a)) / (b - a), the mean velocity, and angular_velocity =
    /// 2 log(q(b) q(a)*) / (b - a), the constant rate (world frame, the shorter way round: an
    /// angle <= pi) that turns q(a) into q(b). Everything else, a and alpha included, is at(t)'s,
    /// bit for bit. Throws ArgumentError (naming "step") unless check_step(h) passes.
    State step_state(double t, double h) const;
    State step_state(double t, double h, SampleHint& hint) const;
    /// out[k] = step_state(times[k], h) for every k, the same bits, through the batch call.
    void sample_steps(std::span<const double> times, double h, std::span<State> out) const;
    void sample_steps(std::span<const double> times, double h, std::span<State> out, SampleHint& hint) const;
    /// Throws ArgumentError naming "step" unless h is finite and at least time_spacing(), so that
    /// every step within the time range is longer than zero.
    void check_step(double h) const;
    /// The spacing of doubles at the larger of |start_time()| and |end_time()| [T].
    double time_spacing() const;

    double start_time() const { return timing_.begin(); }   ///< [T]
    double end_time() const { return timing_.end(); }       ///< [T]
    /// [start_time(), end_time()], which messages call "the motion's" (time_range.hpp).
    TimeWindow time_range() const { return {start_time(), end_time()}; }
    double path_length() const { return arc_length_.length(); }  ///< [L]
    /// Builds everything at() would otherwise build on first use, so that at() never allocates.
    void prepare() const { arc_length_.prepare(); }
    const std::string& name() const { return name_; }
    /// The spec's `units.length`: the unit of every length the motion gives [L].
    LengthUnit length_unit() const { return length_unit_; }
    /// Warnings found while building (near cusps, reversing timing, ...).
    const std::vector<Diagnostic>& warnings() const { return warnings_; }
    const ArcLength& arc_length() const { return arc_length_; }
    const Timing& timing() const { return timing_; }
    /// True when the path is a closed loop (s is taken modulo the length).
    bool closed_path() const { return closed_path_; }
    /// The motion of the timing's first cycle alone: the same path and rotation, the timing
    /// curve run once. Its time range is the first cycle's, and at its end at() gives the limit
    /// from the left, which the repeated motion shows only at its own end.
    Motion first_cycle() const;
    /// The rotation (rotation.hpp); rotation().get<QuaternionSpline>() is the rotation.through
    /// curve, whose knots are where the rotation's pieces join.
    const Rotation& rotation() const { return rotation_; }
    /// The times in (t0, t1) where the state is not smooth: the timing's knots mapped to time
    /// (each cycle), the times where the path's piece joins are crossed, and the rotation
    /// spline's knots. Sorted, each once, not rounded.
    std::vector<double> breakpoints(double t0, double t1) const;
    /// The same, or nullopt as soon as there are more than max_count (a repeat of 1e9 cycles is
    /// refused at once, from the count of one cycle).
    std::optional<std::vector<double>> breakpoints(double t0, double t1, std::size_t max_count) const;
    /// A bound on |a(t)| over the whole time range, from the path's and timing's polynomial
    /// pieces (scriptmotion-spec(5) NUMERIC RANGE) [L/T^2].
    double acceleration_bound() const { return bounds_.acceleration; }
    /// Bounds on |a|, |v|, |r| and, for follow_path, |omega| and |alpha| over the whole time
    /// range, from the polynomial pieces (scriptmotion-spec(5) NUMERIC RANGE).
    const MotionBounds& bounds() const { return bounds_; }
    /// The limits of `timing.fastest` the timing was solved for, or nullopt for another timing
    /// form (summary/timing_report.hpp measures them on the motion).
    const std::optional<FastestSpec>& fastest_limits() const { return fastest_limits_; }

private:
    friend Motion build_motion(const Spec& spec);
    struct Travel;  // the arc length that the timing reaches on the path

    Travel travel(const TimingJet& timing, bool at_end) const;
    template <class Form>
    void sample_form(const Form& form, std::span<const double> times, std::span<State> out, SampleHint& hint) const;

    std::string name_;
    LengthUnit length_unit_ = LengthUnit::m;
    ArcLength arc_length_;
    Timing timing_;
    Rotation rotation_;
    bool closed_path_ = false;  // s is taken modulo the path length
    MotionBounds bounds_;
    std::optional<FastestSpec> fastest_limits_;
    double cycle_advance_modulo_ = 0;  // closed path: the timing's cycle advance modulo the length, exact
    std::vector<Diagnostic> warnings_;
};

}  // namespace scriptmotion
