#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/motion/motion.hpp>

#include "curve/path_builder.hpp"
#include "motion/scale_bounds.hpp"
#include "motion/solved_timing_warnings.hpp"
#include "timing/fastest_timing.hpp"
#include "timing/timing_builder.hpp"

#include <scriptmotion/base/number_format.hpp>
#include "rotation/look_at_checks.hpp"
#include "rotation/rotation_builder.hpp"

#include <cmath>
#include <optional>

namespace scriptmotion {
namespace {

// The `keys` form: path.through over the p's, then timing.through over (t_i, S(u_i)), S(u_i)
// the arc length at the path's breakpoint u_i, so that the body is at p_i at exactly t_i.
struct KeyedMotion {
    ArcLength arc_length;
    std::vector<PieceSpeeds> speeds;  // of the path's pieces
    Timing timing;
};

KeyedMotion keyed_motion(const Spec& spec, Diagnostics& warnings) {
    const SourceMap& source = spec.source;
    const auto& keys = spec.keys;
    auto key = [](std::size_t i) { return "keys[" + std::to_string(i) + "]"; };
    if (keys.size() < 2) source.fail("keys", "expected at least 2 keys, found " + std::to_string(keys.size()));
    for (std::size_t i = 1; i < keys.size(); ++i) {
        if (!(keys[i].t > keys[i - 1].t)) {
            source.fail(key(i) + ".t", "t = " + number_text(keys[i].t) + " must be greater than the previous key's t = " +
                                           number_text(keys[i - 1].t) + " (key times must increase strictly)");
        }
    }
    for (std::size_t i = 1; i < keys.size(); ++i) {
        if (keys[i].p == keys[i - 1].p) {
            const Vec3& p = keys[i].p;
            source.fail(key(i) + ".p", "p = [" + number_text(p.x) + ", " + number_text(p.y) + ", " + number_text(p.z) +
                                           "] is also the previous key's position: a body cannot stop in place on a "
                                           "C2 arc-length path without a zero-speed timing; remove one of the two keys, "
                                           "or use path + timing with a timing whose speed is zero there");
        }
    }
    // Orientations on keys: on every key or on none.
    std::optional<std::size_t> with, without;
    for (std::size_t i = 0; i < keys.size(); ++i) {
        auto& first = keys[i].orientation ? with : without;
        if (!first) first = i;
    }
    if (with && without) {
        const std::size_t lacking = *without, having = *with;
        source.fail(key(lacking), "key " + std::to_string(lacking) + " has no orientation but key " + std::to_string(having) +
                                      " has one: give 'q' (or 'axis' + 'angle_deg') on every key or on none");
    }
    // The orientations themselves (spec.keys[i].orientation) become rotation.through in build_rotation.
    if (with && spec.rotation.form != RotationSpec::Form::none) {
        source.fail("rotation", "the keys already give the orientations: remove the 'rotation' section or the "
                                "keys' orientations");
    }

    std::vector<Vec3> points;
    for (const KeySpec& k : keys) points.push_back(k.p);
    CheckedPath path = build_through_path(points, spec.keys_parameterization.value_or(Parameterization::centripetal),
                                         false, "keys", [&](std::size_t i) { return key(i) + ".p"; }, source, warnings);
    KeyedMotion out{ArcLength(path.path), std::move(path.speeds), {}};
    const std::vector<double>& breakpoints = out.arc_length.piece_starts();  // S(u_i), one per key
    TimingSpec timing;
    timing.form = TimingSpec::Form::through;
    for (std::size_t i = 0; i < keys.size(); ++i) timing.points.push_back({keys[i].t, breakpoints[i]});
    timing.start_speed = spec.keys_start_speed;
    timing.end_speed = spec.keys_end_speed;
    out.timing = build_timing(timing, out.arc_length.length(), false, source, warnings, "keys");
    return out;
}

}  // namespace

Motion build_motion(const Spec& spec) {
    const SourceMap& source = spec.source;
    Motion motion;
    motion.name_ = spec.name;
    motion.length_unit_ = spec.length_unit;
    const bool keyed = !spec.keys.empty() || source.locations.contains(source.full_path("keys"));  // `keys: []` too
    if (!keyed && !spec.path) source.fail("", "missing key 'path'");
    if (!keyed && !spec.timing) source.fail("", "missing key 'timing'");
    std::vector<PieceSpeeds> speeds;  // |dC/dx| on each piece of the path, from its checks
    if (keyed) {
        KeyedMotion linear = keyed_motion(spec, motion.warnings_);
        motion.arc_length_ = std::move(linear.arc_length);
        speeds = std::move(linear.speeds);
        motion.timing_ = std::move(linear.timing);
    }
    if (!keyed) {
        CheckedPath path = build_path(*spec.path, source, motion.warnings_);
        motion.closed_path_ = spec.path->closed;
        motion.arc_length_ = ArcLength(path.path);
        speeds = std::move(path.speeds);
        // timing.fastest is solved into a bspline timing, whose warnings are said of timing.fastest.
        const bool fastest = spec.timing->form == TimingSpec::Form::fastest;
        if (fastest) motion.fastest_limits_ = spec.timing->fastest;
        const double length = motion.arc_length_.length();
        if (fastest) {
            // The solver's velocity curve, checked, where it keeps it (build_timing would build
            // the same from the solved timing.bspline).
            PiecewisePolynomial<2> curve;
            const FastestPlan plan = solve_fastest(*spec.timing, motion.arc_length_, spec.path->closed, spec.rotation,
                                                   source, &curve);
            Diagnostics solved;
            motion.timing_ = curve.pieces.empty() ? build_timing(plan.timing, length, spec.path->closed, source, solved)
                                                  : checked_timing(std::move(curve), length, spec.path->closed, source, solved);
            add_solved_timing_warnings(solved, source, motion.warnings_);
        } else {
            motion.timing_ = build_timing(*spec.timing, length, spec.path->closed, source, motion.warnings_);
        }
        motion.cycle_advance_modulo_ = std::fmod(motion.timing_.cycle_advance(), motion.arc_length_.length());
    }
    // The rates the motion can reach, before anything samples it (NUMERIC RANGE).
    std::string path_key = "keys", timing_key = "keys";
    if (!keyed) {
        path_key = spec.path->form == PathSpec::Form::through ? "path.through" : "path.bspline.points";
        switch (spec.timing->form) {
            case TimingSpec::Form::bspline: timing_key = "timing.bspline"; break;
            case TimingSpec::Form::through: timing_key = "timing.through"; break;
            case TimingSpec::Form::constant_speed: timing_key = "timing.constant_speed.duration"; break;
            case TimingSpec::Form::ease_in_out: timing_key = "timing.ease_in_out.duration"; break;
            case TimingSpec::Form::fastest: timing_key = "timing.fastest"; break;
        }
    }
    motion.bounds_ = check_motion_rates(motion.arc_length_.path(), speeds, motion.timing_, spec.rotation.form == RotationSpec::Form::follow_path ? std::optional(spec.rotation.up) : std::nullopt,
                       path_key, timing_key, source);
    motion.rotation_ = build_rotation(spec, motion.arc_length_, motion.timing_, motion.closed_path_, motion.warnings_);
    if (const LookAtPoint* aim = motion.rotation_.get<LookAtPoint>()) {
        const double t0 = motion.start_time(), t1 = motion.end_time();
        const auto breakpoints = motion.breakpoints(t0, t1, 16384);
        check_look_at(
            aim->frame,
            [&](double t) {
                const State s = motion.at(t);
                return AimGeometry{s.position, aim->target, -s.velocity, -s.acceleration};
            },
            t0, t1, breakpoints ? std::span<const double>(*breakpoints) : std::span<const double>(), 4096,
            motion.acceleration_bound(), source, "rotation.look_at",
            motion.warnings_);
    }
    return motion;
}

}  // namespace scriptmotion
