#pragma once
// The timing step of build_motion(): the `timing` section checked and turned into a Timing.
// Throws SpecError through source.fail(); appends warnings.

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/timing/timing.hpp>

#include <string>

namespace scriptmotion {

/// The timing as a velocity curve (t, s) in path units, checked: t'(v) > 0 on every piece,
/// s within [0, length] unless the path is closed, the rules of `through` and `repeat`;
/// reversals and repeats that join with a jump are warnings. through_key names the (t, s)
/// keys of a `through` timing in messages: "timing.through", or "keys" for the keys form.
Timing build_timing(const TimingSpec& spec, double length, bool closed_path, const SourceMap& source,
                    Diagnostics& warnings, const std::string& through_key = "timing.through");

/// The velocity curve of a solved timing.bspline with one cycle (timing.fastest's, built from
/// its points and knots already), checked as build_timing() checks that timing: the same Timing
/// and warnings, less the knots' (the solver's own, whose multiplicities build_motion() omits).
Timing checked_timing(PiecewisePolynomial<2> curve, double length, bool closed_path, const SourceMap& source,
                      Diagnostics& warnings);

}  // namespace scriptmotion
