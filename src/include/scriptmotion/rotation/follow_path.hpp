#pragma once
// The follow-path frame (rotation.follow_path, scriptmotion-spec(5) ROTATION). FollowPathFrame::at() returns a
// valid (if arbitrary in roll) frame even where the tangent is parallel to up, which
// build_motion() rejects beforehand over the part of the path that is travelled.

#include <scriptmotion/base/math.hpp>
#include <scriptmotion/rotation/quaternion.hpp>
#include <scriptmotion/rotation/rotation_state.hpp>

namespace scriptmotion {

/// The follow-path frame of scriptmotion-spec(5) ROTATION: the orientation that maps the body's `forward`
/// axis to the path's unit tangent T and its up axis b = normalise(up - (up.f) f) to
/// U = normalise(up - (up.T) T), with the angular rates in closed form.
class FollowPathFrame {
public:
    FollowPathFrame() = default;
    /// forward (body frame) and up (world frame): nonzero and not parallel (checked by build_motion).
    FollowPathFrame(const Vec3& forward, const Vec3& up);
    /// The same with the body's up axis b = normalise(body_up - (body_up.f) f) given instead of
    /// taken from up (look_at's body_up; body_up not parallel to forward).
    FollowPathFrame(const Vec3& forward, const Vec3& up, const Vec3& body_up);

    /// The frame at a point of the path with unit tangent T, curvature vector K = dT/ds and its
    /// derivative dK/ds, travelled at ds/dt = speed with d2s/dt2 = acceleration:
    /// omega = Omega(s) S', alpha = Omega'(s) S'^2 + Omega(s) S''.
    RotationState at(const Vec3& tangent, const Vec3& curvature, const Vec3& curvature_derivative, double speed,
                     double acceleration) const;

    const Vec3& forward() const { return forward_; }  ///< unit, body frame
    const Vec3& body_up() const { return body_up_; }  ///< b, unit, body frame
    const Vec3& up() const { return up_; }            ///< unit, world frame

private:
    Vec3 forward_{1, 0, 0};
    Vec3 body_up_{0, 0, 1};
    Vec3 up_{0, 0, 1};
    Quat body_inverse_;  // the inverse of the rotation taking x, y, z to forward, b x forward, b
};

}  // namespace scriptmotion
