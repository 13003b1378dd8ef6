// libFuzzer target: any bytes as a spec. Loading and building must either succeed or throw
// SpecError; a built motion must give finite states at a few times (scripts/fuzz).
#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

bool finite(const scriptmotion::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const scriptmotion::Motion motion = scriptmotion::build_motion(scriptmotion::parse_spec(text, "fuzz.yaml"));
        scriptmotion::SampleHint hint;
        const double t0 = motion.start_time(), t1 = motion.end_time();
        for (int k = 0; k <= 8; ++k) {
            const scriptmotion::State s = motion.at(t0 + (t1 - t0) * k / 8, hint);
            if (!(finite(s.position) && finite(s.velocity) && finite(s.acceleration) && finite(s.angular_velocity) &&
                  finite(s.angular_acceleration) && std::isfinite(s.orientation.w))) {
                std::abort();  // a valid spec must never give NaN or inf
            }
        }
    } catch (const scriptmotion::SpecError&) {
    }
    return 0;
}
