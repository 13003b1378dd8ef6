#pragma once
// One coordinate of a polynomial piece for the build's checks of timings of thousands of
// pieces: Polynomial's arithmetic (curve/polynomial.hpp: Horner's rule, k c_k), the same
// roundings, on the piece's few coefficients, and real_roots() only where a root can be.

#include "curve/polynomial.hpp"

#include <scriptmotion/curve/piecewise.hpp>

#include <algorithm>
#include <array>
#include <cstddef>

namespace scriptmotion {

/// sum_k c[k] x^k with degree <= kMaxDegree, evaluated as Polynomial evaluates it.
struct PiecePolynomial {
    int degree = -1;  ///< -1 for the zero polynomial
    std::array<double, kMaxDegree + 1> c{};

    /// The value at x, by Horner's rule.
    double operator()(double x) const {
        double v = 0;
        for (int k = degree; k >= 0; --k) v = v * x + c[static_cast<std::size_t>(k)];
        return v;
    }
    /// d/dx, each k c_k as Polynomial::derivative() rounds it.
    PiecePolynomial derivative() const {
        PiecePolynomial d;
        d.degree = degree - 1;
        for (int k = 1; k <= degree; ++k) d.c[static_cast<std::size_t>(k - 1)] = k * c[static_cast<std::size_t>(k)];
        return d;
    }
};

/// Coordinate i of a piece, in its own variable x in [0, 1].
template <int Dim>
PiecePolynomial piece_coordinate(const PolynomialPiece<Dim>& piece, int i) {
    PiecePolynomial p;
    p.degree = piece.degree;
    for (int k = 0; k <= piece.degree; ++k) p.c[static_cast<std::size_t>(k)] = piece.coefficients[k][i];
    return p;
}

/// f(x) at each root x of p in [0, 1], ascending, the roots real_roots() finds; none at once
/// where p is a line whose ends share a sign (as real_roots() says).
template <class F>
void for_each_root(const PiecePolynomial& p, F f) {
    PiecePolynomial r = p;  // without leading zeros, as real_roots() takes it
    while (r.degree >= 0 && r.c[static_cast<std::size_t>(r.degree)] == 0) --r.degree;
    if (r.degree < 1) return;
    if (r.degree == 1) {
        const double a = r(0), b = r(1);
        if (a != 0 && b != 0 && (a < 0) == (b < 0)) return;
    }
    Polynomial q;
    q.degree = r.degree;
    std::copy(r.c.begin(), r.c.begin() + r.degree + 1, q.c.begin());
    for (double x : real_roots(q, 0, 1)) f(x);
}

}  // namespace scriptmotion
