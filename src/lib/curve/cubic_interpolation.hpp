#pragma once
// C2 cubic interpolation of one coordinate y(x) through (x_i, y_i), with natural, clamped or
// periodic end conditions: exactly what scipy.interpolate.CubicSpline gives with
// bc_type='natural', ((1, v0), (1, v1)) or 'periodic'. The slopes m_i = y'(x_i) solve the
// tridiagonal system of C2 continuity at the interior breakpoints (the slope form that scipy
// also solves):
//   dx_i m_{i-1} + 2 (dx_{i-1} + dx_i) m_i + dx_{i-1} m_{i+1} = 3 (dx_i d_{i-1} + dx_{i-1} d_i),
// dx_i = x_{i+1} - x_i and d_i = (y_{i+1} - y_i) / dx_i; each piece is then the cubic Hermite
// segment through its two ends and slopes. The system is strictly diagonally dominant, so it
// is solved without pivoting (Thomas algorithm; Sherman-Morrison for the periodic corners).

#include <scriptmotion/curve/piecewise.hpp>

#include <array>
#include <vector>

namespace scriptmotion {

/// One end condition of a cubic interpolant.
struct CubicEnd {
    bool clamped = false;  ///< false: natural (y'' = 0); true: y' = slope
    double slope = 0;      ///< dy/dx at that end when clamped
};

/// End conditions: periodic, or one condition at each end.
struct CubicEnds {
    bool periodic = false;  ///< y, y', y'' equal at both ends (requires y.front() == y.back())
    CubicEnd start, end;
};

/// The slopes y'(x_i) of the C2 cubic through (x_i, y_i). Preconditions: x strictly
/// increasing, x.size() == y.size() >= 2; for periodic ends y.front() == y.back().
std::vector<double> cubic_slopes(const std::vector<double>& x, const std::vector<double>& y, const CubicEnds& ends);

/// The power-basis coefficients, in the local variable w = (x - x0) / h in [0, 1], of the
/// cubic with values y0, y1 and slopes (d/dx) m0, m1 at its ends (cubic Hermite).
std::array<double, 4> hermite_coefficients(double h, double y0, double y1, double m0, double m1);

/// The C2 cubic through the points y_i in Dim dimensions at breakpoints x_i, each coordinate
/// interpolated on its own (scipy's CubicSpline on an (n, Dim) array). Piece i covers
/// [x_i, x_{i+1}] and ends exactly at y_{i+1}. `ends` holds one condition per coordinate.
template <int Dim>
PiecewisePolynomial<Dim> cubic_through(const std::vector<double>& x, const std::vector<std::array<double, Dim>>& y,
                                       const std::array<CubicEnds, Dim>& ends) {
    PiecewisePolynomial<Dim> curve;
    curve.degree = 3;
    curve.pieces.resize(x.size() - 1);
    std::vector<double> coordinate(x.size());
    for (int d = 0; d < Dim; ++d) {
        for (std::size_t i = 0; i < x.size(); ++i) coordinate[i] = y[i][d];
        const std::vector<double> m = cubic_slopes(x, coordinate, ends[d]);
        for (std::size_t i = 0; i + 1 < x.size(); ++i) {
            auto& piece = curve.pieces[i];
            const auto c = hermite_coefficients(x[i + 1] - x[i], coordinate[i], coordinate[i + 1], m[i], m[i + 1]);
            for (int k = 0; k < 4; ++k) piece.coefficients[k][d] = c[k];
            piece.end_value[d] = coordinate[i + 1];
        }
    }
    for (std::size_t i = 0; i + 1 < x.size(); ++i) {
        auto& piece = curve.pieces[i];
        piece.degree = 3;
        piece.begin = x[i];
        piece.end = x[i + 1];
        piece.has_end_value = true;
    }
    return curve;
}

}  // namespace scriptmotion
