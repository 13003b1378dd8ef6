#pragma once
// glTF animation keys and the curve a viewer makes of them (glTF 2.0
// Specification.adoc, "Animation sampler interpolation" and Appendix C "Cubic Spline
// Interpolation"). Times and values are float32, as the file stores them; quaternions are
// x, y, z, w in keys, as in glTF, and w, x, y, z everywhere else.

#include <scriptmotion/base/units.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/output/gltf.hpp>

#include <array>
#include <vector>

namespace scriptmotion::gltf {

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

/// Whether the file starts with a hold key at t = 0 before `keys` (not empty): when the first
/// key's float32 time is after 0. Viewers play from t = 0, and some (Babylon.js) fill the gap
/// with a key of their own copying the first key's tangents, so that the node moves before the
/// motion starts; the hold key, the first pose with zero tangents, keeps it still there.
/// A first time that rounds to 0 in float32 (below 2^-150 s) is the key at 0: no hold key.
bool has_hold_key(const std::vector<GltfKey>& keys);

/// The key of state at its (float32) time, its translation and velocity converted to metres by
/// `to_metres` before they are rounded to float32; flip stores -q and -dq/dt.
GltfKey make_key(const State& state, bool flip, const LengthConversion& to_metres);

/// v, each component converted.
Vec3 converted(const LengthConversion& conversion, const Vec3& v);

/// The viewer's translation at t in [a.time, b.time] (Appendix C, or lerp).
Vec3 viewer_translation(const GltfKey& a, const GltfKey& b, double t, GltfInterpolation interpolation);
/// The viewer's rotation at t, normalised, w x y z (Appendix C then normalised, or slerp the short way).
Quat viewer_rotation(const GltfKey& a, const GltfKey& b, double t, GltfInterpolation interpolation);

}  // namespace scriptmotion::gltf
