#include <scriptmotion/curve/bspline.hpp>

#include "curve/bspline_basis.hpp"

#include <algorithm>

namespace scriptmotion {
namespace {

constexpr int kMaxOrder = kMaxBasisOrder;

// The span index j with knots[j] <= u < knots[j+1], clamped into the domain (NURBS Book A2.1),
// so that an interior knot belongs to the span on its right and the domain end to the last span.
template <int Dim>
std::size_t find_span(const BSpline<Dim>& s, double u) {
    const std::size_t p = static_cast<std::size_t>(s.degree);
    const std::size_t last = s.points.size() - 1;
    if (u >= s.knots[last + 1]) {
        std::size_t j = last;
        while (j > p && s.knots[j] == s.knots[last + 1]) --j;  // skip empty end spans
        return j;
    }
    if (u <= s.knots[p]) {
        std::size_t j = p;
        while (j < last && s.knots[j + 1] == s.knots[p]) ++j;
        return j;
    }
    const auto it = std::upper_bound(s.knots.begin() + static_cast<std::ptrdiff_t>(p),
                                     s.knots.begin() + static_cast<std::ptrdiff_t>(last + 1), u);
    return static_cast<std::size_t>(it - s.knots.begin()) - 1;
}

// All derivatives 0..p at u on the given span.
template <int Dim>
std::array<std::array<double, Dim>, kMaxOrder> derivatives_on_span(const BSpline<Dim>& s, std::size_t span,
                                                                   double u) {
    double ders[kMaxOrder][kMaxOrder] = {};
    basis_derivatives(s.knots, s.degree, span, u, ders);
    std::array<std::array<double, Dim>, kMaxOrder> out{};
    for (int k = 0; k <= s.degree; ++k) {
        for (int r = 0; r <= s.degree; ++r) {
            const auto& point = s.points[span - static_cast<std::size_t>(s.degree) + static_cast<std::size_t>(r)];
            for (int i = 0; i < Dim; ++i) out[k][i] += ders[k][r] * point[i];
        }
    }
    return out;
}

}  // namespace

namespace {

// (Inlined with p a constant below, so that its loops unroll: the same operations in the same
// order, the same bits.)
[[gnu::always_inline]] inline void basis_derivatives_of(const std::vector<double>& knots, const int p, std::size_t span,
                                                        double u, double ders[kMaxOrder][kMaxOrder]) {
    double ndu[kMaxOrder][kMaxOrder] = {};
    double left[kMaxOrder] = {}, right[kMaxOrder] = {};
    ndu[0][0] = 1;
    for (int j = 1; j <= p; ++j) {
        left[j] = u - knots[span + 1 - j];
        right[j] = knots[span + j] - u;
        double saved = 0;
        for (int r = 0; r < j; ++r) {
            ndu[j][r] = right[r + 1] + left[j - r];
            const double tmp = ndu[r][j - 1] / ndu[j][r];
            ndu[r][j] = saved + right[r + 1] * tmp;
            saved = left[j - r] * tmp;
        }
        ndu[j][j] = saved;
    }
    for (int j = 0; j <= p; ++j) ders[0][j] = ndu[j][p];
    for (int r = 0; r <= p; ++r) {
        double a[2][kMaxOrder] = {};
        int s1 = 0, s2 = 1;
        a[0][0] = 1;
        for (int k = 1; k <= p; ++k) {
            double d = 0;
            const int rk = r - k, pk = p - k;
            if (r >= k) {
                a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
                d = a[s2][0] * ndu[rk][pk];
            }
            const int j1 = rk >= -1 ? 1 : -rk;
            const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
            for (int j = j1; j <= j2; ++j) {
                a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
                d += a[s2][j] * ndu[rk + j][pk];
            }
            if (r <= pk) {
                a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
                d += a[s2][k] * ndu[r][pk];
            }
            ders[k][r] = d;
            std::swap(s1, s2);
        }
    }
    double factor = p;
    for (int k = 1; k <= p; ++k) {
        for (int j = 0; j <= p; ++j) ders[k][j] *= factor;
        factor *= p - k;
    }
}

}  // namespace

void basis_derivatives(const std::vector<double>& knots, int p, std::size_t span, double u,
                       double ders[kMaxOrder][kMaxOrder]) {
    switch (p) {
        case 2: basis_derivatives_of(knots, 2, span, u, ders); break;
        case 3: basis_derivatives_of(knots, 3, span, u, ders); break;
        default: basis_derivatives_of(knots, p, span, u, ders); break;
    }
}

std::vector<double> clamped_uniform_knots(std::size_t count, int degree) {
    const std::size_t p = static_cast<std::size_t>(degree);
    const std::size_t interior = count - p - 1;  // count >= degree + 1 is checked by the caller
    std::vector<double> knots(p + 1, 0.0);
    for (std::size_t i = 1; i <= interior; ++i) {
        knots.push_back(static_cast<double>(i) / static_cast<double>(interior + 1));
    }
    knots.insert(knots.end(), p + 1, 1.0);
    return knots;
}

template <int Dim>
std::array<std::array<double, Dim>, 4> evaluate(const BSpline<Dim>& spline, double u) {
    const auto all = derivatives_on_span(spline, find_span(spline, u), u);
    return {all[0], all[1], all[2], all[3]};
}

template <int Dim>
PiecewisePolynomial<Dim> to_piecewise(const BSpline<Dim>& spline) {
    PiecewisePolynomial<Dim> out;
    out.degree = spline.degree;
    const std::size_t p = static_cast<std::size_t>(spline.degree);
    if (spline.points.size() > p) out.pieces.reserve(spline.points.size() - p);
    for (std::size_t span = p; span < spline.points.size(); ++span) {
        const double begin = spline.knots[span], end = spline.knots[span + 1];
        if (!(end > begin)) continue;
        // Taylor coefficients at the span start, in x = (u - begin) / h: c_k = D^k C h^k / k!.
        const auto d = derivatives_on_span(spline, span, begin);
        PolynomialPiece<Dim> piece;
        piece.degree = spline.degree;
        piece.begin = begin;
        piece.end = end;
        double scale = 1;
        for (int k = 0; k <= spline.degree; ++k) {
            for (int i = 0; i < Dim; ++i) piece.coefficients[k][i] = d[k][i] * scale;
            scale *= (end - begin) / (k + 1);
        }
        out.pieces.push_back(piece);
    }
    // Exact joins: each piece ends where the next starts, the last where the spline ends
    // (its last control point when clamped), not at the rounded sum of its coefficients.
    for (std::size_t k = 0; k < out.pieces.size(); ++k) {
        auto& piece = out.pieces[k];
        piece.end_value = k + 1 < out.pieces.size() ? out.pieces[k + 1].coefficients[0]
                                                    : evaluate(spline, piece.end)[0];
        piece.has_end_value = true;
    }
    return out;
}

template std::array<std::array<double, 2>, 4> evaluate<2>(const BSpline<2>&, double);
template std::array<std::array<double, 3>, 4> evaluate<3>(const BSpline<3>&, double);
template PiecewisePolynomial<2> to_piecewise<2>(const BSpline<2>&);
template PiecewisePolynomial<3> to_piecewise<3>(const BSpline<3>&);

}  // namespace scriptmotion
