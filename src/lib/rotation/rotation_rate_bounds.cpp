#include "rotation/rotation_rate_bounds.hpp"

#include <algorithm>
#include "motion/scale_bounds.hpp"

#include <cmath>

namespace scriptmotion {
namespace {

using Real = long double;

// 1 / (b - a), or 0 for an empty knot span (its basis function is 0 there).
Real inverse_width(double a, double b) { return b > a ? 1 / (static_cast<Real>(b) - a) : 0; }


}  // namespace

AngularRateBounds kks_rate_bounds(const QuaternionSpline& spline) {
    const std::vector<double>& t = spline.knots();
    const std::vector<Vec3>& steps = spline.steps();  // steps[i - 1] is omega_i
    const std::size_t n = t.size() - 5;
    Real velocity = 0, acceleration = 0;
    for (std::size_t r = 3; r <= n; ++r) {
        if (!(t[r] < t[r + 1])) continue;
        Real first[3], second[3], size[3];  // |Btilde_i'|, |Btilde_i''|, |omega_i| for i = r - 2 + m
        for (std::size_t m = 0; m < 3; ++m) {
            const std::size_t i = r - 2 + m;
            const Real outer = 3 * inverse_width(t[i], t[i + 3]);
            first[m] = outer;
            second[m] = outer * 2 * std::max(inverse_width(t[i], t[i + 2]), inverse_width(t[i + 1], t[i + 3]));
            const Vec3& w = steps[i - 1];
            size[m] = std::sqrt(static_cast<Real>(w.x) * w.x + static_cast<Real>(w.y) * w.y + static_cast<Real>(w.z) * w.z);
        }
        Real v = 0, a = 0;
        for (std::size_t m = 0; m < 3; ++m) {
            v += 2 * first[m] * size[m];
            a += 2 * second[m] * size[m];
            for (std::size_t j = 0; j < m; ++j) a += 4 * first[j] * first[m] * size[j] * size[m];
        }
        velocity = std::max(velocity, v);
        acceleration = std::max(acceleration, a);
    }
    return {upward_bound(velocity), upward_bound(acceleration)};
}

std::optional<AngularRateBounds> rotation_rate_bounds(const Motion& motion) {
    const Rotation& rotation = motion.rotation();
    if (rotation.get<FixedRotation>()) return AngularRateBounds{};
    if (const QuaternionSpline* spline = rotation.get<QuaternionSpline>()) return kks_rate_bounds(*spline);
    if (rotation.get<FollowPathFrame>()) return AngularRateBounds{motion.bounds().angular_velocity, motion.bounds().angular_acceleration};
    return std::nullopt;
}

}  // namespace scriptmotion
