#include "curve/cubic_interpolation.hpp"

#include <cstddef>

namespace scriptmotion {
namespace {

// Solves the tridiagonal system sub[i] x[i-1] + diag[i] x[i] + super[i] x[i+1] = rhs[i]
// (sub[0] and super[n-1] unused) by the Thomas algorithm: stable without pivoting for the
// diagonally dominant systems of spline interpolation.
std::vector<double> solve_tridiagonal(const std::vector<double>& sub, std::vector<double> diag,
                                      const std::vector<double>& super, std::vector<double> rhs) {
    const std::size_t n = diag.size();
    for (std::size_t i = 1; i < n; ++i) {
        const double f = sub[i] / diag[i - 1];
        diag[i] -= f * super[i - 1];
        rhs[i] -= f * rhs[i - 1];
    }
    std::vector<double> x(n);
    x[n - 1] = rhs[n - 1] / diag[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) x[i] = (rhs[i] - super[i] * x[i + 1]) / diag[i];
    return x;
}

// The cyclic system: as above plus the corners sub[0] x[n-1] (row 0) and super[n-1] x[0]
// (row n-1), by Sherman-Morrison on the tridiagonal part (Numerical Recipes, 2.7, "cyclic").
std::vector<double> solve_cyclic(const std::vector<double>& sub, const std::vector<double>& diag,
                                 const std::vector<double>& super, const std::vector<double>& rhs) {
    const std::size_t n = diag.size();
    if (n <= 2) {
        // The corners fall on entries the band already holds: a dense 1x1 or 2x2 system.
        double a[2][2] = {};
        for (std::size_t i = 0; i < n; ++i) {
            a[i][(i + n - 1) % n] += sub[i];
            a[i][i] += diag[i];
            a[i][(i + 1) % n] += super[i];
        }
        if (n == 1) return {rhs[0] / a[0][0]};
        const double det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        return {(rhs[0] * a[1][1] - a[0][1] * rhs[1]) / det, (a[0][0] * rhs[1] - a[1][0] * rhs[0]) / det};
    }
    const double beta = sub[0];         // row 0, column n-1
    const double alpha = super[n - 1];  // row n-1, column 0
    const double gamma = -diag[0];
    std::vector<double> modified = diag;
    modified[0] -= gamma;
    modified[n - 1] -= alpha * beta / gamma;
    const std::vector<double> x = solve_tridiagonal(sub, modified, super, rhs);
    std::vector<double> u(n, 0.0);
    u[0] = gamma;
    u[n - 1] = alpha;
    const std::vector<double> z = solve_tridiagonal(sub, modified, super, u);
    const double factor = (x[0] + beta * x[n - 1] / gamma) / (1 + z[0] + beta * z[n - 1] / gamma);
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = x[i] - factor * z[i];
    return out;
}

}  // namespace

std::vector<double> cubic_slopes(const std::vector<double>& x, const std::vector<double>& y, const CubicEnds& ends) {
    const std::size_t n = x.size();
    std::vector<double> dx(n - 1), d(n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        dx[i] = x[i + 1] - x[i];
        d[i] = (y[i + 1] - y[i]) / dx[i];
    }
    if (ends.periodic) {
        // Unknowns m_0 .. m_{n-2}; m_{n-1} = m_0, and interval n-2 precedes point 0.
        const std::size_t m = n - 1;
        std::vector<double> sub(m), diag(m), super(m), rhs(m);
        for (std::size_t i = 0; i < m; ++i) {
            const std::size_t previous = (i + m - 1) % m;
            sub[i] = dx[i];
            diag[i] = 2 * (dx[previous] + dx[i]);
            super[i] = dx[previous];
            rhs[i] = 3 * (dx[i] * d[previous] + dx[previous] * d[i]);
        }
        std::vector<double> slopes = solve_cyclic(sub, diag, super, rhs);
        slopes.push_back(slopes.front());
        return slopes;
    }
    std::vector<double> sub(n, 0.0), diag(n), super(n, 0.0), rhs(n);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        sub[i] = dx[i];
        diag[i] = 2 * (dx[i - 1] + dx[i]);
        super[i] = dx[i - 1];
        rhs[i] = 3 * (dx[i] * d[i - 1] + dx[i - 1] * d[i]);
    }
    // Natural: y''(x_0) = 0 reads 2 m_0 + m_1 = 3 d_0, and y''(x_{n-1}) = 0 reads
    // m_{n-2} + 2 m_{n-1} = 3 d_{n-2}; clamped: m = the given slope.
    if (ends.start.clamped) {
        diag[0] = 1;
        rhs[0] = ends.start.slope;
    } else {
        diag[0] = 2;
        super[0] = 1;
        rhs[0] = 3 * d[0];
    }
    if (ends.end.clamped) {
        diag[n - 1] = 1;
        rhs[n - 1] = ends.end.slope;
    } else {
        sub[n - 1] = 1;
        diag[n - 1] = 2;
        rhs[n - 1] = 3 * d[n - 2];
    }
    return solve_tridiagonal(sub, diag, super, rhs);
}

std::array<double, 4> hermite_coefficients(double h, double y0, double y1, double m0, double m1) {
    const double rise = y1 - y0;
    return {y0, m0 * h, 3 * rise - (2 * m0 + m1) * h, (m0 + m1) * h - 2 * rise};
}

}  // namespace scriptmotion
