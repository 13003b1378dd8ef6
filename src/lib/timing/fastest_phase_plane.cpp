#include "timing/fastest_limits.hpp"
#include "timing/fastest_angular.hpp"

#include <algorithm>

namespace scriptmotion {

double speed_bound(const FastestLimits& limits, const PathGeometry& g) {
    double v = limits.max_speed;
    for (int i = 0; i < 3; ++i) {
        const double t = std::abs(g.tangent[i]);
        if (t > 0) v = std::min(v, limits.axis_speed[i] / t);
    }
    return std::min(v, angular_speed_bound(limits, g));
}

AccelerationRange acceleration_range(const FastestLimits& limits, const PathGeometry& g, double x) {
    AccelerationRange r;
    if (limits.max_acceleration < INFINITY) {
        // |a|^2 = u^2 + |K|^2 x^2 <= A^2 (the tangent and K are orthogonal).
        const double k2 = g.curvature[0] * g.curvature[0] + g.curvature[1] * g.curvature[1] + g.curvature[2] * g.curvature[2];
        const double rest = limits.max_acceleration * limits.max_acceleration - k2 * x * x;
        if (rest < 0) return {INFINITY, -INFINITY};
        const double w = std::sqrt(rest);
        r = {-w, w};
    }
    for (int i = 0; i < 3; ++i) {
        const double A = limits.axis_acceleration[i];
        if (!(A < INFINITY)) continue;
        // -A <= T_i u + K_i x <= A.
        const double c = g.curvature[i] * x, t = g.tangent[i];
        if (std::abs(t) > 1e-15) {
            const double b1 = (-A - c) / t, b2 = (A - c) / t;
            r.lo = std::max(r.lo, std::min(b1, b2));
            r.hi = std::min(r.hi, std::max(b1, b2));
        } else if (std::abs(c) > A) {
            return {INFINITY, -INFINITY};
        }
    }
    narrow_by_angular_acceleration(limits, g, x, r);
    return r;
}

namespace {

// The largest x in [0, top] where some s'' is allowed and f(x) <= 0, for f increasing in x
// near the answer; bisection to the last bit (the feasible x form an interval: the limits are
// convex in (x, u)).
template <class Condition>
double largest(double top, Condition ok) {
    if (ok(top)) return top;
    double lo = 0, hi = top;
    for (int k = 0; k < 200 && hi - lo > 0; ++k) {
        const double mid = lo + (hi - lo) / 2;
        if (mid <= lo || mid >= hi) break;
        (ok(mid) ? lo : hi) = mid;
    }
    return lo;
}

}  // namespace

PhasePlaneProfile solve_phase_plane(const FastestLimits& limits, const std::vector<PathGeometry>& grid,
                                    const std::vector<double>& s, PhasePlaneFailure& failure) {
    const std::size_t n = grid.size() - 1;
    // The maximum velocity curve: the largest x with some u allowed.
    std::vector<double> mvc(n + 1);
    for (std::size_t j = 0; j <= n; ++j) {
        const double v = speed_bound(limits, grid[j]);
        mvc[j] = largest(v * v, [&](double x) {
            const AccelerationRange r = acceleration_range(limits, grid[j], x);
            return r.lo <= r.hi;
        });
    }
    // Backward: beta_j, the largest x_j from which beta_{j+1} is reachable with the hardest braking.
    std::vector<double> beta(n + 1);
    const double end2 = limits.end_speed * limits.end_speed, start2 = limits.start_speed * limits.start_speed;
    if (end2 > mvc[n] * (1 + 1e-12)) {
        failure = {true, false, s[n], std::sqrt(mvc[n])};
        return {};
    }
    beta[n] = std::min(end2, mvc[n]);
    for (std::size_t j = n; j-- > 0;) {
        const double ds = s[j + 1] - s[j];
        // x_j is kept when some x_{j+1} = y <= beta_{j+1} is reached with one u = (y - x) / (2 ds)
        // allowed at both ends. The y allowed at s_j form [ya, yb]; at s_{j+1}, u - lo(y) grows
        // with y and hi(y) - u falls (u's slope 1/(2 ds) dominates), so some y in [ya, yb]
        // is allowed there too when u(yb) >= lo(yb) and u(ya) <= hi(ya).
        beta[j] = largest(mvc[j], [&](double x) {
            const AccelerationRange r = acceleration_range(limits, grid[j], x);
            if (!(r.lo <= r.hi)) return false;
            const double ya = std::max(0.0, x + 2 * ds * r.lo), yb = std::min(beta[j + 1], x + 2 * ds * r.hi);
            if (!(ya <= yb)) return false;
            const AccelerationRange at_b = acceleration_range(limits, grid[j + 1], yb);
            const AccelerationRange at_a = acceleration_range(limits, grid[j + 1], ya);
            return (yb - x) / (2 * ds) >= at_b.lo && (ya - x) / (2 * ds) <= at_a.hi;
        });
    }
    if (start2 > beta[0] * (1 + 1e-12)) {
        failure = {true, true, 0, std::sqrt(beta[0])};
        return {};
    }
    // Forward: accelerate as hard as allowed, never above beta.
    PhasePlaneProfile out;
    out.squared_speed.resize(n + 1);
    out.squared_speed[0] = std::min(start2, beta[0]);
    for (std::size_t j = 0; j < n; ++j) {
        const double x = out.squared_speed[j], ds = s[j + 1] - s[j];
        const AccelerationRange r = acceleration_range(limits, grid[j], x);
        const double up = r.lo <= r.hi ? x + 2 * ds * r.hi : x;
        double y = std::max(0.0, std::min(beta[j + 1], up));
        // The same u must be allowed at s_{j+1}: lower y until it is (u grows with y).
        const auto allowed = [&](double z) { return (z - x) / (2 * ds) <= acceleration_range(limits, grid[j + 1], z).hi; };
        if (!allowed(y)) {
            const double low = std::max(0.0, r.lo <= r.hi ? x + 2 * ds * r.lo : x);
            if (allowed(low)) y = low + largest(y - low, [&](double d) { return allowed(low + d); });
        }
        out.squared_speed[j + 1] = y;
    }
    if (out.squared_speed[n] < end2 * (1 - 1e-12)) {
        failure = {true, false, s[n], std::sqrt(out.squared_speed[n])};
        return {};
    }
    return out;
}

}  // namespace scriptmotion
