#pragma once
// The step velocities of scriptmotion(1) STEP VELOCITIES from the exact states at a step's
// ends, shared by Motion::step_state and the scene sampler.

#include <scriptmotion/motion/motion.hpp>

namespace scriptmotion {

/// row.velocity = (r(end) - r(begin)) / h and row.angular_velocity = 2 log(q(end) q(begin)*) / h
/// (the shorter way round), h = step.end - step.begin; nothing else of row is written.
void set_step_velocities(State& row, const State& begin, const State& end, const Motion::Step& step);

}  // namespace scriptmotion
