#include "motion/solved_timing_warnings.hpp"

#include <string>

namespace scriptmotion {

void add_solved_timing_warnings(const Diagnostics& solved, const SourceMap& source, Diagnostics& warnings) {
    const std::string knots = source.full_path("timing.bspline.knots");
    for (const Diagnostic& d : solved) {
        if (d.key_path.rfind(knots, 0) == 0) continue;
        warnings.push_back(source.diagnose(Severity::warning, "timing.fastest", "the solved timing: " + d.message));
    }
}

}  // namespace scriptmotion
