// The bounds on the rates the finished motion can reach (scriptmotion-spec(5), NUMERIC RANGE).

#include "motion/scale_bounds.hpp"
#include "curve/path_builder.hpp"
#include "curve/piece_polynomial.hpp"
#include "curve/polynomial.hpp"
#include "spec/numeric_range.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace scriptmotion {

namespace {

using Real = long double;  // the bounds below may lie far outside the range of a double

// Bounds of |p^(d)(x)| on [0, 1] for d = 1, 2, 3 from the magnitudes of the power-basis
// coefficients of one coordinate (or the Euclidean norms of vector coefficients):
// sum over k of k!/(k-d)! |c_k|.
std::array<Real, 4> derivative_bounds(const std::array<Real, kMaxDegree + 1>& c, int degree) {
    std::array<Real, 4> out{};
    for (int k = 1; k <= degree; ++k) {
        Real factor = 1;
        for (int d = 1; d <= 3 && d <= k; ++d) {
            factor *= k - d + 1;
            out[static_cast<std::size_t>(d)] += factor * c[static_cast<std::size_t>(k)];
        }
    }
    return out;
}

// The largest |p^(d)(x)| on [0, 1] for d = 0 .. 3: at an end or a root of p^(d+1), found
// exactly (curve/polynomial.hpp), in long double. Infinite when a coefficient is not finite.
std::array<Real, 4> largest_derivatives(PiecePolynomial p) {
    std::array<Real, 4> out{};
    bool finite = true;
    for (int k = 0; k <= p.degree; ++k) finite = finite && std::isfinite(p.c[static_cast<std::size_t>(k)]);
    for (std::size_t d = 0; d < out.size(); ++d) {
        const PiecePolynomial next = p.derivative();
        if (!finite) {
            out[d] = INFINITY;
        } else if (p.degree >= 0) {  // (the zero polynomial's is 0)
            const auto take = [&](double x) { out[d] = std::max(out[d], std::abs(static_cast<Real>(p(x)))); };
            for_each_root(next, take);
            take(0);
            take(1);
        }
        p = next;
    }
    return out;
}


// The timing's rates on one piece, from S' = s'/t', S'' = (s''t' - s't'')/t'^3 and
// S''' = (s'''t' - s't''')/t'^4 - 3t''(s''t' - s't'')/t'^5 (timing.hpp): each bounded by the
// largest |s^(d)| and |t^(d)| on the piece and its smallest t', all exact (so the bounds are
// the rates themselves where t is linear, as for constant_speed, ease_in_out and through).
struct TimingRates {
    Real distance = 0, speed = 0, acceleration = 0, jerk = 0;
};

TimingRates timing_rates(const PolynomialPiece<2>& piece) {
    const PiecePolynomial t = piece_coordinate(piece, 0), dt = t.derivative();
    const auto bt = largest_derivatives(t), bs = largest_derivatives(piece_coordinate(piece, 1));
    Real slowest = INFINITY;
    const auto take = [&](double x) { slowest = std::min(slowest, static_cast<Real>(dt(x))); };
    for_each_root(dt.derivative(), take);
    take(0);
    take(1);
    TimingRates out;
    const Real fastest = bt[1], r = 1 / slowest, cross = bs[2] * fastest + bs[1] * bt[2];
    out.distance = bs[0];
    out.speed = bs[1] * r;
    out.acceleration = cross * r * r * r;
    out.jerk = (bs[3] * fastest + bs[1] * bt[3]) * r * r * r * r + 3 * bt[2] * cross * r * r * r * r * r;
    return out;
}

// What the path's bends contribute: the largest curvature |K| = |C'' - T (C''.T)| / |C'|^2 and
// the largest |dK/ds| = |C''' - 3g C'' + T (4g^2 |C'|^2 - |C''|^2 - C'.C''') / |C'|| / |C'|^3
// with |g| = |C'.C''| / |C'|^2 <= |C''| / |C'| (motion.cpp), per piece with
// |C'| >= max(min |C'|, 1e-12 max |C'|): nearer a stop of the parameterisation than that the
// piece is straight, where K is 0.
struct PathBends {
    Real curvature = 0, curvature_derivative = 0;
};

PathBends path_bends(const PiecewisePolynomial<3>& path, const std::vector<PieceSpeeds>& speeds) {
    PathBends out;
    for (std::size_t i = 0; i < path.pieces.size(); ++i) {
        const auto& piece = path.pieces[i];
        std::array<Real, kMaxDegree + 1> c{};
        for (int k = 0; k <= piece.degree; ++k) {
            const Real x = piece.coefficients[k][0], y = piece.coefficients[k][1], z = piece.coefficients[k][2];
            c[static_cast<std::size_t>(k)] = std::sqrt(x * x + y * y + z * z);
        }
        const auto d = derivative_bounds(c, piece.degree);
        const Real largest = speeds[i].largest, n = std::max(speeds[i].smallest, 1e-12L * largest);
        if (!(n > 0)) continue;  // a piece of zero length, which the path skips
        out.curvature = std::max(out.curvature, d[2] / (n * n));
        out.curvature_derivative =
            std::max(out.curvature_derivative, (d[3] + (8 * d[2] * d[2] + largest * d[3]) / n) / (n * n * n));
    }
    return out;
}

// How near the tangent may come to the up direction where the follow_path frame is defined
// (check_follow_path refuses 1e-6 rad): the roll terms of its rates (follow_path.cpp) go as 1/sin of it.
constexpr Real kSmallestSine = 1e-6L;

// The largest |C(x)| of the path: each piece's sum of |c_k| over x in [0, 1].
Real path_reach(const PiecewisePolynomial<3>& path) {
    Real out = 0;
    for (const auto& piece : path.pieces) {
        Real sum = 0;
        for (int k = 0; k <= piece.degree; ++k) {
            const Real x = piece.coefficients[k][0], y = piece.coefficients[k][1], z = piece.coefficients[k][2];
            sum += std::sqrt(x * x + y * y + z * z);
        }
        out = std::max(out, sum);
    }
    return out;
}

// A lower bound on sin(angle(T, u)) along the path (u a unit vector): per piece the smallest
// |u x C'| (its square minimised exactly on [0, 1], less a bound on its rounding) over the
// largest |C'|; kSmallestSine, which check_follow_path keeps the path above, where that is
// no more.
Real smallest_sine(const PiecewisePolynomial<3>& path, const std::vector<PieceSpeeds>& speeds, const Vec3& u) {
    Real out = 1;
    for (std::size_t i = 0; i < path.pieces.size(); ++i) {
        const auto& piece = path.pieces[i];
        if (!(speeds[i].largest > 0)) continue;  // a piece of zero length, which the path skips
        Polynomial across[3];
        for (Polynomial& p : across) p.degree = piece.degree - 1;
        for (int k = 1; k <= piece.degree; ++k) {
            const auto& c = piece.coefficients[k];
            const Vec3 w = cross(u, Vec3{c[0], c[1], c[2]}) * double(k);
            across[0].c[static_cast<std::size_t>(k - 1)] = w.x;
            across[1].c[static_cast<std::size_t>(k - 1)] = w.y;
            across[2].c[static_cast<std::size_t>(k - 1)] = w.z;
        }
        const Polynomial square = across[0] * across[0] + across[1] * across[1] + across[2] * across[2];
        std::vector<double> where = real_roots(square.derivative(), 0, 1);
        where.push_back(0);
        where.push_back(1);
        Real least = INFINITY, size = 0;
        for (double x : where) least = std::min(least, static_cast<Real>(square(x)));
        for (int k = 0; k <= square.degree; ++k) size += std::abs(static_cast<Real>(square.c[static_cast<std::size_t>(k)]));
        least -= 1e-13L * size;
        out = std::min(out, least > 0 ? std::sqrt(least) / static_cast<Real>(speeds[i].largest) : 0);
    }
    return out > kSmallestSine ? out : kSmallestSine;  // (a NaN from a zero up too)
}


}  // namespace

double upward_bound(long double x) { return std::nextafter(static_cast<double>(x * (1 + 1e-12L)), HUGE_VAL); }

MotionBounds check_motion_rates(const PiecewisePolynomial<3>& path, const std::vector<PieceSpeeds>& speeds, const Timing& timing,
                        const std::optional<Vec3>& follow_path_up, const std::string& path_key, const std::string& timing_key,
                        const SourceMap& source) {
    TimingRates most;
    for (const auto& piece : timing.curve().pieces) {
        const TimingRates r = timing_rates(piece);
        most.distance = std::max(most.distance, r.distance);
        most.speed = std::max(most.speed, r.speed);
        most.acceleration = std::max(most.acceleration, r.acceleration);
        most.jerk = std::max(most.jerk, r.jerk);
    }
    const Real distance =
        most.distance + static_cast<Real>(timing.repeat() - 1) * std::abs(static_cast<Real>(timing.cycle_advance()));
    if (!(distance <= kLargestDistance)) {
        source.fail(timing_key, "the distance s along the path would reach " + magnitude_text(distance) +
                                    " length units, above the 1e300 that a double holds with room to spare; "
                                    "choose larger length units" + (timing.repeat() > 1 ? " or fewer cycles" : ""));
    }
    const std::string units = "; choose larger length units or smaller time units";
    const std::string squared = ", above the 1e150 whose square a double holds";
    if (!(most.speed <= kLargestRate)) {
        source.fail(timing_key, "the speed could reach " + magnitude_text(most.speed) + " length units per time unit" +
                                    squared + units);
    }
    const PathBends bends = path_bends(path, speeds);
    const Real centripetal = bends.curvature * most.speed * most.speed;
    if (!(most.acceleration + centripetal <= kLargestRate)) {
        source.fail(timing_key, "the acceleration could reach " + magnitude_text(most.acceleration + centripetal) +
                                    " length units per time unit squared (S'' up to " + magnitude_text(most.acceleration) +
                                    ", |K| S'^2 on the path's bends up to " + magnitude_text(centripetal) +
                                    ")" + squared + units);
    }
    if (!(most.jerk <= kLargestRate)) {
        source.fail(timing_key, "the jerk S''' could reach " + magnitude_text(most.jerk) +
                                    " length units per time unit cubed" + squared + units);
    }
    // Rounded up so that the doubles still bound the long double sums.
    MotionBounds out;
    out.acceleration = std::nextafter(static_cast<double>(most.acceleration + centripetal), HUGE_VAL);
    out.speed = upward_bound(most.speed);
    out.reach = upward_bound(path_reach(path));
    if (!follow_path_up) return out;
    for (const PieceSpeeds& piece : speeds) {
        // dK/ds takes 1/|C'|^3 (motion.cpp), which stays a normal double within these bounds.
        const bool large = !(piece.largest <= kLargestFollowPathSpeed);
        if (large || (piece.smallest > 0 && piece.smallest < kSmallestFollowPathSpeed)) {
            source.fail(path_key, "with rotation.follow_path the path's derivative |dC/dx| (x a piece's own variable "
                                  "in [0, 1]) must stay within [1e-100, 1e100] length units, since dK/ds takes "
                                  "1/|C'|^3, but it reaches " +
                                      magnitude_text(large ? piece.largest : piece.smallest) + "; choose " +
                                      (large ? "larger" : "smaller") + " length units");
        }
    }
    // The rates of follow_path.cpp with |u.T| <= 1, |u.(T x K)| <= |K| sigma and sigma >= kSmallestSine:
    // |Omega| <= k (1 + 1/sigma), |Omega'| <= K' + (2k^2 + K')/sigma + 2k^2/sigma^2.
    const Real k = bends.curvature, dk = bends.curvature_derivative, sigma = kSmallestSine;
    const Real omega = k * (1 + 1 / sigma), omega_derivative = dk + (2 * k * k + dk) / sigma + 2 * k * k / (sigma * sigma);
    const Real angular_velocity = omega * most.speed;
    const Real angular_acceleration = omega_derivative * most.speed * most.speed + omega * most.acceleration;
    if (!(angular_velocity <= kLargestRate && angular_acceleration <= kLargestRate)) {
        const std::string rate = angular_velocity <= kLargestRate
                                     ? "acceleration could reach " + magnitude_text(angular_acceleration) +
                                           " rad per time unit squared"
                                     : "velocity could reach " + magnitude_text(angular_velocity) + " rad per time unit";
        source.fail(timing_key, "the follow_path frame's angular " + rate +
                                    squared + "; choose smaller time units or widen the path's bends");
    }
    // The bounds for the look_at check: the same with the path's own smallest sine.
    const Real s = smallest_sine(path, speeds, *follow_path_up / norm(*follow_path_up));
    const Real w = k * (1 + 1 / s), dw = dk + (2 * k * k + dk) / s + 2 * k * k / (s * s);
    out.angular_velocity = upward_bound(w * most.speed);
    out.angular_acceleration = upward_bound(dw * most.speed * most.speed + w * most.acceleration);
    return out;
}

}  // namespace scriptmotion
