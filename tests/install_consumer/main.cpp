// A simulator's fixed-step loop reading the scripted body's state from scriptmotion.
// Usage: consumer SPEC STEPS  -> prints "t px py pz vx vy vz" per step.
#include <scriptmotion/scriptmotion.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char** argv) {
    if (argc != 3) return 2;
    try {
        const scriptmotion::Motion motion = scriptmotion::build_motion(scriptmotion::load_spec(argv[1]));
        const int steps = std::atoi(argv[2]);
        const double t0 = motion.start_time(), dt = (motion.end_time() - t0) / steps;
        scriptmotion::SampleHint hint;  // warm start: the loop moves forward in time
        for (int k = 0; k <= steps; ++k) {
            const scriptmotion::State s = motion.at(t0 + k * dt, hint);
            std::printf("%.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", s.time, s.position.x, s.position.y,
                        s.position.z, s.velocity.x, s.velocity.y, s.velocity.z);
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
    return 0;
}
