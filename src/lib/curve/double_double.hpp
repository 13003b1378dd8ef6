#pragma once
// A number as the unevaluated sum hi + lo of two doubles (about 106 bits), from the error-free
// transformations of Knuth (two-sum) and Dekker (split, two-product). Plain double arithmetic
// only, so results are the same on every IEEE machine (the build uses -ffp-contract=off, which
// Dekker's product needs). Used at build time, where the fits of the inverse arc length need
// roots to better than double precision.

#include <cmath>

namespace scriptmotion {

struct DoubleDouble {
    double hi = 0, lo = 0;

    constexpr DoubleDouble() = default;
    constexpr DoubleDouble(double v) : hi(v) {}  // NOLINT: a double converts exactly
    constexpr DoubleDouble(double h, double l) : hi(h), lo(l) {}
    explicit constexpr operator double() const { return hi + lo; }

    static constexpr DoubleDouble two_sum(double a, double b) {
        const double s = a + b, bb = s - a;
        return {s, (a - (s - bb)) + (b - bb)};
    }
    static constexpr DoubleDouble quick_two_sum(double a, double b) {  // |a| >= |b|
        const double s = a + b;
        return {s, b - (s - a)};
    }
    static constexpr DoubleDouble two_product(double a, double b) {
        constexpr double kSplitter = 134217729.0;  // 2^27 + 1
        const double p = a * b;
        const double ca = kSplitter * a, ah = ca - (ca - a), al = a - ah;
        const double cb = kSplitter * b, bh = cb - (cb - b), bl = b - bh;
        return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
    }

    friend constexpr DoubleDouble operator+(const DoubleDouble& a, const DoubleDouble& b) {
        DoubleDouble s = two_sum(a.hi, b.hi);
        const DoubleDouble t = two_sum(a.lo, b.lo);
        s = quick_two_sum(s.hi, s.lo + t.hi);
        return quick_two_sum(s.hi, s.lo + t.lo);
    }
    friend constexpr DoubleDouble operator-(const DoubleDouble& a) { return {-a.hi, -a.lo}; }
    friend constexpr DoubleDouble operator-(const DoubleDouble& a, const DoubleDouble& b) { return a + -b; }
    friend constexpr DoubleDouble operator*(const DoubleDouble& a, const DoubleDouble& b) {
        const DoubleDouble p = two_product(a.hi, b.hi);
        return quick_two_sum(p.hi, p.lo + (a.hi * b.lo + a.lo * b.hi));
    }
    friend constexpr DoubleDouble operator*(const DoubleDouble& a, double b) {
        const DoubleDouble p = two_product(a.hi, b);
        return quick_two_sum(p.hi, p.lo + a.lo * b);
    }
    // Division by a double, to double-double accuracy: a correction from the remainder.
    friend constexpr DoubleDouble operator/(const DoubleDouble& a, double b) {
        const double q1 = a.hi / b;
        const DoubleDouble r = a - two_product(q1, b);
        return quick_two_sum(q1, r.hi / b);
    }
    friend constexpr bool operator<(const DoubleDouble& a, const DoubleDouble& b) {
        return a.hi < b.hi || (a.hi == b.hi && a.lo < b.lo);
    }
    friend constexpr bool operator>(const DoubleDouble& a, const DoubleDouble& b) { return b < a; }
    friend constexpr bool operator==(const DoubleDouble& a, const DoubleDouble& b) { return a.hi == b.hi && a.lo == b.lo; }
    friend DoubleDouble abs(const DoubleDouble& a) { return a.hi < 0 ? -a : a; }
};

}  // namespace scriptmotion
