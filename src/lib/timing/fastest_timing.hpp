#pragma once
// The `timing.fastest` step of build_motion(): the limits checked, the fastest timing solved
// along the built path, certified in continuous time, and returned as an ordinary
// `timing.bspline` (degree 2, or 3 with max_jerk; explicit knots) that build_timing()
// turns into the runtime Timing as it does a user's (scriptmotion-spec(5) TIMING); build_motion()
// takes the solver's own curve of it instead, checked alike (checked_timing()).

#include <scriptmotion/curve/arclength.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/timing/fastest.hpp>
#include <scriptmotion/timing/timing.hpp>

namespace scriptmotion {

/// The solved timing of spec (form fastest) along the path of arc_length, with its report.
/// Throws SpecError through source.fail() for a bad or infeasible request. curve, if given,
/// receives the velocity curve the certificate took (the one build_timing() builds from the
/// returned timing, bit for bit), or stays empty where the solve of a curved path with
/// max_jerk does not keep it.
FastestPlan solve_fastest(const TimingSpec& spec, const ArcLength& arc_length, bool closed_path,
                          const RotationSpec& rotation, const SourceMap& source,
                          PiecewisePolynomial<2>* curve = nullptr);

/// The runtime Timing of a solved bspline timing, as build_timing() makes it, without its checks
/// (which build_motion() runs once on the result).
Timing runtime_timing(const TimingSpec& timing);

}  // namespace scriptmotion
