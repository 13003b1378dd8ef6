#include <scriptmotion/motion/motion.hpp>

namespace scriptmotion {

// Out of line, so that a consumer compiled with contraction gets eval's bits (motion.hpp).
double State::speed() const { return norm(velocity); }

BodyFrameRates body_frame_rates(const State& state) {
    const Quat inverse = conjugate(state.orientation);
    return {rotate(inverse, state.angular_velocity), rotate(inverse, state.angular_acceleration)};
}

}  // namespace scriptmotion
