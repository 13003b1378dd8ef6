#include <scriptmotion/motion/motion.hpp>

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

// The path at the locations of a block of samples, a column per component: C, the unit
// tangent T, K = dT/ds and, with follow_path, dK/ds (and the derivatives in x they come from).
template <std::size_t N>
struct PathFrames {
    double position[3][N], tangent[3][N], curvature[3][N], curvature_derivative[3][N];
    double d1[3][N], d2[3][N], d3[3][N], speed_squared[N], speed[N], d1_d2[N];
};

template <std::size_t N>
Vec3 column(const double (&c)[3][N], std::size_t i) {
    return {c[0][i], c[1][i], c[2][i]};
}
template <std::size_t N>
void set_column(double (&c)[3][N], std::size_t i, const Vec3& v) {
    c[0][i] = v.x;
    c[1][i] = v.y;
    c[2][i] = v.z;
}

// Fills samples [first, last) of `frames`, all on `piece` (of degree D, or of degree 1 for
// D = 1 and any degree jet() takes as 1), at local x[i]. Loops without branches, which the
// compiler vectorises, and the square roots in a loop of their own (std::sqrt sets errno, a
// branch); then the rare exact end values and stops of the parameterisation one by one.
// at() calls it for one sample: one definition of the frame, so the batch has at()'s bits.
template <int D, bool CurvatureDerivative, std::size_t N>
[[gnu::always_inline]] inline void fill_path_frames_of_degree(const PolynomialPiece<3>& piece, const double* x,
                                                              std::size_t first, std::size_t last, PathFrames<N>& f) {
    // C''' only where it is used: dK/ds of follow_path, and the tangent at a stop of the path.
    constexpr int kOrder = CurvatureDerivative ? 3 : 2;
    for (std::size_t i = first; i < last; ++i) {
        const auto jet = piece.template sums_of_degree<D, kOrder>(x[i]);
        const Vec3 d1 = vec(jet.d1), d2 = vec(jet.d2);
        set_column(f.position, i, vec(jet.value));
        set_column(f.d1, i, d1);
        set_column(f.d2, i, d2);
        if constexpr (CurvatureDerivative) set_column(f.d3, i, vec(jet.d3));
        f.speed_squared[i] = dot(d1, d1);
        f.d1_d2[i] = dot(d1, d2);
    }
    for (std::size_t i = first; i < last; ++i) f.speed[i] = std::sqrt(f.speed_squared[i]);
    for (std::size_t i = first; i < last; ++i) {
        // K = (C'' - T (C''.T)) / |C'|^2 = (C'' - C' g) / |C'|^2, g = C'.C''/|C'|^2: written
        // so that the square root and the one division run side by side instead of in turn.
        const Vec3 d1 = column(f.d1, i), d2 = column(f.d2, i);
        const double speed_squared = f.speed_squared[i], n = f.speed[i];
        const double r2 = 1 / speed_squared, g = f.d1_d2[i] * r2;
        const Vec3 tangent = d1 * (n * r2);  // 1/n = n/n^2
        set_column(f.tangent, i, tangent);
        set_column(f.curvature, i, (d2 - d1 * g) * r2);
        if constexpr (CurvatureDerivative) {
            // dK/ds = C'''U'^3 + 3C''U'U'' + C'U''' (math.md 1.1) in the piece's own x, with
            // n = |C'|: [C''' - 3g C'' + T (4g^2 n^2 - |C''|^2 - C'.C''') / n] / n^3.
            const Vec3 d3 = column(f.d3, i);
            set_column(f.curvature_derivative, i,
                       (d3 - d2 * (3 * g) + tangent * ((4 * g * g * speed_squared - dot(d2, d2) - dot(d1, d3)) / n)) *
                           (r2 / n));
        } else {
            set_column(f.curvature_derivative, i, {});
        }
    }
    // Below these |C'|^2 the body is at a stop of the parameterisation as far as a double can
    // tell: 1/|C'|^2 (and with follow_path 1/|C'|^3) would overflow, so the limits below are
    // taken instead (build_motion keeps every piece's |C'| above them except near a stop).
    constexpr double kSmallest = CurvatureDerivative ? 1e-200 : std::numeric_limits<double>::min();
    for (std::size_t i = first; i < last; ++i) {
        if (piece.has_end_value && x[i] == 1) set_column(f.position, i, vec(piece.end_value));  // as jet() does
        if (f.speed_squared[i] >= kSmallest) continue;
        // A stop of the parameterisation: the tangent is the limit of the first nonzero
        // derivative; K and dK/ds are taken as 0 there, as for a straight piece.
        const Vec3 d2 = column(f.d2, i), d3 = vec(piece.template sums_of_degree<D, 3>(x[i]).d3);
        const Vec3 limit = dot(d2, d2) > 0 ? d2 : d3;
        const double n = norm(limit);
        set_column(f.tangent, i, n > 0 ? limit / n : Vec3{1, 0, 0});
        set_column(f.curvature, i, {});
        set_column(f.curvature_derivative, i, {});
    }
}

// fill_path_frames_of_degree() for the piece's degree (jet()'s choice of its unrolled loop).
template <bool CurvatureDerivative, std::size_t N>
[[gnu::always_inline]] inline void fill_path_frames(const PolynomialPiece<3>& piece, const double* x, std::size_t first,
                                                    std::size_t last, PathFrames<N>& frames) {
    switch (piece.degree) {
        case 2: return fill_path_frames_of_degree<2, CurvatureDerivative>(piece, x, first, last, frames);
        case 3: return fill_path_frames_of_degree<3, CurvatureDerivative>(piece, x, first, last, frames);
        case 4: return fill_path_frames_of_degree<4, CurvatureDerivative>(piece, x, first, last, frames);
        case 5: return fill_path_frames_of_degree<5, CurvatureDerivative>(piece, x, first, last, frames);
        default: return fill_path_frames_of_degree<1, CurvatureDerivative>(piece, x, first, last, frames);
    }
}

// The state from its parts: written once, after every call, so that its stores are not made twice.
template <std::size_t N>
[[gnu::always_inline]] inline void compose(double t, const TimingJet& timing, const PathFrames<N>& frames, std::size_t i,
                                           const RotationState& rotation, double path_parameter, State& state) {
    const Vec3 tangent = column(frames.tangent, i);
    state.time = t;
    state.position = column(frames.position, i);
    state.velocity = tangent * timing.speed;
    state.acceleration = tangent * timing.acceleration + column(frames.curvature, i) * (timing.speed * timing.speed);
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
    PathFrames<1> frames;
    if (rotation_.needs_curvature_derivative()) {
        fill_path_frames<true>(piece, &where.x, 0, 1, frames);
    } else {
        fill_path_frames<false>(piece, &where.x, 0, 1, frames);
    }
    const RotationState rotation =
        rotation_.at({t, start_time(), end_time(), at_end, column(frames.tangent, 0), column(frames.curvature, 0),
                      column(frames.curvature_derivative, 0), timing.speed, timing.acceleration});
    State state;
    compose(t, timing, frames, 0, rotation, piece.parameter(where.x), state);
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

// at() a block of samples at a time, stage by stage: the samples of a stage do not depend on
// one another, so the processor overlaps them, where at() waits for each sample's chain of
// dependent steps in turn. The same functions on the same values as at(): the same bits.
template <class Form>
void Motion::sample_form(const Form& form, std::span<const double> times, std::span<State> out, SampleHint& hint) const {
    constexpr bool follow_path = std::is_same_v<Form, FollowPathFrame>;
    constexpr std::size_t kBlock = 64;
    TimingJet timing[kBlock];
    Travel travel[kBlock];
    std::size_t piece[kBlock];
    double x[kBlock];
    PathFrames<kBlock> frames;
    const auto& pieces = arc_length_.path().pieces;
    for (std::size_t first = 0; first < times.size(); first += kBlock) {
        const std::size_t n = std::min(kBlock, times.size() - first);
        const double* t = times.data() + first;
        timing_.at_each({t, n}, {timing, n}, hint.timing);
        for (std::size_t i = 0; i < n; ++i) travel[i] = this->travel(timing[i], t[i] >= end_time());
        for (std::size_t i = 0; i < n; ++i) {
            const PathLocation where = arc_length_.locate(travel[i].s, hint.arc_length, travel[i].left);
            piece[i] = where.piece;
            x[i] = where.x;
        }
        // A run of samples on one piece at a time (in order, runs are long).
        for (std::size_t i = 0, j = 0; i < n; i = j) {
            while (++j < n && piece[j] == piece[i]) {}
            fill_path_frames<follow_path>(pieces[piece[i]], x, i, j, frames);
        }
        for (std::size_t i = 0; i < n; ++i) {
            const RotationState rotation =
                Rotation::form_at(form, {t[i], start_time(), end_time(), t[i] >= end_time(), column(frames.tangent, i),
                                         column(frames.curvature, i), column(frames.curvature_derivative, i),
                                         timing[i].speed, timing[i].acceleration});
            compose(t[i], timing[i], frames, i, rotation, pieces[piece[i]].parameter(x[i]), out[first + i]);
        }
    }
}

}  // namespace scriptmotion
