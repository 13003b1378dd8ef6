#include <scriptmotion/motion/motion.hpp>

#include "curve/piecewise_eval.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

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

struct Motion::Travel {
    double s = 0;       // the arc length on the path (a closed path's modulo its length)
    bool left = false;  // the limit from the left in s
};

[[gnu::always_inline]] inline Motion::Travel Motion::travel(const TimingJet& timing, bool at_end) const {
    Travel out;
    // The limit from the right in t is the limit from the left in s where s decreases.
    out.left = (timing.speed < 0) != at_end;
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
        if (out.left && s == 0) s = length;
    }
    out.s = s;
    return out;
}

namespace {

// The path at one location: C, the unit tangent T, K = dT/ds and, when CurvatureDerivative
// (follow_path), dK/ds.
struct PathFrame {
    Vec3 position, tangent, curvature, curvature_derivative;
};

// path_frame() on a piece of degree D (or of degree 1 for D = 1 and any degree jet() takes
// as 1). The common case first, without a branch; then the rare ones, the exact end value
// and a stop of the parameterisation, correct it: the loop of sample() then runs without
// mispredictions and overlaps its samples best (measured: a fifth faster than with the
// common case inside the branch).
template <int D, bool CurvatureDerivative>
[[gnu::always_inline]] inline PathFrame path_frame_of_degree(const PolynomialPiece<3>& piece, double x) {
    // C''' only where it is used: dK/ds of follow_path, and the tangent at a stop of the path.
    const auto jet = piece.template sums_of_degree<D, CurvatureDerivative ? 3 : 2>(x);
    const Vec3 d1 = vec(jet.d1), d2 = vec(jet.d2);
    const double speed_squared = dot(d1, d1);
    PathFrame frame;
    frame.position = vec(jet.value);
    // K = (C'' - T (C''.T)) / |C'|^2 = (C'' - C' g) / |C'|^2, g = C'.C''/|C'|^2: written so
    // that the square root and the one division run side by side instead of in turn.
    const double n = std::sqrt(speed_squared), r2 = 1 / speed_squared, g = dot(d1, d2) * r2;
    frame.tangent = d1 * (n * r2);  // 1/n = n/n^2
    frame.curvature = (d2 - d1 * g) * r2;
    if constexpr (CurvatureDerivative) {
        // dK/ds = C'''U'^3 + 3C''U'U'' + C'U''' in the piece's own x, with
        // n = |C'|: [C''' - 3g C'' + T (4g^2 n^2 - |C''|^2 - C'.C''') / n] / n^3.
        const Vec3 d3 = vec(jet.d3);
        frame.curvature_derivative =
            (d3 - d2 * (3 * g) + frame.tangent * ((4 * g * g * speed_squared - dot(d2, d2) - dot(d1, d3)) / n)) * (r2 / n);
    }
    if (piece.has_end_value && x == 1) frame.position = vec(piece.end_value);  // as jet() does
    // Below these |C'|^2 the body is at a stop of the parameterisation as far as a double can
    // tell: 1/|C'|^2 (and with follow_path 1/|C'|^3) would overflow, so the limits below are
    // taken instead (build_motion keeps every piece's |C'| above them except near a stop).
    if (!(speed_squared >= (CurvatureDerivative ? 1e-200 : std::numeric_limits<double>::min()))) {
        // A stop of the parameterisation: the tangent is the limit of the first nonzero
        // derivative; K and dK/ds are taken as 0 there, as for a straight piece.
        const Vec3 d3 = vec(piece.template sums_of_degree<D, 3>(x).d3);
        const Vec3 limit = dot(d2, d2) > 0 ? d2 : d3;
        const double norm_of_limit = norm(limit);
        frame.tangent = norm_of_limit > 0 ? limit / norm_of_limit : Vec3{1, 0, 0};
        frame.curvature = {};
        frame.curvature_derivative = {};
    }
    return frame;
}

// path_frame_of_degree() for the piece's degree (jet()'s choice of its unrolled loop).
template <bool CurvatureDerivative>
[[gnu::always_inline]] inline PathFrame path_frame(const PolynomialPiece<3>& piece, double x) {
    switch (piece.degree) {
        case 2: return path_frame_of_degree<2, CurvatureDerivative>(piece, x);
        case 3: return path_frame_of_degree<3, CurvatureDerivative>(piece, x);
        case 4: return path_frame_of_degree<4, CurvatureDerivative>(piece, x);
        case 5: return path_frame_of_degree<5, CurvatureDerivative>(piece, x);
        default: return path_frame_of_degree<1, CurvatureDerivative>(piece, x);
    }
}

// The state from its parts, written in place: copying a State built elsewhere reads it in
// wider pieces than it was written in, which the processor cannot forward from its stores.
[[gnu::always_inline]] inline void compose(double t, const TimingJet& timing, const PathFrame& frame,
                                           const RotationState& rotation, double path_parameter, State& state) {
    state.time = t;
    state.position = frame.position;
    state.velocity = frame.tangent * timing.speed;
    state.acceleration = frame.tangent * timing.acceleration + frame.curvature * (timing.speed * timing.speed);
    state.orientation = rotation.orientation;
    state.angular_velocity = rotation.angular_velocity;
    state.angular_acceleration = rotation.angular_acceleration;
    state.distance = timing.distance;
    state.path_parameter = path_parameter;
}

}  // namespace

State Motion::at(double t, SampleHint& hint) const {
    const bool at_end = t >= end_time();
    const TimingJet timing = timing_.at(t, hint.timing, at_end);
    const Travel travel = this->travel(timing, at_end);
    const PathLocation where = arc_length_.locate(travel.s, hint.arc_length, travel.left);
    const auto& piece = arc_length_.path().pieces[where.piece];
    const PathFrame frame = rotation_.needs_curvature_derivative() ? path_frame<true>(piece, where.x)
                                                                   : path_frame<false>(piece, where.x);
    const RotationState rotation = rotation_.at({t, start_time(), end_time(), at_end, frame.tangent, frame.curvature,
                                                 frame.curvature_derivative, timing.speed, timing.acceleration, frame.position});
    State state;
    compose(t, timing, frame, rotation, piece.parameter(where.x), state);
    return state;
}

void Motion::sample(std::span<const double> times, std::span<State> out) const {
    SampleHint hint;
    sample(times, out, hint);
}

void Motion::sample(std::span<const double> times, std::span<State> out, SampleHint& hint) const {
    if (times.size() != out.size()) {
        throw std::invalid_argument("Motion::sample: " + std::to_string(times.size()) + " times but room for " +
                                    std::to_string(out.size()) + " states");
    }
    std::visit([&](const auto& form) { sample_form(form, times, out, hint); }, rotation_.form());
}

// at() a block of samples at a time, a step of each at a time: the timing of the block, the
// inverse arc length of the block, then the rest. The samples of a step do not depend on one
// another, so the processor overlaps them, where at() waits for each sample's chain of
// dependent steps in turn; the rotation's form is chosen once, not per sample. The same
// functions on the same values as at(): the same bits. (The path's frame is computed sample by
// sample on purpose: a vectorised loop over samples needs its intermediate values stored,
// and those stores cost more than the vectors save.)
template <class Form>
void Motion::sample_form(const Form& form, std::span<const double> times, std::span<State> out, SampleHint& hint) const {
    constexpr bool follow_path = std::is_same_v<Form, FollowPathFrame>;
    constexpr std::size_t kBlock = 64;
    TimingJet timing[kBlock];
    Travel travel[kBlock];
    PathLocation where[kBlock];
    const auto& pieces = arc_length_.path().pieces;
    for (std::size_t first = 0; first < times.size(); first += kBlock) {
        const std::size_t n = std::min(kBlock, times.size() - first);
        const double* t = times.data() + first;
        timing_.at_each({t, n}, {timing, n}, hint.timing);
        for (std::size_t i = 0; i < n; ++i) travel[i] = this->travel(timing[i], t[i] >= end_time());
        for (std::size_t i = 0; i < n; ++i) where[i] = arc_length_.locate(travel[i].s, hint.arc_length, travel[i].left);
        for (std::size_t i = 0; i < n; ++i) {
            const auto& piece = pieces[where[i].piece];
            const PathFrame frame = path_frame<follow_path>(piece, where[i].x);
            const RotationState rotation =
                Rotation::form_at(form, {t[i], start_time(), end_time(), t[i] >= end_time(), frame.tangent, frame.curvature,
                                         frame.curvature_derivative, timing[i].speed, timing[i].acceleration, frame.position});
            compose(t[i], timing[i], frame, rotation, piece.parameter(where[i].x), out[first + i]);
        }
    }
}

}  // namespace scriptmotion
