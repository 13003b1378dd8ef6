#pragma once
// The build-time check of a look_at rotation over a whole time range (scriptmotion-spec(5)
// ROTATION, look_at): a target at the body's position, or an aim parallel to up, leaves the
// frame undefined and is refused with the first time it happens. Between samples the check
// proves clearance from a bound on the relative acceleration, and refines where it cannot.

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/math.hpp>
#include <scriptmotion/rotation/look_at.hpp>
#include <scriptmotion/spec/source_map.hpp>

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace scriptmotion {

/// Where the body and its target are at one time (world frame), and how the aim d = target -
/// position changes.
struct AimGeometry {
    Vec3 position;      ///< the body [L]
    Vec3 target;        ///< what it looks at [L]
    Vec3 velocity;      ///< d' = target velocity - body velocity [L/T]
    Vec3 acceleration;  ///< d'' [L/T^2]
};

/// What the check proved over the whole range, with a certified acceleration bound: lower
/// bounds on |d| and on the sine of the aim's angle to up.
struct LookAtClearance {
    double distance = 0;  ///< [L]
    double sine = 0;
};

/// The most intervals the check splits one range into before it refuses as undecided.
inline constexpr std::size_t kLookAtCheckBudget = 1 << 18;

/// Samples `geometry` over [t0, t1] (every interval between consecutive breakpoints cut into
/// pieces, `samples` pieces or more in all, at most 16 times that), then proves each interval
/// clear: |d(t)| >= |d(a) + d'(a)(t - a)| - A (t - a)^2 / 2 from each end of the interval, with A
/// = acceleration_bound (a bound on |d''| over the range; when none, 4 times the largest |d''|
/// at the interval's ends and middle, an estimate), and the same for d's part across up; an
/// interval not proven clear is halved (to 2^-60 of its length, at most kLookAtCheckBudget
/// splits in all). Throws SpecError at `key` for the first time |d| <= 1e-9 times the scene's
/// size (the largest |position|, |target| sampled) or the aim within 1e-6 rad of +-up, and when
/// an interval can be neither proven clear nor refused; within 5 degrees of +-up it appends a
/// warning. Returns the clearance proven when acceleration_bound is given (and finite).
std::optional<LookAtClearance> check_look_at(const LookAtFrame& frame, const std::function<AimGeometry(double)>& geometry, double t0, double t1,
                   std::span<const double> breakpoints, std::size_t samples, std::optional<double> acceleration_bound,
                   const SourceMap& source, const std::string& key, std::vector<Diagnostic>& warnings);

}  // namespace scriptmotion
