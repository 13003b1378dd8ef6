#include "output/gltf/key_planner.hpp"

#include "output/gltf/viewer_curve.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/rotation/rotation.hpp>

#include <algorithm>
#include <memory>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace scriptmotion::gltf {
namespace {

// Builds the keys in time order, keeping the quaternion's sign continuous, and the report of
// the errors found between them. For CUBICSPLINE the sign of each key is the one whose Hermite
// curve from the previous key passes closer to the exact q at the interval's midpoint: that
// follows the motion even through a turn of more than 180 degrees between keys, where the
// nearest sign would send the viewer the wrong way round. For LINEAR it is the nearest sign
// (the viewer's slerp takes the short way anyway).
class KeyChain {
public:
    /// Key times are motion times less time_offset.
    KeyChain(const KeySource& source, GltfInterpolation interpolation, double time_offset)
        : check_(source.cursor()), interpolation_(interpolation), time_offset_(time_offset),
          to_metres_(source.length_unit(), LengthUnit::m), from_metres_(LengthUnit::m, source.length_unit()) {
        result_.report.time_offset = time_offset;
    }

    /// The key at (float32) key time `time` following the last key, and the errors of its
    /// interval at 1/4, 1/2 and 3/4 (none for the first key). `state` is the source's at
    /// time_offset + time.
    GltfKey candidate(double time, const State& state, IntervalError& error);
    /// Appends a key returned by candidate(), with the errors candidate() found for it.
    void accept(const GltfKey& key, const IntervalError& error) {
        result_.keys.push_back(key);
        worst_.merge(error);
    }

    const std::vector<GltfKey>& keys() const { return result_.keys; }
    /// |translation| of a key, in the motion's length unit [L].
    double translation_norm(const GltfKey& key) const {
        return from_metres_(norm(Vec3{key.translation[0], key.translation[1], key.translation[2]}));
    }
    /// The keys and their report; the chain is spent.
    GltfKeys take() {
        GltfReport& r = result_.report;
        r.keys = result_.keys.size();
        r.hold_key = !result_.keys.empty() && has_hold_key(result_.keys);
        r.position_error = worst_.position;
        r.position_error_time = worst_.position_time;
        r.rotation_error = worst_.rotation;
        r.rotation_error_time = worst_.rotation_time;
        return std::move(result_);
    }

private:
    std::unique_ptr<KeySource::Cursor> check_;  // the checks' own warm start
    GltfInterpolation interpolation_;
    double time_offset_;
    LengthConversion to_metres_, from_metres_;  // the keys are in metres, errors in the source's unit
    GltfKeys result_;
    IntervalError worst_;
};

GltfKey KeyChain::candidate(double time, const State& state, IntervalError& error) {
    error = {};
    if (result_.keys.empty()) {
        GltfKey key = make_key(state, state.orientation.w < 0, to_metres_);
        key.time = time;
        return key;
    }
    const GltfKey& a = result_.keys.back();
    GltfKey plus = make_key(state, false, to_metres_), minus = make_key(state, true, to_metres_);
    plus.time = minus.time = time;
    State checks[3];
    for (int i = 0; i < 3; ++i) checks[i] = check_->at(time_offset_ + a.time + (time - a.time) * (i + 1) / 4);
    bool flip;
    if (interpolation_ == GltfInterpolation::cubic) {
        const double mid = a.time + (time - a.time) / 2;
        flip = rotation_angle(checks[1].orientation, viewer_rotation(a, minus, mid, interpolation_)) <
               rotation_angle(checks[1].orientation, viewer_rotation(a, plus, mid, interpolation_));
    } else {
        double d = 0;
        for (int i = 0; i < 4; ++i) d += double(a.rotation[i]) * double(plus.rotation[i]);
        flip = d < 0;
    }
    const GltfKey& key = flip ? minus : plus;
    for (int i = 0; i < 3; ++i) {
        const double t = a.time + (time - a.time) * (i + 1) / 4;
        IntervalError e;
        e.position = from_metres_(norm(converted(to_metres_, checks[i].position) - viewer_translation(a, key, t, interpolation_)));
        e.rotation = rotation_angle(checks[i].orientation, viewer_rotation(a, key, t, interpolation_));
        e.position_time = e.rotation_time = time_offset_ + t;
        error.merge(e);
    }
    return key;
}

}  // namespace

// A motion's cursor: Motion::at warm-started from its own hint.
class MotionCursor final : public KeySource::Cursor {
public:
    explicit MotionCursor(const Motion& motion) : motion_(&motion) {}
    State at(double t) override { return motion_->at(t, hint_); }

private:
    const Motion* motion_;
    SampleHint hint_;
};

std::unique_ptr<KeySource::Cursor> MotionSource::cursor() const { return std::make_unique<MotionCursor>(*motion_); }

GltfKeys keys_at(const KeySource& source, const std::vector<double>& key_times, double time_offset,
                 GltfInterpolation interpolation) {
    KeyChain chain(source, interpolation, time_offset);
    const auto keys = source.cursor();
    for (double t : key_times) {
        IntervalError error;
        const GltfKey key = chain.candidate(t, keys->at(time_offset + t), error);
        chain.accept(key, error);
    }
    return chain.take();
}

GltfKeys keys_at(const Motion& motion, const std::vector<double>& key_times, double time_offset,
                 GltfInterpolation interpolation) {
    return keys_at(MotionSource(motion), key_times, time_offset, interpolation);
}

std::vector<double> breakpoints(const Motion& motion, double t0, double t1, std::size_t max_count) {
    return breakpoints(MotionSource(motion), t0, t1, max_count);
}

void append_key_time(std::vector<double>& key_times, double& offset, double time) {
    if (key_times.empty()) offset = time < 0 ? time : 0;
    const double t = float_time(time - offset);
    if (!std::isfinite(t)) {
        throw ArgumentError({"glTF stores times as float32, which holds at most 3.4e38: t = " + number_text(time) +
                             " exceeds it; choose larger time units"});
    }
    if (!key_times.empty() && !(t > key_times.back())) {
        throw ArgumentError({"glTF stores times as float32, in which t = " + number_text(time) +
                             " is not after the sample before it (" + number_text(offset + key_times.back()) +
                             "): sample less densely"});
    }
    check_gltf_key_count(key_times.size() + 1);
    key_times.push_back(t);
}

std::vector<double> breakpoints(const KeySource& source, double t0, double t1, std::size_t max_count) {
    std::optional<std::vector<double>> out = source.breakpoints(t0, t1, max_count);
    if (!out) {
        throw ArgumentError({source.what() + " has more than " + std::to_string(max_count) +
                                 " breakpoints in the window, each a key (raise ",
                             parameter("max_keys"), ", up to glTF's limit of " + std::to_string(kMaxGltfKeys) +
                                 " keys, or shorten the window with ",
                             parameter("from"), "/", parameter("to"), ")"});
    }
    return std::move(*out);
}

}  // namespace scriptmotion::gltf

namespace scriptmotion {

void check_gltf_key_count(std::size_t keys) {
    if (keys > kMaxGltfKeys) {
        throw ArgumentError({"glTF output keeps every key in memory, so it takes at most " +
                             std::to_string(kMaxGltfKeys) + " keys, and " + std::to_string(keys) +
                             " were asked for: sample less densely, or write csv or json"});
    }
}

GltfKeys gltf_keys_within(const Motion& motion, double t0, double t1, double tolerance,
                          GltfInterpolation interpolation, std::size_t max_keys) {
    return gltf::keys_within(gltf::MotionSource(motion), t0, t1, tolerance, interpolation, max_keys);
}

}  // namespace scriptmotion

namespace scriptmotion::gltf {

GltfKeys keys_within(const KeySource& source, double t0, double t1, double tolerance, GltfInterpolation interpolation,
                     std::size_t max_keys, Progress* progress, PlanStability* stability) {
    if (!(tolerance > 0) || !std::isfinite(tolerance)) throw ArgumentError({"the tolerance must be a positive number"});
    // glTF times are not negative: a window starting before 0 is shifted to start at 0, as the
    // writer does (GltfReport::time_offset).
    const double offset = t0 < 0 ? t0 : 0;
    std::vector<double> fixed{t0};
    for (double t : breakpoints(source, t0, t1, max_keys)) fixed.push_back(t);
    fixed.push_back(t1);
    for (double& t : fixed) t = float_time(t - offset);
    fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
    if (fixed.size() < 2) {
        throw ArgumentError({"the window [" + number_text(t0) + ", " + number_text(t1) +
                             "] is a single time in float32: glTF needs at least two keys"});
    }
    const auto too_many = [&] {
        return ArgumentError({parameter("tolerance"), " " + number_text(tolerance) + " needs more than " +
                                  std::to_string(max_keys) + " keys (raise the tolerance, or ",
                              parameter("max_keys"), " up to glTF's limit of " + std::to_string(kMaxGltfKeys) + " keys)"});
    };
    const double position_floor = kPositionFloor, rotation_floor = kRotationFloor;
    KeyChain chain(source, interpolation, offset);
    const auto at = source.cursor();
    IntervalError error;
    const GltfKey first = chain.candidate(fixed[0], at->at(offset + fixed[0]), error);
    chain.accept(first, error);
    struct Pending {
        double time;
        State state;
    };
    std::vector<Pending> pending;
    double lowest = 0;
    std::size_t peak = 0;
    for (std::size_t i = 1; i < fixed.size(); ++i) {
        pending.push_back({fixed[i], at->at(offset + fixed[i])});
        while (!pending.empty()) {
            const Pending& right = pending.back();
            const GltfKey key = chain.candidate(right.time, right.state, error);
            const GltfKey& left = chain.keys().back();
            const double mid = float_time(left.time + (right.time - left.time) / 2);
            const double scale = std::max(norm(right.state.position), chain.translation_norm(left));
            const bool within = error.position <= std::max(tolerance, position_floor * scale) &&
                                error.rotation <= std::max(tolerance, rotation_floor);
            if (within && stability) {  // a smaller tolerance below these errors would split here
                if (error.position > position_floor * scale) lowest = std::max(lowest, error.position);
                if (error.rotation > rotation_floor) lowest = std::max(lowest, error.rotation);
            }
            if (within || !(mid > left.time && mid < right.time)) {
                chain.accept(key, error);
                pending.pop_back();
                advance(progress, key.time - fixed.front(), fixed.back() - fixed.front());
            } else {
                pending.push_back({mid, at->at(offset + mid)});
            }
            peak = std::max(peak, chain.keys().size() + pending.size());
            if (chain.keys().size() + pending.size() > max_keys) throw too_many();
        }
    }
    if (stability) *stability = {lowest, peak};
    return chain.take();
}

}  // namespace scriptmotion::gltf
