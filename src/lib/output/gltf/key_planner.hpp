#pragma once
// Choosing glTF keys: the chain of keys a viewer interpolates, at given times or bisected until
// the viewer's curve stays within a tolerance of the motion.

#include "output/gltf/viewer_curve.hpp"

#include <cstddef>
#include <vector>

namespace scriptmotion::gltf {

/// Builds the keys in time order, keeping the quaternion's sign continuous. For CUBICSPLINE the
/// sign of each key is the one whose Hermite curve from the previous key passes closer to the
/// exact q at the interval's midpoint: that follows the motion even through a turn of more than
/// 180 degrees between keys, where the nearest sign would send the viewer the wrong way round.
/// For LINEAR it is the nearest sign (the viewer's slerp takes the short way anyway).
class KeyChain {
public:
    /// Key times are motion times less time_offset.
    KeyChain(const Motion& motion, GltfInterpolation interpolation, double time_offset);

    /// The key at (float32) key time `time` following the last key, and the errors of its
    /// interval at 1/4, 1/2 and 3/4 (none for the first key). `state` is the motion at
    /// time_offset + time.
    Key candidate(double time, const State& state, IntervalError& error);
    /// Appends a key returned by candidate().
    void accept(const Key& key) { keys_.push_back(key); }

    const std::vector<Key>& keys() const { return keys_; }

private:
    const Motion* motion_;
    GltfInterpolation interpolation_;
    double time_offset_;
    SampleHint check_hint_;
    std::vector<Key> keys_;
};

/// Motion::breakpoints(t0, t1, max_count), each one a key: throws std::invalid_argument past
/// max_count (naming --max-samples).
std::vector<double> breakpoints(const Motion& motion, double t0, double t1, std::size_t max_count);

}  // namespace scriptmotion::gltf
