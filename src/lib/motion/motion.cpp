#include <scriptmotion/motion/motion.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace scriptmotion {
namespace {

Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

Motion Motion::first_cycle() const {
    Motion one = *this;
    one.timing_ = Timing(timing_.curve(), 1);
    return one;
}

State Motion::at(double t) const {
    SampleHint hint;
    return at(t, hint);
}

State Motion::at(double t, SampleHint& hint) const {
    const bool at_end = t >= end_time();
    const TimingJet timing = timing_.at(t, hint.timing, at_end);
    // The limit from the right in t is the limit from the left in s where s decreases.
    const bool left = (timing.speed < 0) != at_end;
    double s = timing.distance;
    if (closed_path_) {
        // Round a closed path: s modulo the length, the seam seen from the side the body comes from.
        const double length = arc_length_.length();
        if (timing.cycle > 0) {
            // After k cycles the rounding of s = s_cycle + k A is that of k A, which grows with
            // k: reduce k (A mod L) instead, exactly (its product by a two-product, fmod is
            // exact), so that the error stays at that of s_cycle (a whole lap: exactly 0).
            const double k = timing.cycle, product = k * cycle_advance_modulo_;
            s = std::fmod(product, length) + std::fma(k, cycle_advance_modulo_, -product) + timing.cycle_distance;
        }
        s = std::fmod(s, length);
        if (s < 0) s += length;
        if (left && s == 0) s = length;
    }
    const PathLocation where = arc_length_.locate(s, hint.arc_length, left);
    const auto& piece = arc_length_.path().pieces[where.piece];
    // C''' only where it is used: dK/ds of follow_path, and the tangent at a stop of the path.
    const bool follow_path = rotation_.needs_curvature_derivative();
    // (a cubic, the common case, inline: its jet then stays in registers)
    const auto jet = follow_path          ? piece.jet<3>(where.x)
                     : piece.degree == 3 ? piece.jet_of_degree<3, 2>(where.x)
                                         : piece.jet<2>(where.x);

    const Vec3 d1 = vec(jet.d1), d2 = vec(jet.d2);
    const double speed_squared = dot(d1, d1);
    Vec3 tangent, curvature, curvature_derivative;  // T, K = dT/ds and dK/ds
    // Below these |C'|^2 the body is at a stop of the parameterisation as far as a double can
    // tell: 1/|C'|^2 (and with follow_path 1/|C'|^3) would overflow, so the limits below are
    // taken instead (build_motion keeps every piece's |C'| above them except near a stop).
    if (speed_squared >= (follow_path ? 1e-200 : std::numeric_limits<double>::min())) {
        // K = (C'' - T (C''.T)) / |C'|^2 = (C'' - C' g) / |C'|^2, g = C'.C''/|C'|^2: written
        // so that the square root and the one division run side by side instead of in turn.
        const double n = std::sqrt(speed_squared), r2 = 1 / speed_squared, g = dot(d1, d2) * r2;
        tangent = d1 * (n * r2);  // 1/n = n/n^2
        curvature = (d2 - d1 * g) * r2;
        if (follow_path) {
            // dK/ds = C'''U'^3 + 3C''U'U'' + C'U''' (math.md 1.1) in the piece's own x, with
            // n = |C'|: [C''' - 3g C'' + T (4g^2 n^2 - |C''|^2 - C'.C''') / n] / n^3.
            const Vec3 d3 = vec(jet.d3);
            curvature_derivative =
                (d3 - d2 * (3 * g) + tangent * ((4 * g * g * speed_squared - dot(d2, d2) - dot(d1, d3)) / n)) *
                (r2 / n);
        }
    } else {
        // A stop of the parameterisation: the tangent is the limit of the first nonzero derivative.
        const Vec3 d3 = vec(piece.jet<3>(where.x).d3);
        const Vec3 limit = dot(d2, d2) > 0 ? d2 : d3;
        const double n = norm(limit);
        tangent = n > 0 ? limit / n : Vec3{1, 0, 0};
    }
    // At a stop of the parameterisation (C' = 0) K and dK/ds are taken as 0, as for a straight piece.
    const RotationState rotation = rotation_.at(
        {t, start_time(), end_time(), at_end, tangent, curvature, curvature_derivative, timing.speed, timing.acceleration});
    // The state is written once, after every call: then its stores are not made twice.
    State state;
    state.time = t;
    state.position = vec(jet.value);
    state.velocity = tangent * timing.speed;
    state.acceleration = tangent * timing.acceleration + curvature * (timing.speed * timing.speed);
    state.orientation = rotation.orientation;
    state.angular_velocity = rotation.angular_velocity;
    state.angular_acceleration = rotation.angular_acceleration;
    state.distance = timing.distance;
    state.path_parameter = piece.parameter(where.x);
    return state;
}

}  // namespace scriptmotion
