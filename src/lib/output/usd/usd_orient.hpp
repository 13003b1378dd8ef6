#pragma once
// What a USD reader makes of xformOp:orient between two time samples (usd-core 26.11): Usd
// interpolates quatd samples with GfSlerp, which for samples within 1 - cos(half angle) <= 1e-5
// of each other (about 0.5 degrees of rotation) blends them linearly without normalizing, and
// UsdGeomXformOp turns the value into a GfRotation, whose angle is 2 acos(real part) and whose
// axis is the imaginary part normalized. Near the identity (real part near 1) the shortfall of
// the blend's length becomes a rotation error of up to about 2 sqrt(2 shortfall): 2e-3 rad for
// samples 0.1 degrees apart. tests/python/test_usd.py measures it through UsdGeom.XformCache.

#include <scriptmotion/base/math.hpp>

namespace scriptmotion::usd {

/// GfSlerp(alpha, q0, q1): the shorter way round, linear (not normalized) for close samples.
Quat gf_slerp(double alpha, const Quat& q0, const Quat& q1);

/// The rotation UsdGeomXformOp applies for an orient value q (GfRotation(q)), as a unit quaternion.
Quat gf_rotation(const Quat& q);

/// The exact spherical interpolation from q0 to q1 the shorter way round (what glTF's linear
/// rotation channel and the key planner assume), a unit quaternion.
Quat exact_slerp(double alpha, const Quat& q0, const Quat& q1);

/// The largest angle, at 1/4, 1/2 and 3/4 of the way, between what a USD reader makes of the
/// orient samples q0 and q1 (gf_rotation of gf_slerp) and their exact slerp [rad].
double orient_deviation(const Quat& q0, const Quat& q1);

}  // namespace scriptmotion::usd
