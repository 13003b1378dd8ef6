#include <scriptmotion/timing/timing.hpp>

#include "curve/piecewise_eval.hpp"

#include <algorithm>
#include <cmath>

namespace scriptmotion {

Timing::Timing(PiecewisePolynomial<2> curve, int repeat, bool returns) : curve_(std::move(curve)), repeat_(repeat) {
    // Drop leading zero coefficients (a constant speed is a cubic with two): the same values
    // with fewer steps of Horner's rule.
    for (auto& piece : curve_.pieces) {
        while (piece.degree > 1 && piece.coefficients[piece.degree] == std::array<double, 2>{}) --piece.degree;
    }
    piece_begin_.reserve(curve_.pieces.size());
    spans_.reserve(curve_.pieces.size());
    for (const auto& piece : curve_.pieces) piece_begin_.push_back(piece.jet(0).value[0]);
    const auto first = curve_.pieces.front().jet(0).value;
    const auto last = curve_.pieces.back().jet(1).value;
    begin_ = first[0];
    cycle_duration_ = last[0] - first[0];
    cycle_advance_ = returns ? 0 : last[1] - first[1];
    end_ = repeat_ == 1 ? last[0] : begin_ + cycle_duration_ * repeat_;  // one cycle ends exactly at its last key
    cycle_end_ = last[0];
    for (std::size_t k = 0; k < curve_.pieces.size(); ++k) {
        const auto& piece = curve_.pieces[k];
        Span span{piece_begin_[k], k + 1 < piece_begin_.size() ? piece_begin_[k + 1] : cycle_end_, true};
        for (int c = 2; c <= piece.degree; ++c) span.linear = span.linear && piece.coefficients[c][0] == 0;
        spans_.push_back(span);
    }
}

std::size_t Timing::find_piece(double t, const TimingHint& hint, bool left) const {
    const std::size_t n = piece_begin_.size();
    if (hint.piece < n) {
        const double lo = piece_begin_[hint.piece];
        const double hi = hint.piece + 1 < n ? piece_begin_[hint.piece + 1] : t + 1;
        if (left ? (lo < t && t <= hi) : (lo <= t && t < hi)) return hint.piece;
    }
    auto it = left ? std::lower_bound(piece_begin_.begin(), piece_begin_.end(), t)
                   : std::upper_bound(piece_begin_.begin(), piece_begin_.end(), t);
    const auto k = static_cast<std::size_t>(it - piece_begin_.begin());
    return k == 0 ? 0 : std::min(k - 1, n - 1);
}

// at(), inlined into both at() and at_each(): the same operations, so the same bits.
[[gnu::always_inline]] inline TimingJet Timing::evaluate(double t, TimingHint& hint, bool left) const {
    t = std::clamp(t, begin_, end_);
    // Which cycle: the one starting at t, unless `left` or at the very end.
    double cycle = 0;
    if (repeat_ > 1) {
        const double last = static_cast<double>(repeat_ - 1);
        if (t >= end_) {
            cycle = last;  // the end of the last cycle is the end of the curve, exactly
            t = cycle_end_;
        } else {
            const double position = (t - begin_) / cycle_duration_;
            cycle = std::clamp(left ? std::ceil(position) - 1 : std::floor(position), 0.0, last);
            // The time within the cycle, t - k D, rounded once (fma: the product k D is not
            // rounded), so that it is as exact as t itself; the rounded quotient above may
            // give the neighbouring cycle, which the exact remainder corrects.
            double local = std::fma(-cycle, cycle_duration_, t);
            const bool before = left ? local <= begin_ : local < begin_;
            const bool after = left ? local > cycle_end_ : local >= cycle_end_;
            if ((before && cycle > 0) || (after && cycle < last)) {
                cycle += before ? -1 : 1;
                local = std::fma(-cycle, cycle_duration_, t);
            }
            t = local;
        }
    }
    const bool at_end = t >= cycle_end_;
    // Strictly inside the hint's piece (the common case in order) left and right agree.
    std::size_t k = hint.piece;
    if (!(k < spans_.size() && t > spans_[k].t0 && t < spans_[k].t1)) k = find_piece(t, hint, left || at_end);
    const auto& piece = curve_.pieces[k];
    const double t0 = spans_[k].t0, t1 = spans_[k].t1;

    // Newton on t(x) = t from the linear guess, which depends only on t (not on the hint), so
    // the same t gives the same bits whatever was sampled before; exact at once for a linear t(x).
    double x = std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
    double lo = 0, hi = 1;
    const bool linear = spans_[k].linear;  // t(x) = t0 + (t1 - t0) x: the guess is the answer
    for (int iteration = 0; iteration < 200 && !linear; ++iteration) {
        double value = 0, slope = 0;  // t(x) and t'(x) by Horner
        for (int c = piece.degree; c >= 0; --c) {
            slope = slope * x + value;
            value = value * x + piece.coefficients[c][0];
        }
        if (piece.has_end_value && x == 1) value = piece.end_value[0];
        const double residual = value - t;
        if (residual > 0) hi = x; else if (residual < 0) lo = x; else break;
        const double newton = x - residual / slope;
        if (newton == x) break;  // converged to rounding
        const bool inside = newton > lo && newton < hi;
        const double next = inside ? newton : (lo + hi) / 2;
        const double step = next - x;
        x = next;
        // Quadratic convergence: after a Newton step this small the error is below rounding.
        if ((inside && std::abs(step) < 1e-10) || hi - lo < 4e-16) break;
    }
    // (the two common degrees inline: a constant speed is linear, keyed timings are cubic)
    const Jet<2> j = piece.degree == 1 ? piece.jet_of_degree<1>(x) : piece.degree == 3 ? piece.jet_of_degree<3>(x) : piece.jet(x);
    hint.piece = k;
    hint.x = x;

    return rates(j, cycle);
}

// S and its rates at time t from the jet of the piece's (t, s) at the x of t.
[[gnu::always_inline]] inline TimingJet Timing::rates(const Jet<2>& j, double cycle) const {
    const double t1d = j.d1[0], t2d = j.d2[0], t3d = j.d3[0];
    const double s1d = j.d1[1], s2d = j.d2[1], s3d = j.d3[1];
    const double cross = s2d * t1d - s1d * t2d;
    // One division: the chain of a sample's dependent divisions is its longest latency.
    const double r = 1 / t1d, r2 = r * r, r3 = r2 * r, r4 = r2 * r2;
    TimingJet out;
    out.distance = j.value[1] + cycle * cycle_advance_;
    out.cycle = cycle;
    out.cycle_distance = j.value[1];
    out.speed = s1d * r;
    out.acceleration = cross * r3;
    out.jerk = (s3d * t1d - s1d * t3d) * r4 - 3 * t2d * cross * (r4 * r);
    return out;
}

// evaluate() for n times strictly inside piece k, whose t(x) is linear, of a timing of one
// cycle: there it is x = (t - t0) / (t1 - t0) and the jet, in a loop that vectorises; the
// exact end value of the piece is then set where x rounds to 1.
template <int D>
void Timing::linear_run(std::size_t k, const double* t, std::size_t n, TimingJet* out) const {
    const auto& piece = curve_.pieces[k];
    const double t0 = spans_[k].t0, t1 = spans_[k].t1;
    for (std::size_t i = 0; i < n; ++i) {
        out[i] = rates(piece.template sums_of_degree<D>(std::clamp((t[i] - t0) / (t1 - t0), 0.0, 1.0)), 0);
    }
    if (!piece.has_end_value) return;
    for (std::size_t i = 0; i < n; ++i) {
        const double x = std::clamp((t[i] - t0) / (t1 - t0), 0.0, 1.0);
        if (x == 1) out[i] = rates(piece.template jet_of_degree<D>(x), 0);
    }
}

TimingJet Timing::at(double t, TimingHint& hint, bool left) const { return evaluate(t, hint, left); }

void Timing::at_each(std::span<const double> times, std::span<TimingJet> out, TimingHint& hint) const {
    for (std::size_t i = 0; i < times.size();) {
        // The run of times strictly inside the hint's piece, where left and right agree.
        const std::size_t k = hint.piece;
        std::size_t end = i;
        if (repeat_ == 1 && k < spans_.size() && spans_[k].linear) {
            while (end < times.size() && times[end] > spans_[k].t0 && times[end] < spans_[k].t1) ++end;
        }
        if (end == i) {
            out[i] = evaluate(times[i], hint, times[i] >= end_);
            ++i;
            continue;
        }
        switch (curve_.pieces[k].degree) {  // jet()'s choice of its unrolled loop
            case 2: linear_run<2>(k, &times[i], end - i, &out[i]); break;
            case 3: linear_run<3>(k, &times[i], end - i, &out[i]); break;
            case 4: linear_run<4>(k, &times[i], end - i, &out[i]); break;
            case 5: linear_run<5>(k, &times[i], end - i, &out[i]); break;
            default: linear_run<1>(k, &times[i], end - i, &out[i]); break;
        }
        hint.x = std::clamp((times[end - 1] - spans_[k].t0) / (spans_[k].t1 - spans_[k].t0), 0.0, 1.0);
        i = end;
    }
}

}  // namespace scriptmotion
