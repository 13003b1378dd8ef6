#include <scriptmotion/motion/motion.hpp>

namespace scriptmotion {

// Out of line, so that a consumer compiled with contraction gets eval's bits (motion.hpp).
double State::speed() const { return norm(velocity); }

}  // namespace scriptmotion
