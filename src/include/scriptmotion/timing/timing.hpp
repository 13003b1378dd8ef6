#pragma once
// The time reparameterisation S(t): how far along the path the body is at time t.
//
// Every timing form of a spec becomes a piecewise polynomial velocity curve
// V(v) -> (t(v), s(v)) (article eq. 1.4.23) with t'(v) > 0 on every piece (checked by
// build_motion). S(t) = s(v(t)), where v(t) solves t(v) = t by Newton's method kept inside
// the piece (bisection fallback), and the derivatives follow analytically:
// S' = s'/t' (1.4.37), S'' = (s''t' - s't'')/t'^3 (1.4.38),
// S''' = (s'''t' - s't''')/t'^4 - 3 t''(s''t' - s't'')/t'^5.
// A repeated timing runs its curve `repeat` times back to back, each cycle advancing s by
// the cycle's net distance.

#include <scriptmotion/curve/piecewise.hpp>

#include <cstddef>
#include <span>
#include <vector>

namespace scriptmotion {

/// S(t) and its first three time derivatives.
struct TimingJet {
    double distance = 0;      ///< s [L]
    double speed = 0;         ///< ds/dt [L/T]
    double acceleration = 0;  ///< d2s/dt2 [L/T^2]
    double jerk = 0;          ///< d3s/dt3 [L/T^3]
    double cycle = 0;         ///< which cycle of a repeated timing, 0 to repeat - 1
    double cycle_distance = 0;  ///< s within the cycle: distance = cycle_distance + cycle x cycle_advance() [L]
};

/// The state of the last time inversion, for warm starts when sampling in order.
struct TimingHint {
    std::size_t piece = static_cast<std::size_t>(-1);  ///< piece of the last answer, or -1
    double x = 0;  ///< local variable of the last answer
};

/// S(t) for one motion.
class Timing {
public:
    Timing() = default;
    /// curve: (t, s) pieces in time and path-length units, t strictly increasing on each piece.
    /// repeat >= 1 cycles; each adds the curve's s_end - s_start, or nothing when `returns`
    /// (an open path's repeat: the cycle comes back to its start, and the few ulps by which
    /// the curve misses it must not add up over 1e9 cycles).
    explicit Timing(PiecewisePolynomial<2> curve, int repeat = 1, bool returns = false);

    /// Time at the start of the motion [T].
    double begin() const { return begin_; }
    /// Time at the end of the motion (all cycles) [T].
    double end() const { return end_; }
    /// S(t) and derivatives. At a breakpoint the piece on the right is used, or with `left`
    /// the piece on the left. t is clamped into [begin(), end()].
    TimingJet at(double t, TimingHint& hint, bool left = false) const;
    /// out[k] = at(times[k], hint, times[k] >= end()) for each k (the limit from the left at the
    /// end, as Motion takes it), in one loop. Precondition: out.size() >= times.size().
    void at_each(std::span<const double> times, std::span<TimingJet> out, TimingHint& hint) const;
    /// The velocity curve of one cycle.
    const PiecewisePolynomial<2>& curve() const { return curve_; }
    int repeat() const { return repeat_; }
    /// Duration D of one cycle [T].
    double cycle_duration() const { return cycle_duration_; }
    /// s_end - s_start of one cycle, what each cycle adds to s [L].
    double cycle_advance() const { return cycle_advance_; }

private:
    TimingJet evaluate(double t, TimingHint& hint, bool left) const;
    TimingJet rates(const Jet<2>& jet, double cycle) const;
    template <int D>
    void linear_run(std::size_t piece, const double* t, std::size_t n, TimingJet* out) const;
    std::size_t find_piece(double t, const TimingHint& hint, bool left) const;

    PiecewisePolynomial<2> curve_;
    std::vector<double> piece_begin_;  // t at the start of each piece
    int repeat_ = 1;
    double begin_ = 0, end_ = 0;
    double cycle_duration_ = 0, cycle_advance_ = 0;
    double cycle_end_ = 0;  // t at the end of one cycle of the curve
    struct Span {
        double t0 = 0, t1 = 0;  // the piece's time range
        bool linear = false;    // t(x) of the piece is linear in x
    };
    std::vector<Span> spans_;
};

}  // namespace scriptmotion
