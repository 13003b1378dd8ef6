#pragma once
// Certified bounds on each scene body's world acceleration and angular rates, composed up its
// chain of parents, for the look_at check's proof of clearance (scriptmotion-spec(5) ROTATION,
// look_at).

#include <scriptmotion/scene/scene.hpp>

#include <optional>
#include <vector>

namespace scriptmotion {

/// Bounds over the scene's whole range on one body's world state; nullopt where none is
/// certified (on an aimed body's rotation, and so on whatever it carries).
struct WorldBounds {
    std::optional<double> acceleration;          ///< |a| [L/T^2]
    std::optional<double> angular_velocity;      ///< |omega| [rad/T]
    std::optional<double> angular_acceleration;  ///< |alpha| [rad/T^2]
};

/// Every body's bounds, in the scene's order. A body carried by a parent P moves in the world
/// with a = a_P + alpha_P x d + w_P x (w_P x d) + 2 w_P x (R v) + R a_own (d = R r_own, R
/// the parent's rotation), so |a| <= A_P + (Al_P + W_P^2) |r_own| + 2 W_P |v_own| + |a_own|,
/// and its rates are w = w_P + R w_own, alpha = alpha_P + R alpha_own + w_P x R w_own, so W <=
/// W_P + W_own and Al <= Al_P + Al_own + W_P W_own, with the own bounds of Motion::bounds() and
/// rotation_rate_bounds (rotation/rotation_rate_bounds.hpp). Under a parent that does not turn
/// (W_P = Al_P = 0) |a| <= |a_own| + A_P, added as before.
std::vector<WorldBounds> world_bounds(const Scene& scene);

}  // namespace scriptmotion
