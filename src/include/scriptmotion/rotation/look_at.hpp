#pragma once
// rotation.look_at: the orientation that aims the body's `forward` axis at a target and keeps
// its up axis as close to the world's `up` as it can. It is the follow_path frame
// (follow_path.hpp) with the unit direction to the target, T = d / |d|, d = target - position,
// in place of the path's tangent, and time in place of arc length: its rates come from dT/dt
// and d2T/dt2, so from the body's and the target's velocities and accelerations (derivation
// in tests/math/scene_math.md).

#include <scriptmotion/base/math.hpp>
#include <scriptmotion/rotation/follow_path.hpp>
#include <scriptmotion/rotation/rotation_state.hpp>

namespace scriptmotion {

/// The aim frame of a look_at rotation.
class LookAtFrame {
public:
    LookAtFrame() = default;
    /// forward (body frame) and up (world frame): nonzero and not parallel (checked by the builders).
    LookAtFrame(const Vec3& forward, const Vec3& up) : frame_(forward, up) {}
    /// The same with the body axis kept closest to up given (not parallel to forward).
    LookAtFrame(const Vec3& forward, const Vec3& up, const Vec3& body_up) : frame_(forward, up, body_up) {}

    /// The frame for d = target - position and its first and second time derivatives
    /// (target velocity less the body's, and the same for accelerations). Total: at d = 0 it
    /// gives an arbitrary frame with zero rates (the builders refuse a target at the body).
    RotationState at(const Vec3& d, const Vec3& d1, const Vec3& d2) const;

    const Vec3& forward() const { return frame_.forward(); }  ///< unit, body frame
    const Vec3& up() const { return frame_.up(); }            ///< unit, world frame
    const Vec3& body_up() const { return frame_.body_up(); }  ///< b, unit, body frame

private:
    FollowPathFrame frame_;
};

/// rotation.look_at with a fixed point: the form of a single-body spec (a scene aims its
/// bodies itself, from their world positions).
struct LookAtPoint {
    LookAtFrame frame;
    Vec3 target;  ///< world frame [L]
};

}  // namespace scriptmotion
