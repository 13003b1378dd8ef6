#include <scriptmotion/motion.hpp>

#include <cmath>

namespace scriptmotion {
namespace {

Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

State Motion::at(double t) const {
    SampleHint hint;
    return at(t, hint);
}

State Motion::at(double t, SampleHint& hint) const {
    State state;
    state.time = t;
    const bool at_end = t >= end_time();
    const TimingJet timing = timing_.at(t, hint.timing, at_end);
    // The limit from the right in t is the limit from the left in s where s decreases.
    const bool left = (timing.speed < 0) != at_end;
    const PathLocation where = arc_length_.locate(timing.distance, hint.arc_length, left);
    const auto& piece = arc_length_.path().pieces[where.piece];
    const auto jet = piece.jet(where.x);

    const Vec3 d1 = vec(jet.d1), d2 = vec(jet.d2);
    const double speed_squared = dot(d1, d1);
    Vec3 tangent, curvature;  // T and K = dT/ds
    if (speed_squared > 0) {
        tangent = d1 / std::sqrt(speed_squared);
        curvature = (d2 - tangent * dot(d2, tangent)) / speed_squared;
    } else {
        // A stop of the parameterisation: the tangent is the limit of the first nonzero derivative.
        const Vec3 d3 = vec(jet.d3);
        const Vec3 limit = dot(d2, d2) > 0 ? d2 : d3;
        const double n = norm(limit);
        tangent = n > 0 ? limit / n : Vec3{1, 0, 0};
    }
    state.position = vec(jet.value);
    state.velocity = tangent * timing.speed;
    state.acceleration = tangent * timing.acceleration + curvature * (timing.speed * timing.speed);
    state.orientation = fixed_orientation_;
    state.distance = timing.distance;
    state.path_parameter = piece.parameter(where.x);
    return state;
}

}  // namespace scriptmotion
