#pragma once
// max_jerk on a curved path (scriptmotion-spec(5) TIMING, "With max_jerk"): the certified
// no-jerk optimum smoothed by a box of each width of a fixed list (a C2 piecewise cubic), each
// candidate certified once and time-scaled into the limits; the shortest is the answer.

#include "timing/fastest_limits.hpp"

#include <scriptmotion/curve/arclength.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/timing/fastest.hpp>

#include <vector>

namespace scriptmotion {

/// The largest value / limit of a timing's speeds and accelerations, and its largest |j| [L/T^3],
/// at samples: lower bounds of the proven ones.
struct SampledRatios {
    double speed_ratio = 0, acceleration_ratio = 0, jerk = 0;
};

/// One candidate of the family (its timing: candidate_timing()), sampled ratios and (once
/// certified) proven ones.
struct JerkCandidate {
    double width = 0;         ///< of the box [T]
    double end = 0;           ///< its end time before scaling [T]
    double speed_ratio = 0;   ///< proven bound / limit, speed and axis speeds
    double acceleration_ratio = 0;
    double jerk = 0;          ///< proven bound of |j| [L/T^3]
    SampledRatios sampled;    ///< at the ends and middle of each piece
    bool certified = false;   ///< the proven ratios are set
};

/// The candidates (sampled, not yet certified) for a certified rest-to-rest no-jerk timing `base` (degree 2, Greville, simple
/// knots) of the path: independent of max_jerk, so the solve's duration cannot grow with it.
std::vector<JerkCandidate> jerk_candidates(const TimingSpec& base, const FastestLimits& limits, const ArcLength& arc_length);

/// The candidate of a width: degree 3, triple knots, from the base's start at rest to the path's end at rest.
TimingSpec candidate_timing(const TimingSpec& base, double width, double length);

/// Sets the proven ratios of c (certify_fastest() of its timing).
void certify_candidate(JerkCandidate& c, const TimingSpec& base, const FastestLimits& limits, const ArcLength& arc_length);

/// The solved timing of spec on a curved path with max_jerk (rest to rest; else an error at
/// start_speed or end_speed): the no-jerk optimum by solve_fastest(), then the candidate whose
/// scaled duration is the shortest, certified again within 1e-12 of every limit.
FastestPlan solve_curved_jerk(const TimingSpec& spec, const ArcLength& arc_length, bool closed_path, const RotationSpec& rotation,
                              const SourceMap& source, const FastestLimits& limits);

/// The smallest double y with y * y * y >= x in floating point (x >= 0): non-decreasing in x,
/// unlike a cube root that may round either way.
double cube_root_above(double x);

}  // namespace scriptmotion
