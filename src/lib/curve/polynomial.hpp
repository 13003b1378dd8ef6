#pragma once
// Dense polynomials of small degree for build-time checks: exact extrema of |C'|^2 and t'(v)
// on a piece, of any degree. Roots are isolated by recursion on the
// derivative (between consecutive critical points a polynomial is monotone) and then bisected
// to full precision, so none is missed, unlike sampling.

#include <array>
#include <functional>
#include <vector>

namespace scriptmotion {

/// sum_k c[k] x^k with degree < 16.
struct Polynomial {
    static constexpr int kCapacity = 16;
    int degree = -1;  ///< -1 for the zero polynomial
    std::array<double, kCapacity> c{};

    double operator()(double x) const;
    Polynomial derivative() const;
};

Polynomial operator*(const Polynomial& a, const Polynomial& b);
Polynomial operator+(const Polynomial& a, const Polynomial& b);

/// The real roots of p in [a, b], ascending. `evaluate`, if given, is used instead of p's
/// expanded coefficients to bisect (a more accurate form of the same function).
std::vector<double> real_roots(const Polynomial& p, double a, double b,
                               const std::function<double(double)>& evaluate = {});

}  // namespace scriptmotion
