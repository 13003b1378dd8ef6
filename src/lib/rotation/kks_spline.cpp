#include <scriptmotion/rotation/rotation.hpp>

#include "curve/bspline_basis.hpp"
#include "rotation/kks_basis.hpp"

#include <algorithm>
#include <utility>

namespace scriptmotion {

CumulativeBasis cumulative_basis(const std::vector<double>& knots, double t, bool left) {
    // The span r with knots[r] <= t < knots[r+1] (or knots[r] < t <= knots[r+1] with `left`),
    // among the spans 3..n of the domain [knots[3], knots[n+1]].
    const std::size_t n = knots.size() - 5;
    const auto first = knots.begin() + 4, last = knots.begin() + static_cast<std::ptrdiff_t>(n + 1);
    const auto it = left ? std::lower_bound(first, last, t) : std::upper_bound(first, last, t);
    std::size_t r = 3 + static_cast<std::size_t>(it - first);
    while (r > 3 && !(knots[r] < knots[r + 1])) --r;   // an empty span at the end of the domain
    while (r < n && !(knots[r] < knots[r + 1])) ++r;   // or at its start

    // ders[k][j] = d^k/dt^k N_{r-3+j,3}(t).
    double ders[kMaxBasisOrder][kMaxBasisOrder] = {};
    basis_derivatives(knots, 3, r, t, ders);
    CumulativeBasis out;
    out.span = r;
    for (int k = 0; k < 3; ++k) {
        // Btilde_{r-2} = N_{r-2} + N_{r-1} + N_r, Btilde_{r-1} = N_{r-1} + N_r, Btilde_r = N_r.
        out.b[k][2] = ders[k][3];
        out.b[k][1] = ders[k][2] + ders[k][3];
        out.b[k][0] = ders[k][1] + ders[k][2] + ders[k][3];
    }
    return out;
}

QuaternionSpline::QuaternionSpline(std::vector<double> knots, const Quat& start, std::vector<Vec3> steps)
    : knots_(std::move(knots)), steps_(std::move(steps)) {
    controls_.assign(1, normalized(start));
    for (const Vec3& step : steps_) controls_.push_back(normalized(controls_.back() * quat_exp(step)));
}

// Kim, Kim & Shin's closed forms: with P_i = q_{r-3} A_{r-2} ... A_i and w_i = P_i omega_i P_i*,
// omega = sum 2 Btilde_i' w_i, alpha = sum 2 Btilde_i'' w_i + sum_{j<i} (2 Btilde_j')(2 Btilde_i') w_j x w_i.
RotationState QuaternionSpline::at(double t, bool left) const {
    t = std::clamp(t, begin(), end());
    const CumulativeBasis basis = cumulative_basis(knots_, t, left);
    Quat prefix = controls_[basis.span - 3];
    Vec3 axes[3];
    for (std::size_t m = 0; m < 3; ++m) {
        const Vec3& step = steps_[basis.span - 3 + m];  // omega_{r-2+m}
        prefix = prefix * quat_exp(step * basis.b[0][m]);
        axes[m] = rotate(prefix, step);
    }
    RotationState out;
    out.orientation = normalized(prefix);
    for (std::size_t m = 0; m < 3; ++m) {
        out.angular_velocity += axes[m] * (2 * basis.b[1][m]);
        out.angular_acceleration += axes[m] * (2 * basis.b[2][m]);
        for (std::size_t j = 0; j < m; ++j) {
            out.angular_acceleration += cross(axes[j], axes[m]) * (4 * basis.b[1][j] * basis.b[1][m]);
        }
    }
    return out;
}

}  // namespace scriptmotion
