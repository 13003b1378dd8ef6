#include "scene/scene_motion_bounds.hpp"

#include "rotation/rotation_rate_bounds.hpp"

#include <cmath>

namespace scriptmotion {
namespace {

using Real = long double;

// A double at least x.
double upward(Real x) { return std::nextafter(static_cast<double>(x), HUGE_VAL); }

}  // namespace

std::vector<WorldBounds> world_bounds(const Scene& scene) {
    std::vector<WorldBounds> out(scene.size());
    for (const std::size_t i : scene.order()) {
        const SceneBody& body = scene.body(i);
        const MotionBounds& own = body.motion.bounds();
        // An aimed body's rotation is the scene's: its own motion's is not.
        const std::optional<AngularRateBounds> known = body.aim ? std::nullopt : rotation_rate_bounds(body.motion);
        const AngularRateBounds rates = known.value_or(AngularRateBounds{});
        WorldBounds& b = out[i];
        if (!body.parent) {
            b.acceleration = own.acceleration;
            if (known) b.angular_velocity = rates.velocity, b.angular_acceleration = rates.acceleration;
            continue;
        }
        const WorldBounds& p = out[*body.parent];
        if (!p.acceleration) continue;
        if (!p.angular_velocity || !p.angular_acceleration) continue;
        const Real W = *p.angular_velocity, Al = *p.angular_acceleration;
        if (W == 0 && Al == 0) {
            b.acceleration = own.acceleration + *p.acceleration;  // carried without turning
        } else {
            b.acceleration = upward(static_cast<Real>(own.acceleration) + 2 * W * own.speed + (Al + W * W) * own.reach +
                                    *p.acceleration);
        }
        if (known) {
            b.angular_velocity = upward(W + rates.velocity);
            b.angular_acceleration = upward(Al + rates.acceleration + W * rates.velocity);
        }
    }
    return out;
}

}  // namespace scriptmotion
