#include "output/gltf/key_planner.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/rotation/rotation.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace scriptmotion::gltf {

KeyChain::KeyChain(const Motion& motion, GltfInterpolation interpolation, double time_offset)
    : motion_(&motion), interpolation_(interpolation), time_offset_(time_offset) {}

Key KeyChain::candidate(double time, const State& state, IntervalError& error) {
    error = {};
    if (keys_.empty()) {
        Key key = make_key(state, state.orientation.w < 0);
        key.time = time;
        return key;
    }
    const Key& a = keys_.back();
    Key plus = make_key(state, false), minus = make_key(state, true);
    plus.time = minus.time = time;
    State checks[3];
    for (int i = 0; i < 3; ++i) checks[i] = motion_->at(time_offset_ + a.time + (time - a.time) * (i + 1) / 4, check_hint_);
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
    const Key& key = flip ? minus : plus;
    for (int i = 0; i < 3; ++i) {
        const double t = a.time + (time - a.time) * (i + 1) / 4;
        IntervalError e;
        e.position = norm(checks[i].position - viewer_translation(a, key, t, interpolation_));
        e.rotation = rotation_angle(checks[i].orientation, viewer_rotation(a, key, t, interpolation_));
        e.position_time = e.rotation_time = time_offset_ + t;
        error.merge(e);
    }
    return key;
}

std::vector<double> breakpoints(const Motion& motion, double t0, double t1, std::size_t max_count) {
    std::optional<std::vector<double>> out = motion.breakpoints(t0, t1, max_count);
    if (!out) {
        throw std::invalid_argument("the motion has more than " + std::to_string(max_count) +
                                    " breakpoints in the window, each a key (raise --max-samples, up to glTF's limit of " +
                                    std::to_string(kMaxGltfKeys) + " keys, or shorten the window with --from/--to)");
    }
    return std::move(*out);
}

}  // namespace scriptmotion::gltf

namespace scriptmotion {

void check_gltf_key_count(std::size_t keys) {
    if (keys > kMaxGltfKeys) {
        throw std::invalid_argument("glTF output keeps every key in memory, so it takes at most " +
                                    std::to_string(kMaxGltfKeys) + " keys, and " + std::to_string(keys) +
                                    " were asked for: sample less densely, or write csv or json");
    }
}

std::vector<double> gltf_tolerance_times(const Motion& motion, double t0, double t1, double tolerance,
                                         GltfInterpolation interpolation, std::size_t max_keys) {
    using namespace gltf;
    if (!(tolerance > 0) || !std::isfinite(tolerance)) throw std::invalid_argument("the tolerance must be a positive number");
    // glTF times are not negative: a window starting before 0 is shifted to start at 0, as the
    // writer does (GltfReport::time_offset).
    const double offset = t0 < 0 ? t0 : 0;
    std::vector<double> fixed{t0};
    for (double t : breakpoints(motion, t0, t1, max_keys)) fixed.push_back(t);
    fixed.push_back(t1);
    for (double& t : fixed) t = float_time(t - offset);
    fixed.erase(std::unique(fixed.begin(), fixed.end()), fixed.end());
    if (fixed.size() < 2) {
        throw std::invalid_argument("the window [" + number_text(t0) + ", " + number_text(t1) +
                                    "] is a single time in float32: glTF needs at least two keys");
    }
    const auto too_many = [&] {
        return std::invalid_argument("--tolerance " + number_text(tolerance) + " needs more than " +
                                     std::to_string(max_keys) + " keys (raise the tolerance, or --max-samples up to glTF's limit of " +
                                     std::to_string(kMaxGltfKeys) + " keys)");
    };
    // Float32 rounding of the stored values alone gives errors of about 2^-24 |r| and 2^-23 rad,
    // which more keys cannot reduce: an interval is not split for errors within 4 times that.
    const double position_floor = std::ldexp(1.0, -22), rotation_floor = std::ldexp(1.0, -21);
    KeyChain chain(motion, interpolation, offset);
    SampleHint hint;
    IntervalError error;
    chain.accept(chain.candidate(fixed[0], motion.at(offset + fixed[0], hint), error));
    struct Pending {
        double time;
        State state;
    };
    std::vector<Pending> pending;
    for (std::size_t i = 1; i < fixed.size(); ++i) {
        pending.push_back({fixed[i], motion.at(offset + fixed[i], hint)});
        while (!pending.empty()) {
            const Pending& right = pending.back();
            const Key key = chain.candidate(right.time, right.state, error);
            const Key& left = chain.keys().back();
            const double mid = float_time(left.time + (right.time - left.time) / 2);
            const double scale = std::max(norm(right.state.position), norm(Vec3{left.translation[0], left.translation[1], left.translation[2]}));
            const bool within = error.position <= std::max(tolerance, position_floor * scale) &&
                                error.rotation <= std::max(tolerance, rotation_floor);
            if (within || !(mid > left.time && mid < right.time)) {
                chain.accept(key);
                pending.pop_back();
            } else {
                pending.push_back({mid, motion.at(offset + mid, hint)});
            }
            if (chain.keys().size() + pending.size() > max_keys) throw too_many();
        }
    }
    std::vector<double> times;
    times.reserve(chain.keys().size());
    for (const Key& key : chain.keys()) times.push_back(offset + key.time);
    return times;
}

}  // namespace scriptmotion
