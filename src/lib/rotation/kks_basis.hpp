#pragma once
// The cumulative cubic B-spline basis of Kim, Kim & Shin, shared by the curve and its key solver
// so that both see exactly the same numbers at the key times.

#include <cstddef>
#include <vector>

namespace scriptmotion {

/// Btilde_i(t) = sum_{j>=i} N_{j,3}(t) and two derivatives for the three i that vary on a span.
struct CumulativeBasis {
    std::size_t span = 3;   ///< r: knots[r] <= t < knots[r+1]; Btilde_i = 1 for i <= r-3, 0 for i > r
    double b[3][3] = {};    ///< b[k][m] = d^k/dt^k Btilde_{r-2+m}(t)
};

/// The basis at t on a cubic knot vector of n + 5 knots, n >= 3; at a knot the span on the
/// right is used, or with `left` the one on the left. Basis values from NURBS Book A2.3.
CumulativeBasis cumulative_basis(const std::vector<double>& knots, double t, bool left);

}  // namespace scriptmotion
