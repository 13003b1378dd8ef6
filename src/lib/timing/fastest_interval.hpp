#pragma once
// Interval arithmetic for the certificate of timing.fastest (scriptmotion-spec(5) TIMING,
// "Certificate"): every operation rounds to nearest and then widens both ends by more than the
// rounding error (2^-51 of the magnitude, at least one ulp, plus the smallest subnormal), so
// an interval computed from enclosures encloses the exact real result.

#include <algorithm>
#include <array>
#include <cmath>

namespace scriptmotion {

/// A closed interval [lo, hi] of reals.
struct Interval {
    double lo = 0, hi = 0;

    /// The point interval [x, x].
    static Interval point(double x) { return {x, x}; }
    /// [min(a, b), max(a, b)].
    static Interval hull(double a, double b) { return {std::min(a, b), std::max(a, b)}; }
    /// Both ends moved outwards past the rounding of the operation that produced them.
    static Interval widened(double lo, double hi) {
        constexpr double kUlp = 0x1p-51, kTiny = 0x1p-1074;
        return {lo - (std::abs(lo) * kUlp + kTiny), hi + (std::abs(hi) * kUlp + kTiny)};
    }
    /// The largest |x| over the interval.
    double magnitude() const { return std::max(std::abs(lo), std::abs(hi)); }
    bool contains_zero() const { return lo <= 0 && hi >= 0; }
};

inline Interval operator+(Interval a, Interval b) { return Interval::widened(a.lo + b.lo, a.hi + b.hi); }
inline Interval operator-(Interval a, Interval b) { return Interval::widened(a.lo - b.hi, a.hi - b.lo); }
inline Interval operator-(Interval a) { return {-a.hi, -a.lo}; }
inline Interval operator*(Interval a, Interval b) {
    const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    return Interval::widened(std::min({p[0], p[1], p[2], p[3]}), std::max({p[0], p[1], p[2], p[3]}));
}
inline Interval operator*(double c, Interval a) { return Interval::point(c) * a; }
/// a / b for b not containing zero (else the whole line: a NaN-free [-inf, inf]).
inline Interval operator/(Interval a, Interval b) {
    if (b.contains_zero()) return {-INFINITY, INFINITY};
    const double q[4] = {a.lo / b.lo, a.lo / b.hi, a.hi / b.lo, a.hi / b.hi};
    return Interval::widened(std::min({q[0], q[1], q[2], q[3]}), std::max({q[0], q[1], q[2], q[3]}));
}
/// a^2 (tighter than a * a where a contains zero).
inline Interval square(Interval a) {
    const double l = a.lo * a.lo, h = a.hi * a.hi;
    if (a.contains_zero()) return {0, Interval::widened(0, std::max(l, h)).hi};
    return Interval::widened(std::min(l, h), std::max(l, h));
}
/// sqrt over the non-negative part of a.
inline Interval sqrt(Interval a) {
    const Interval w = Interval::widened(std::sqrt(std::max(0.0, a.lo)), std::sqrt(std::max(0.0, a.hi)));
    return {std::max(0.0, w.lo), w.hi};
}

/// Three intervals: a vector over a box.
using IntervalVec = std::array<Interval, 3>;

inline Interval dot(const IntervalVec& a, const IntervalVec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
/// |a|^2 with each component squared as an interval.
inline Interval norm2(const IntervalVec& a) { return square(a[0]) + square(a[1]) + square(a[2]); }

}  // namespace scriptmotion
