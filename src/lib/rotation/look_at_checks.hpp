#pragma once
// The build-time check of a look_at rotation over a whole time range (scriptmotion-spec(5)
// ROTATION, look_at): a target at the body's position, or an aim parallel to up,
// leaves the frame undefined and is refused with the first time it happens.

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/math.hpp>
#include <scriptmotion/rotation/look_at.hpp>
#include <scriptmotion/spec/source_map.hpp>

#include <functional>
#include <span>
#include <string>
#include <vector>

namespace scriptmotion {

/// Where the body and its target are at one time (world frame).
struct AimGeometry {
    Vec3 position;  ///< the body [L]
    Vec3 target;    ///< what it looks at [L]
};

/// Samples `geometry` over [t0, t1] (every interval between consecutive breakpoints cut into
/// pieces, `samples` pieces or more in all, at most 16 times that), refines the 8 smallest
/// sampled local minima of |d| and of sin(angle(d, up)) by golden-section search, and throws SpecError at `key` for the
/// first time |d| <= 1e-9 times the scene's size (the largest |position|, |target| seen) or
/// the aim comes within 1e-6 rad of +-up; within 5 degrees of +-up it appends a warning.
void check_look_at(const LookAtFrame& frame, const std::function<AimGeometry(double)>& geometry, double t0, double t1,
                   std::span<const double> breakpoints, std::size_t samples, const SourceMap& source, const std::string& key,
                   std::vector<Diagnostic>& warnings);

}  // namespace scriptmotion
