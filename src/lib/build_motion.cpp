#include <scriptmotion/motion.hpp>

#include "builders.hpp"

#include <cmath>

namespace scriptmotion {
namespace {

Quat checked_fixed_orientation(const RotationSpec& rotation, const SourceMap& source) {
    switch (rotation.form) {
        case RotationSpec::Form::none:
            return {};
        case RotationSpec::Form::fixed: {
            const double n = norm(rotation.fixed);
            if (!(n > 1e-12)) source.fail("rotation.fixed", "the zero quaternion is not a rotation");
            if (!std::isfinite(n)) source.fail("rotation.fixed", "quaternion is too large");
            return rotation.fixed * (1 / n);
        }
        case RotationSpec::Form::through:
            source.fail("rotation.through", "'rotation.through' is not supported yet");
        case RotationSpec::Form::follow_path:
            source.fail("rotation.follow_path", "'rotation.follow_path' is not supported yet");
    }
    return {};
}

}  // namespace

Motion build_motion(const Spec& spec) {
    const SourceMap& source = spec.source;
    Motion motion;
    motion.name_ = spec.name;
    if (!spec.keys.empty()) source.fail("keys", "the 'keys' form is not supported yet");
    if (!spec.path) source.fail("", "missing key 'path'");
    if (!spec.timing) source.fail("", "missing key 'timing'");
    motion.fixed_orientation_ = checked_fixed_orientation(spec.rotation, source);
    auto path = build_path(*spec.path, source, motion.warnings_);
    motion.arc_length_ = ArcLength(path);
    motion.timing_ = build_timing(*spec.timing, motion.arc_length_.length(), source, motion.warnings_);
    return motion;
}

}  // namespace scriptmotion
