#pragma once
// Choosing glTF keys (the public half is gltf_keys_within in output/gltf.hpp): the chain of keys
// a viewer interpolates, at given times or bisected until the viewer's curve stays within a
// tolerance of what it follows, each key evaluated once. What a chain follows is a KeySource:
// a motion, or a scene body's world motion or own motion (output/gltf/scene_sources.hpp).

#include <scriptmotion/base/progress.hpp>
#include <scriptmotion/base/units.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/output/gltf.hpp>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace scriptmotion::gltf {

/// What the key planner samples: one curve of states, its breakpoints and its length unit.
class KeySource {
public:
    /// Evaluates the curve, warm-started from its own previous call (one per loop, so that
    /// each loop's sequence of evaluations, and so its bits, do not depend on the others).
    class Cursor {
    public:
        virtual ~Cursor() = default;
        virtual State at(double t) = 0;
    };

    virtual ~KeySource() = default;
    virtual LengthUnit length_unit() const = 0;
    /// The times in (t0, t1) where the curve is not smooth, or nullopt past max_count.
    virtual std::optional<std::vector<double>> breakpoints(double t0, double t1, std::size_t max_count) const = 0;
    /// What the curve is, for messages ("the motion").
    virtual std::string what() const = 0;
    virtual std::unique_ptr<Cursor> cursor() const = 0;
};

/// A motion as a KeySource.
class MotionSource final : public KeySource {
public:
    explicit MotionSource(const Motion& motion) : motion_(&motion) {}
    LengthUnit length_unit() const override { return motion_->length_unit(); }
    std::optional<std::vector<double>> breakpoints(double t0, double t1, std::size_t max_count) const override {
        return motion_->breakpoints(t0, t1, max_count);
    }
    std::string what() const override { return "the motion"; }
    std::unique_ptr<Cursor> cursor() const override;

private:
    const Motion* motion_;
};

/// The keys at `key_times`: float32 times, increasing, that are motion times less time_offset.
GltfKeys keys_at(const KeySource& source, const std::vector<double>& key_times, double time_offset,
                 GltfInterpolation interpolation);
GltfKeys keys_at(const Motion& motion, const std::vector<double>& key_times, double time_offset,
                 GltfInterpolation interpolation);

/// Which other plans of the same source and window give the same keys: every one with a
/// tolerance in [lowest_tolerance, the plan's] and max_keys at least peak_keys whose
/// breakpoints call succeeds (the planner's decisions are the same there, so its keys and report).
struct PlanStability {
    double lowest_tolerance = 0;  ///< the largest error a split was spared for above the float32 floor
    std::size_t peak_keys = 0;    ///< the most keys and pending keys held at once
};

/// gltf_keys_within (output/gltf.hpp) for any source; `progress`, when given, is told the
/// time planned so far of t1 - t0; `stability`, when given, is set.
GltfKeys keys_within(const KeySource& source, double t0, double t1, double tolerance, GltfInterpolation interpolation,
                     std::size_t max_keys, Progress* progress = nullptr, PlanStability* stability = nullptr);

/// The breakpoints of `source` in (t0, t1), each one a key: throws ArgumentError past
/// max_count (naming --max-samples).
std::vector<double> breakpoints(const KeySource& source, double t0, double t1, std::size_t max_count);
std::vector<double> breakpoints(const Motion& motion, double t0, double t1, std::size_t max_count);

/// Float32 rounding of the stored values alone gives errors of about 2^-24 |r| and 2^-23 rad,
/// which more keys cannot reduce: the planner does not split an interval for errors within
/// 4 times that (position_floor |r| and rotation_floor).
inline constexpr double kPositionFloor = 0x1p-22, kRotationFloor = 0x1p-21;

/// The float32 key times of samples at `time`, in order: appends float32(time - offset) to
/// key_times, offset being set at the first (the first time when it is negative, else 0).
/// Throws ArgumentError when a time is beyond float32 or not after the one before in float32,
/// or past kMaxGltfKeys.
void append_key_time(std::vector<double>& key_times, double& offset, double time);

}  // namespace scriptmotion::gltf
