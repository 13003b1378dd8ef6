#pragma once
// The time-optimal jerk-limited motion along a straight line (one axis): from speed v0 to vf
// over the distance L with |s'| <= V, |s''| <= A, |s'''| <= J and s'' = 0 at both ends, the
// speed rising monotonically to a peak vp and falling monotonically to vf (the double-S
// profile, up to seven constant-jerk phases).

#include <string>
#include <vector>

namespace scriptmotion {

/// One phase of constant jerk.
struct JerkPhase {
    double duration = 0;  ///< [T]
    double jerk = 0;      ///< s''' [L/T^3]
};

/// A double-S profile, or why there is none in the family.
struct DoubleS {
    std::vector<JerkPhase> phases;  ///< the phases longer than zero, in order
    double duration = 0;            ///< their sum [T]
    double peak_speed = 0;          ///< vp [L/T]
    std::string refused;            ///< empty, or why the family holds no profile
};

/// The time to change the speed by dv >= 0 from s'' = 0 to s'' = 0: dv/A + A/J when
/// dv >= A^2/J, else 2 sqrt(dv/J).
double speed_change_time(double dv, double A, double J);

/// The fastest profile of the family; vp is found by bisection on the distance covered (which
/// grows with vp) to the last bit.
DoubleS double_s(double L, double v0, double vf, double V, double A, double J);

}  // namespace scriptmotion
