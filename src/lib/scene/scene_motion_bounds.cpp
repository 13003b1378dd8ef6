#include "scene/scene_motion_bounds.hpp"

#include "rotation/rotation_rate_bounds.hpp"

#include "motion/scale_bounds.hpp"

#include <cmath>

namespace scriptmotion {
namespace {

using Real = long double;


}  // namespace

WorldBounds carried_bounds(const Scene& scene, std::size_t i, const std::vector<WorldBounds>& bounds) {
    const SceneBody& body = scene.body(i);
    const MotionBounds& own = body.motion.bounds();
    // An aimed body's rotation is the scene's: its own motion's is not.
    const std::optional<AngularRateBounds> known = body.aim ? std::nullopt : rotation_rate_bounds(body.motion);
    const AngularRateBounds rates = known.value_or(AngularRateBounds{});
    WorldBounds b;
    if (!body.parent) {
        b.acceleration = own.acceleration;
        b.speed = own.speed;
        if (known) b.angular_velocity = rates.velocity, b.angular_acceleration = rates.acceleration;
        return b;
    }
    const WorldBounds& p = bounds[*body.parent];
    if (!p.acceleration || !p.speed || !p.angular_velocity || !p.angular_acceleration) return b;
    const Real W = *p.angular_velocity, Al = *p.angular_acceleration;
    if (W == 0 && Al == 0) {
        b.acceleration = own.acceleration + *p.acceleration;  // carried without turning
    } else {
        b.acceleration = upward_bound(static_cast<Real>(own.acceleration) + 2 * W * own.speed + (Al + W * W) * own.reach +
                                *p.acceleration);
    }
    b.speed = upward_bound(static_cast<Real>(*p.speed) + W * own.reach + own.speed);
    if (known) {
        b.angular_velocity = upward_bound(W + rates.velocity);
        b.angular_acceleration = upward_bound(Al + rates.acceleration + W * rates.velocity);
    }
    return b;
}

std::vector<WorldBounds> world_bounds(const Scene& scene) {
    std::vector<WorldBounds> out(scene.size());
    for (const std::size_t i : scene.order()) out[i] = carried_bounds(scene, i, out);
    return out;
}

void aimed_rate_bounds(WorldBounds& bounds, const LookAtClearance& clearance, double D1, double D2) {
    // The proven lower bounds, less room for the rounding that computed them.
    const Real n = clearance.distance * (1 - 1e-12L), s = clearance.sine * (1 - 1e-12L);
    if (!(n > 0) || !(s > 0) || !std::isfinite(D1) || !std::isfinite(D2)) return;
    const Real t1 = D1 / n, t2 = (2 * static_cast<Real>(D2) + 3 * static_cast<Real>(D1) * D1 / n) / n;
    const Real w = t1 * (1 + 1 / s), a = t2 + (2 * t1 * t1 + t2) / s + 2 * t1 * t1 / (s * s);
    if (!(w <= 1e300L) || !(a <= 1e300L)) return;  // no use as a bound
    bounds.angular_velocity = upward_bound(w);
    bounds.angular_acceleration = upward_bound(a);
}

}  // namespace scriptmotion
