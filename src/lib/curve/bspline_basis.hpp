#pragma once
// The B-spline basis functions and their derivatives (NURBS Book A2.3), shared by the path and
// timing splines (bspline.cpp) and the cumulative quaternion basis (rotation/kks_spline.cpp).

#include <scriptmotion/curve/piecewise.hpp>

#include <cstddef>
#include <vector>

namespace scriptmotion {

inline constexpr int kMaxBasisOrder = kMaxDegree + 1;

/// ders[k][r] = d^k/du^k N_{span-p+r,p}(u) for k <= p, on the span knots[span] <= u < knots[span+1].
void basis_derivatives(const std::vector<double>& knots, int p, std::size_t span, double u,
                       double ders[kMaxBasisOrder][kMaxBasisOrder]);

}  // namespace scriptmotion
