#pragma once
// Quaternion helpers: w, x, y, z, Hamilton product, exp(v) turning by 2|v| (Kim, Kim & Shin).
//
// Conventions, for the whole library: quaternions are w, x, y, z with the Hamilton product; a
// body vector x is seen in the world as q x q*; angular velocity and acceleration are in the
// world frame, q' = omega q / 2, so omega = 2 q' q* and alpha = d omega/dt. Body-frame rates
// are q* omega q and q* alpha q.

#include <scriptmotion/base/math.hpp>

namespace scriptmotion {

/// The half-angle exponential of Kim, Kim & Shin: (cos|v|, sin|v| v/|v|), a turn by 2|v| about v.
Quat quat_exp(const Vec3& v);
/// The inverse of quat_exp for a unit quaternion, with |result| in [0, pi] (at most pi/2 when q.w >= 0).
Vec3 quat_log(const Quat& q);
/// q / |q|. Precondition: q is not zero.
Quat normalized(const Quat& q);
/// The angle of the rotation that takes a to b, in [0, pi] rad: a distance on SO(3), so b and -b agree.
double rotation_angle(const Quat& a, const Quat& b);

}  // namespace scriptmotion
