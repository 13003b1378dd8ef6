// libFuzzer target: any bytes as a spec, single-body or scene. Loading and building must either
// succeed or throw SpecError; a built scene must give finite states at a few times (scripts/fuzz).
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

bool finite(const scriptmotion::Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const scriptmotion::Scene scene = scriptmotion::build_scene(scriptmotion::parse_scene(text, "fuzz.yaml"));
        std::vector<scriptmotion::State> states(scene.size());
        std::vector<scriptmotion::SampleHint> hints(scene.size());
        const double t0 = scene.start_time(), t1 = scene.end_time();
        for (int k = 0; k <= 8; ++k) {
            scene.at(t0 + (t1 - t0) * k / 8, states, hints);
            for (const scriptmotion::State& s : states) {
                if (!(finite(s.position) && finite(s.velocity) && finite(s.acceleration) && finite(s.angular_velocity) &&
                      finite(s.angular_acceleration) && std::isfinite(s.orientation.w))) {
                    std::abort();  // a valid spec must never give NaN or inf
                }
            }
        }
    } catch (const scriptmotion::SpecError&) {
    }
    return 0;
}
