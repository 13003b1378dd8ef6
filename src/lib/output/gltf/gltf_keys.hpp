#pragma once
// glTF animation keys and what a viewer makes of them (math.md section 4; glTF 2.0
// Specification.adoc, "Animation sampler interpolation" and Appendix C "Cubic Spline
// Interpolation"). Times and values are float32, as the file stores them; quaternions are
// x, y, z, w here, as in glTF, and w, x, y, z everywhere else.

#include <scriptmotion/output/gltf.hpp>

#include <array>
#include <vector>

namespace scriptmotion::gltf {

/// One key as stored: float32 time, value and time derivative (the CUBICSPLINE tangent).
struct Key {
    double time = 0;                          ///< the float32 time, widened [T]
    std::array<float, 3> translation{};       ///< r(t) [L]
    std::array<float, 3> translation_rate{};  ///< v(t) [L/T]
    std::array<float, 4> rotation{};          ///< q(t), x y z w
    std::array<float, 4> rotation_rate{};     ///< dq/dt = (omega, 0) q / 2, x y z w [1/T]
};

/// The largest errors of the viewer's curve on one key interval, or over many.
struct IntervalError {
    double position = 0;       ///< max |r - viewer| [L]
    double position_time = 0;  ///< where [T]
    double rotation = 0;       ///< max angle between q and the viewer's normalised quaternion [rad]
    double rotation_time = 0;  ///< where [T]

    void merge(const IntervalError& other);
};

/// time rounded to the nearest float32, widened back.
double float_time(double time);

/// The key of state at its (float32) time; flip stores -q and -dq/dt.
Key make_key(const State& state, bool flip);

/// The viewer's translation at t in [a.time, b.time] (Appendix C, or lerp).
Vec3 viewer_translation(const Key& a, const Key& b, double t, GltfInterpolation interpolation);
/// The viewer's rotation at t, normalised, w x y z (Appendix C then normalised, or slerp the short way).
Quat viewer_rotation(const Key& a, const Key& b, double t, GltfInterpolation interpolation);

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
