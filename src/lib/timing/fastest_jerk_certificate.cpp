#include "timing/fastest_jerk_certificate.hpp"

#include <cstddef>

namespace scriptmotion {
namespace {

// Truncated Taylor series c_0 + c_1 e + ... + c_4 e^4 with interval coefficients: evaluated
// with the expansion point a box, each c_k encloses f^(k)(p) / k! for every p in the box, so the
// series of a composition computed term by term encloses the composition's derivatives.
constexpr int kOrder = 4;
using Series = std::array<Interval, kOrder + 1>;

Series product(const Series& a, const Series& b) {
    Series r{};
    for (int k = 0; k <= kOrder; ++k) {
        Interval sum = Interval::point(0);
        for (int i = 0; i <= k; ++i) sum = sum + a[static_cast<std::size_t>(i)] * b[static_cast<std::size_t>(k - i)];
        r[static_cast<std::size_t>(k)] = sum;
    }
    return r;
}

Series sum(const Series& a, const Series& b) {
    Series r{};
    for (std::size_t k = 0; k <= kOrder; ++k) r[k] = a[k] + b[k];
    return r;
}

// The Taylor coefficients at X of component i of a polynomial piece: sum_m binom(m, k) c_m X^(m-k).
template <int Dim>
Series taylor(const PolynomialPiece<Dim>& p, int i, Interval X) {
    Series r{};
    for (int k = 0; k <= p.degree && k <= kOrder; ++k) {
        Interval h = Interval::point(0);
        for (int m = p.degree; m >= k; --m) {
            double binomial = 1;  // small integers: exact
            for (int q = 0; q < k; ++q) binomial = binomial * (m - q) / (q + 1);
            h = h * X + Interval::point(binomial) * Interval::point(p.coefficients[static_cast<std::size_t>(m)][static_cast<std::size_t>(i)]);
        }
        r[static_cast<std::size_t>(k)] = h;
    }
    return r;
}

// f(p + e(d)) for the series f at p and e(d) without a constant term (Horner).
Series compose(const Series& f, const Series& e) {
    Series r{};
    r[0] = f[kOrder];
    for (int k = kOrder - 1; k >= 0; --k) {
        r = product(r, e);
        r[0] = r[0] + f[static_cast<std::size_t>(k)];
    }
    return r;
}

// The inverse of d = f(e) - f_0 (f_1 not containing 0): e(d) with f(e(d)) - f_0 = d, order by
// order by e <- (d - sum_{k>=2} f_k e^k) / f_1, each round fixing one more coefficient.
Series inverse(const Series& f) {
    const Interval r1 = Interval::point(1) / f[1];
    Series e{};
    e[1] = r1;
    Series high = f;
    high[0] = high[1] = Interval::point(0);
    for (int round = 1; round < kOrder; ++round) {
        const Series h = compose(high, e);
        Series next{};
        next[1] = r1;
        for (std::size_t k = 2; k <= kOrder; ++k) next[k] = -(h[k] * r1);
        e = next;
    }
    return e;
}

// sqrt of a series whose constant term is positive.
Series root(const Series& a) {
    Series r{};
    r[0] = sqrt(a[0]);
    const Interval twice = Interval::point(2) * r[0];
    for (int k = 1; k <= kOrder; ++k) {
        Interval s = a[static_cast<std::size_t>(k)];
        for (int i = 1; i < k; ++i) s = s - r[static_cast<std::size_t>(i)] * r[static_cast<std::size_t>(k - i)];
        r[static_cast<std::size_t>(k)] = s / twice;
    }
    return r;
}

}  // namespace

std::array<IntervalVec, 4> motion_derivatives(const PolynomialPiece<2>& timing, Interval x, const PolynomialPiece<3>& path,
                                              Interval u, const std::optional<std::array<double, 3>>& line) {
    // s as a series in the time offset: t(X + e) - t(X) = tau inverted, then s(X + e(tau)).
    Series ds = compose(taylor(timing, 1, x), inverse(taylor(timing, 0, x)));
    ds[0] = Interval::point(0);
    std::array<Series, 3> r{};
    if (line) {
        for (std::size_t i = 0; i < 3; ++i) {
            for (std::size_t k = 0; k <= kOrder; ++k) r[i][k] = Interval::point((*line)[i]) * ds[k];
        }
    } else {
        // The arc length from U: S(U + m) - S(U) = integral of |C'| = sum sigma_k m^(k+1) / (k+1),
        // inverted to m(ds), composed with ds(tau): the path's parameter offset over time.
        std::array<Series, 3> c{}, c1{};
        for (int i = 0; i < 3; ++i) {
            c[static_cast<std::size_t>(i)] = taylor(path, i, u);
            for (std::size_t k = 0; k < kOrder; ++k) {
                c1[static_cast<std::size_t>(i)][k] = Interval::point(static_cast<double>(k + 1)) * c[static_cast<std::size_t>(i)][k + 1];
            }
        }
        const Series sigma = root(sum(sum(product(c1[0], c1[0]), product(c1[1], c1[1])), product(c1[2], c1[2])));
        Series arc{};
        for (std::size_t k = 0; k < kOrder; ++k) arc[k + 1] = sigma[k] / Interval::point(static_cast<double>(k + 1));
        const Series m = compose(inverse(arc), ds);
        for (std::size_t i = 0; i < 3; ++i) r[i] = compose(c[i], m);
    }
    std::array<IntervalVec, 4> out{};
    const double factorial[] = {1, 2, 6, 24};
    for (std::size_t k = 0; k < 4; ++k) {
        for (std::size_t i = 0; i < 3; ++i) out[k][i] = Interval::point(factorial[k]) * r[i][k + 1];
    }
    return out;
}

Interval jerk_squared_rate(const PolynomialPiece<2>& timing, Interval x, const PolynomialPiece<3>& path, Interval u,
                           const std::optional<std::array<double, 3>>& line) {
    const auto d = motion_derivatives(timing, x, path, u, line);
    return Interval::point(2) * dot(d[2], d[3]);
}

}  // namespace scriptmotion
