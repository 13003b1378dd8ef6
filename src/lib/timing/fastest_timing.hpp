#pragma once
// The `timing.fastest` step of build_motion(): the limits checked, the fastest timing solved
// along the built path, certified in continuous time, and returned as an ordinary
// `timing.bspline` (degree 2, or 3 with max_jerk; explicit knots) that build_timing()
// turns into the runtime Timing as it does a user's (scriptmotion-spec(5) TIMING).

#include <scriptmotion/curve/arclength.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/timing/fastest.hpp>

namespace scriptmotion {

/// The solved timing of spec (form fastest) along the path of arc_length, with its report.
/// Throws SpecError through source.fail() for a bad or infeasible request.
FastestPlan solve_fastest(const TimingSpec& spec, const ArcLength& arc_length, bool closed_path,
                          const RotationSpec& rotation, const SourceMap& source);

}  // namespace scriptmotion
