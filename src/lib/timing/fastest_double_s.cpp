#include "timing/fastest_double_s.hpp"

#include <algorithm>
#include <cmath>

namespace scriptmotion {

double speed_change_time(double dv, double A, double J) {
    return dv * J >= A * A ? dv / A + A / J : 2 * std::sqrt(dv / J);
}

namespace {

// The distance covered changing speed from va to vb: the acceleration profile is symmetric, so
// the mean speed is (va + vb) / 2.
double change_distance(double va, double vb, double A, double J) {
    return (va + vb) / 2 * speed_change_time(std::abs(vb - va), A, J);
}

void add_change(std::vector<JerkPhase>& phases, double va, double vb, double A, double J) {
    const double dv = std::abs(vb - va), sign = vb >= va ? 1 : -1;
    if (!(dv > 0)) return;
    if (dv * J >= A * A) {
        phases.push_back({A / J, sign * J});
        phases.push_back({dv / A - A / J, 0});
        phases.push_back({A / J, -sign * J});
    } else {
        const double h = std::sqrt(dv / J);
        phases.push_back({h, sign * J});
        phases.push_back({h, -sign * J});
    }
}

}  // namespace

DoubleS double_s(double L, double v0, double vf, double V, double A, double J) {
    DoubleS out;
    const double low = std::max(v0, vf);
    const auto covered = [&](double vp) { return change_distance(v0, vp, A, J) + change_distance(vp, vf, A, J); };
    if (covered(low) > L) {
        out.refused = v0 > vf ? "the path is too short to slow from the start speed to the end speed within the "
                                "acceleration and jerk limits"
                              : "the path is too short to reach the end speed from the start speed within the "
                                "acceleration and jerk limits without first slowing down (a profile this form does "
                                "not offer)";
        return out;
    }
    double vp = V, cruise = 0;
    if (covered(V) <= L) {
        cruise = (L - covered(V)) / V;
    } else {
        double lo = low, hi = V;
        for (int k = 0; k < 2000; ++k) {
            const double mid = lo + (hi - lo) / 2;
            if (mid <= lo || mid >= hi) break;
            (covered(mid) <= L ? lo : hi) = mid;
        }
        vp = lo;
    }
    add_change(out.phases, v0, vp, A, J);
    if (cruise > 0) out.phases.push_back({cruise, 0});
    add_change(out.phases, vp, vf, A, J);
    std::erase_if(out.phases, [](const JerkPhase& p) { return !(p.duration > 0); });
    for (const JerkPhase& p : out.phases) out.duration += p.duration;
    out.peak_speed = vp;
    return out;
}

}  // namespace scriptmotion
