#pragma once
// Certified bounds on each scene body's world acceleration, speed and angular rates, composed
// up its chain of parents, for the look_at check's proof of clearance (scriptmotion-spec(5)
// ROTATION, look_at).

#include <scriptmotion/scene/scene.hpp>

#include "rotation/look_at_checks.hpp"

#include <optional>
#include <vector>

namespace scriptmotion {

/// Bounds over the scene's whole range on one body's world state; nullopt where none is
/// certified.
struct WorldBounds {
    std::optional<double> acceleration;          ///< |a| [L/T^2]
    std::optional<double> speed;                 ///< |v| [L/T]
    std::optional<double> angular_velocity;      ///< |omega| [rad/T]
    std::optional<double> angular_acceleration;  ///< |alpha| [rad/T^2]
};

/// Body i's bounds from its parent's (`bounds`, filled in the scene's order). Carried by a
/// parent P, a body moves with a = a_P + alpha_P x d + w_P x (w_P x d) + 2 w_P x (R v) + R a_own
/// (d = R r_own, R the parent's rotation), so |a| <= A_P + (Al_P + W_P^2) |r_own| + 2 W_P |v_own| +
/// |a_own|; v = v_P + w_P x d + R v_own, so |v| <= V_P + W_P |r_own| + |v_own|; and it turns with
/// w = w_P + R w_own, alpha = alpha_P + R alpha_own + w_P x R w_own, so W <= W_P + W_own and Al <=
/// Al_P + Al_own + W_P W_own, with the own bounds of Motion::bounds() and rotation_rate_bounds
/// (rotation/rotation_rate_bounds.hpp). Under a parent that does not turn (W_P = Al_P = 0)
/// |a| <= |a_own| + A_P, added as before. An aimed body's rates are left to aimed_rate_bounds.
WorldBounds carried_bounds(const Scene& scene, std::size_t i, const std::vector<WorldBounds>& bounds);

/// Every body's bounds by carried_bounds alone, in the scene's order (an aimed body's rates,
/// and so the bounds of what it carries, are none).
std::vector<WorldBounds> world_bounds(const Scene& scene);

/// An aimed body's |omega| and |alpha| from its check's proven clearance (n >= distance, sine
/// of the angle to up >= sine) and bounds D1 on |d'| and D2 on |d''|: with |T'| <= D1 / n and
/// |T''| <= (2 D2 + 3 D1^2 / n) / n (rotation/look_at.cpp), the follow_path bounds per unit time,
/// |omega| <= |T'| (1 + 1/sine) and |alpha| <= |T''| + (2 |T'|^2 + |T''|) / sine + 2 |T'|^2 / sine^2.
void aimed_rate_bounds(WorldBounds& bounds, const LookAtClearance& clearance, double D1, double D2);

}  // namespace scriptmotion
