#pragma once
// The certificate of a fastest timing: each given limit's maximum over continuous time along
// the built timing and path (scriptmotion-spec(5) TIMING, "Certificate").

#include "timing/fastest_limits.hpp"

#include <scriptmotion/curve/arclength.hpp>
#include <scriptmotion/timing/fastest.hpp>
#include <scriptmotion/timing/timing.hpp>

#include <vector>

namespace scriptmotion {

/// The largest value / limit of each kind of limit, and every limit's maximum.
struct FastestCertificate {
    double speed_ratio = 0;         ///< max_speed, axis_speed
    double acceleration_ratio = 0;  ///< max_acceleration, axis_acceleration
    double jerk_ratio = 0;          ///< max_jerk (|s'''|: straight paths only)
    std::vector<FastestMaximum> maxima;
};

/// The path at arc length s by arc length (T = C_s, K = C_ss), as Motion computes them.
PathGeometry path_geometry(const ArcLength& arc_length, double s, ArcLengthHint& hint, bool left = false);

/// The maxima of |v|, |v_i|, |a|, |a_i| and |s'''| over the timing: 5 samples on each of its
/// pieces (its ends one-sided, where s'' may jump), then every sampled local maximum within
/// 1e-3 of the largest sample refined by golden-section search to 1e-6 of its bracket.
FastestCertificate certify_fastest(const FastestLimits& limits, const Timing& timing, const ArcLength& arc_length);

}  // namespace scriptmotion
