#pragma once
// A piecewise polynomial curve in Dim dimensions: the form every spline of a spec is turned
// into once, at build time. Piece j covers the spline parameter [begin_j, end_j] and is a
// polynomial of degree <= kMaxDegree in its local variable x = (u - begin_j) / (end_j - begin_j)
// in [0, 1]. Derivatives are taken with respect to x: the arc-length and time
// reparameterisations only use ratios of them, which do not depend on the scale of x.
//
// The evaluation is defined inside the library (src/lib/curve/piecewise_eval.hpp, compiled
// with -ffp-contract=off) and instantiated there for Dim 2 and 3, every degree and order: a
// program that includes this header calls the library's code, whatever its own flags, and
// gets the library's bits (a definition here would let a consumer's copy, compiled with
// contraction, replace the library's own at link time).

#include <array>
#include <cstddef>
#include <vector>

namespace scriptmotion {

/// The highest polynomial degree a piece may have.
inline constexpr int kMaxDegree = 5;

/// A point of a curve and its first three derivatives with respect to the local variable x.
template <int Dim>
struct Jet {
    std::array<double, static_cast<std::size_t>(Dim)> value{}, d1{}, d2{}, d3{};
};

/// One polynomial piece: value(x) = sum_k coefficients[k] x^k, x in [0, 1].
template <int Dim>
struct PolynomialPiece {
    int degree = 3;    ///< highest power used
    double begin = 0;  ///< spline parameter at x = 0
    double end = 1;    ///< spline parameter at x = 1
    std::array<std::array<double, static_cast<std::size_t>(Dim)>, kMaxDegree + std::size_t{1}> coefficients{};
    std::array<double, static_cast<std::size_t>(Dim)> end_value{};  ///< the value at x = 1 exactly, when has_end_value
    bool has_end_value = false;

    /// Value and derivatives up to Order (<= 3; the higher ones are left 0) at x by Horner's
    /// rule (exact for any x, also outside [0, 1]).
    template <int Order = 3>
    Jet<Dim> jet(double x) const;
    /// jet() for a known degree D (1 <= D <= kMaxDegree).
    template <int D, int Order = 3>
    Jet<Dim> jet_of_degree(double x) const;
    /// jet_of_degree() without the exact end value: the sums alone, in a loop without branches
    /// (a loop over samples vectorises; it then sets end_value where x == 1 itself).
    template <int D, int Order = 3>
    Jet<Dim> sums_of_degree(double x) const;
    /// The spline parameter at local x.
    double parameter(double x) const { return begin + (end - begin) * x; }
};

/// A curve made of polynomial pieces joined end to end, in order of increasing parameter.
template <int Dim>
struct PiecewisePolynomial {
    int degree = 3;
    std::vector<PolynomialPiece<Dim>> pieces;

    double begin() const { return pieces.front().begin; }
    double end() const { return pieces.back().end; }
};

}  // namespace scriptmotion
