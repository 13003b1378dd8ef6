#pragma once
// B-splines of any supported degree in Dim dimensions, and their conversion to piecewise
// polynomials. Evaluation follows Piegl & Tiller, The NURBS Book, A2.1 (FindSpan) and
// A2.3 (DersBasisFuns). The domain is [knots[degree], knots[count - degree - 1]].

#include <scriptmotion/curve/piecewise.hpp>

#include <array>
#include <cstddef>
#include <vector>

namespace scriptmotion {

/// A B-spline curve: degree, knot vector (count = points + degree + 1) and control points.
template <int Dim>
struct BSpline {
    int degree = 3;
    std::vector<double> knots;
    std::vector<std::array<double, Dim>> points;

    double domain_begin() const { return knots[degree]; }
    double domain_end() const { return knots[knots.size() - degree - 1]; }
};

/// Clamped knots on [0, 1] with uniform interior knots for `count` control points.
std::vector<double> clamped_uniform_knots(std::size_t count, int degree);

/// C(u) and its first three derivatives with respect to u, by de Boor's derivative algorithm.
/// At an interior knot the polynomial on the right is used; at the domain end, the one on the left.
template <int Dim>
std::array<std::array<double, Dim>, 4> evaluate(const BSpline<Dim>& spline, double u);

/// The same curve as polynomial pieces, one per non-empty knot span, in the span's local x.
/// Preconditions (checked by build_motion): valid degree and knot vector.
template <int Dim>
PiecewisePolynomial<Dim> to_piecewise(const BSpline<Dim>& spline);

}  // namespace scriptmotion
