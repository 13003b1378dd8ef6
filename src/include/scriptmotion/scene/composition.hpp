#pragma once
// The state of a body carried by another (a child in its parent's frame), composed exactly
// (derivation and numeric checks: tests/math/scene_math.md, tests/math/check_scene.py).
//
// With the parent's world state (r_p, v_p, a_p, q_p, w_p, alpha_p), the child's own state in
// the parent's frame (rho, v_c, a_c, q_c, w_c, alpha_c), R = R(q_p) and d = R rho:
//   r = r_p + d,  v = v_p + w_p x d + R v_c,
//   a = a_p + alpha_p x d + w_p x (w_p x d) + 2 w_p x (R v_c) + R a_c,
//   q = q_p q_c,  w = w_p + R w_c,  alpha = alpha_p + R alpha_c + w_p x (R w_c).

#include <scriptmotion/motion/motion.hpp>

namespace scriptmotion {

/// The child's world state from its parent's world state and its own in the parent's frame.
/// time, distance and path_parameter are the child's own.
State compose(const State& parent, const State& own);

/// The inverse: the child's state in the parent's frame from both world states, so that
/// compose(parent, relative(parent, world)) == world up to rounding.
State relative(const State& parent, const State& world);

}  // namespace scriptmotion
