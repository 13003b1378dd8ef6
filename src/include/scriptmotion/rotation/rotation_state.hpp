#pragma once
// What a rotation form gives at one time, and what it may read of the motion there.

#include <scriptmotion/base/math.hpp>

namespace scriptmotion {

/// An orientation and its rates at one time.
struct RotationState {
    Quat orientation;           ///< q, body to world, unit
    Vec3 angular_velocity;      ///< omega, world frame [rad/T]
    Vec3 angular_acceleration;  ///< alpha = d omega/dt, world frame [rad/T^2]
};

/// What a rotation form may read at one time (an aggregate: a new form adds its fields).
struct RotationInput {
    double time = 0;            ///< t as asked, possibly outside the motion's time range [T]
    double begin = 0, end = 0;  ///< the motion's time range [T]: a form clamps t into it (so only if it reads t)
    bool at_end = false;        ///< t is the end of the range: limits from the left
    Vec3 tangent;               ///< T, the unit tangent of the path
    Vec3 curvature;             ///< K = dT/ds
    Vec3 curvature_derivative;  ///< dK/ds (0 unless Rotation::needs_curvature_derivative())
    double speed = 0;           ///< S' = ds/dt [L/T]
    double acceleration = 0;    ///< S'' [L/T^2]
    Vec3 position;              ///< r, the body's position [L] (so v = T S', a = T S'' + K S'^2)
};

}  // namespace scriptmotion
