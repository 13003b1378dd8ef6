#include "timing/fastest_limits.hpp"
#include "timing/fastest_angular.hpp"

#include <algorithm>
#include <cmath>

namespace scriptmotion {

double speed_bound(const FastestLimits& limits, const PathGeometry& g) {
    double v = limits.max_speed;
    for (int i = 0; i < 3; ++i) {
        const double t = std::abs(g.tangent[i]);
        if (t > 0) v = std::min(v, limits.axis_speed[i] / t);
    }
    return std::min(v, angular_speed_bound(limits, g));
}

namespace {

// The s'' allowed at squared speed x and a margin, >= 0 exactly where some is (then the range
// is acceleration_range's) and continuous in x across that boundary, to guide the searches
// below: the range's width, where |a| <= A leaves none the negative width sqrt(|rest|) x 2, and
// A_i - |K_i| x for an axis along which the path does not move.
struct Allowed {
    AccelerationRange range;
    double margin = INFINITY;
    bool ok() const { return margin >= 0; }
};

// |K|^2 at a node (once per node: the searches below try many x there).
double curvature2(const PathGeometry& g) {
    return g.curvature[0] * g.curvature[0] + g.curvature[1] * g.curvature[1] + g.curvature[2] * g.curvature[2];
}

// `k2`: curvature2(g).
Allowed allowed_at(const FastestLimits& limits, const PathGeometry& g, double k2, double x) {
    Allowed out;
    AccelerationRange& r = out.range;
    if (limits.max_acceleration < INFINITY) {
        // |a|^2 = u^2 + |K|^2 x^2 <= A^2 (the tangent and K are orthogonal).
        const double rest = limits.max_acceleration * limits.max_acceleration - k2 * x * x;
        const double w = rest < 0 ? -std::sqrt(-rest) : std::sqrt(rest);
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
        } else {
            out.margin = std::min(out.margin, A - std::abs(c));
        }
    }
    if (limits.max_angular_acceleration < INFINITY) narrow_by_angular_acceleration(limits, g, x, r);
    out.margin = std::min(out.margin, r.hi - r.lo);
    return out;
}

}  // namespace

AccelerationRange acceleration_range(const FastestLimits& limits, const PathGeometry& g, double x) {
    const Allowed a = allowed_at(limits, g, curvature2(g), x);
    return a.ok() ? a.range : AccelerationRange{INFINITY, -INFINITY};
}

namespace {

// A trial of x: whether it is allowed, and by how much (a margin >= 0 exactly where it is, which
// varies continuously with x near the answer), to guide the search.
struct Trial {
    bool ok = false;
    double margin = 0;
};

// The largest x in [0, top] where some s'' is allowed and f(x) <= 0, for f increasing in x
// near the answer, to the last bit (the feasible x form an interval: the limits are convex in
// (x, u)): bisection's answer (the boundary between adjacent doubles, ok below, not above),
// found by regula falsi on the margin (Illinois: the side kept twice has its margin halved),
// bisecting where that does not land inside: some ten trials instead of 52 or more.
// `guess`: a value near the answer (a neighbour's), tried first: it narrows the bracket.
template <class Condition>
double largest(double top, Condition trial, double guess = -1) {
    const Trial at_top = trial(top);
    if (at_top.ok) return top;
    double lo = 0, hi = top, m_lo = trial(0).margin, m_hi = at_top.margin;
    if (guess > 0 && guess < top) {
        const Trial r = trial(guess);
        (r.ok ? lo : hi) = guess;
        (r.ok ? m_lo : m_hi) = r.margin;
    }
    int kept = 0;  // > 0: lo kept that many times in a row, < 0: hi
    for (int k = 0; k < 200 && hi - lo > 0; ++k) {
        const double mid = lo + (hi - lo) / 2;
        if (mid <= lo || mid >= hi) break;
        double x = mid;
        if (std::isfinite(m_lo) && std::isfinite(m_hi) && m_lo > m_hi && std::abs(kept) < 3) {
            // (A step that rounds onto an end probes the next double: the answer is there when
            // the margin is close to linear.)
            const double c = lo + (hi - lo) * (m_lo / (m_lo - m_hi));
            x = c > lo ? (c < hi ? c : std::nextafter(hi, lo)) : std::nextafter(lo, hi);
        }
        const Trial r = trial(x);
        if (r.ok) {
            lo = x, m_lo = r.margin;
            if (kept < 0) kept = 0;
            if (++kept >= 2) m_hi /= 2;
        } else {
            hi = x, m_hi = r.margin;
            if (kept > 0) kept = 0;
            if (--kept <= -2) m_lo /= 2;
        }
    }
    return lo;
}

}  // namespace

PhasePlaneProfile solve_phase_plane(const FastestLimits& limits, const std::vector<PathGeometry>& grid,
                                    const std::vector<double>& s, PhasePlaneFailure& failure) {
    const std::size_t n = grid.size() - 1;
    std::vector<double> k2(n + 1);
    for (std::size_t j = 0; j <= n; ++j) k2[j] = curvature2(grid[j]);
    // The maximum velocity curve: the largest x with some u allowed.
    std::vector<double> mvc(n + 1);
    for (std::size_t j = 0; j <= n; ++j) {
        const double v = speed_bound(limits, grid[j]);
        mvc[j] = largest(v * v, [&](double x) {
            const Allowed a = allowed_at(limits, grid[j], k2[j], x);
            return Trial{a.ok(), a.margin};
        }, j > 0 ? mvc[j - 1] : -1);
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
        // (The margin: the least of the four conditions' slacks, in s'' units.)
        beta[j] = largest(mvc[j], [&](double x) {
            const Allowed here = allowed_at(limits, grid[j], k2[j], x);
            if (!here.ok()) return Trial{false, here.margin};
            const AccelerationRange& r = here.range;
            const double ya = std::max(0.0, x + 2 * ds * r.lo), yb = std::min(beta[j + 1], x + 2 * ds * r.hi);
            if (!(ya <= yb)) return Trial{false, (yb - ya) / (2 * ds)};
            const Allowed at_b = allowed_at(limits, grid[j + 1], k2[j + 1], yb), at_a = allowed_at(limits, grid[j + 1], k2[j + 1], ya);
            const double ub = (yb - x) / (2 * ds), ua = (ya - x) / (2 * ds);
            return Trial{at_b.ok() && ub >= at_b.range.lo && at_a.ok() && ua <= at_a.range.hi,
                         std::min({here.margin, (yb - ya) / (2 * ds), at_b.margin, ub - at_b.range.lo, at_a.margin,
                                   at_a.range.hi - ua})};
        }, beta[j + 1]);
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
        const Allowed here = allowed_at(limits, grid[j], k2[j], x);
        const AccelerationRange r = here.ok() ? here.range : AccelerationRange{INFINITY, -INFINITY};
        const double up = r.lo <= r.hi ? x + 2 * ds * r.hi : x;
        double y = std::max(0.0, std::min(beta[j + 1], up));
        // The same u must be allowed at s_{j+1}: lower y until it is (u grows with y).
        const auto allowed = [&](double z) {
            const Allowed a = allowed_at(limits, grid[j + 1], k2[j + 1], z);
            const double u = (z - x) / (2 * ds);
            return Trial{a.ok() && u <= a.range.hi, std::min(a.margin, a.range.hi - u)};
        };
        if (!allowed(y).ok) {
            const double low = std::max(0.0, r.lo <= r.hi ? x + 2 * ds * r.lo : x);
            if (allowed(low).ok) y = low + largest(y - low, [&](double d) { return allowed(low + d); });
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
