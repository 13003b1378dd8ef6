#pragma once
// `timing: {fastest: ...}`: the shortest timing for which every given limit holds at every
// instant (scriptmotion-spec(5) TIMING). build_motion() solves it; plan_fastest() gives the
// solved timing as the explicit velocity spline that `scriptmotion plan` writes.

#include <scriptmotion/spec/spec.hpp>

#include <string>
#include <vector>

namespace scriptmotion {

/// The largest value one limit reaches over the solved timing, in continuous time.
struct FastestMaximum {
    std::string key;     ///< the limit's key, e.g. "max_speed", "axis_acceleration[2]"
    double limit = 0;    ///< its value
    double value = 0;    ///< the maximum found
    double time = 0;     ///< where [T]
};

/// A solved fastest timing.
struct FastestPlan {
    TimingSpec timing;                    ///< form bspline: degree 2 (3 with max_jerk), explicit knots, (t, s) points
    double duration = 0;                  ///< [T]
    std::string method;                   ///< how it was solved, for comments
    std::vector<FastestMaximum> maxima;   ///< each given limit's maximum (the certificate)
};

/// The solved timing of a single-body spec whose timing is `fastest`. Throws SpecError for
/// every problem build_motion() would report.
FastestPlan plan_fastest(const Spec& spec);

}  // namespace scriptmotion
