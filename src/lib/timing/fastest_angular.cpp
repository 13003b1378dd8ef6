#include "timing/fastest_angular.hpp"
#include "timing/fastest_certificate.hpp"

#include <scriptmotion/base/math.hpp>
#include <scriptmotion/base/number_format.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>

namespace scriptmotion {
namespace {

const std::string kKey = "timing.fastest";

// f and its first N derivatives, enclosed over a box (T = Interval) or at a point (T = double,
// the grid's values), by Leibniz's rule for products and the recurrences of 1/g and sqrt f: the
// rates of the frame by arc length without writing them out.
template <int N, class T = Interval>
struct Jet {
    std::array<T, N + 1> d{};
};
template <int N, class T = Interval>
using JetVec = std::array<Jet<N, T>, 3>;

// c as a T: a point interval, or the double itself (the grid's point values).
template <class T>
T lift(double c) {
    if constexpr (std::is_same_v<T, Interval>) {
        return Interval::point(c);
    } else {
        return c;
    }
}
double square(double x) { return x * x; }

constexpr double binomial(int n, int k) {
    double r = 1;
    for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;  // small integers: exact
    return r;
}

template <int N, class T>
Jet<N, T> operator+(const Jet<N, T>& a, const Jet<N, T>& b) {
    Jet<N, T> r;
    for (int k = 0; k <= N; ++k) r.d[k] = a.d[k] + b.d[k];
    return r;
}
template <int N, class T>
Jet<N, T> operator-(const Jet<N, T>& a, const Jet<N, T>& b) {
    Jet<N, T> r;
    for (int k = 0; k <= N; ++k) r.d[k] = a.d[k] - b.d[k];
    return r;
}
template <int N, class T>
Jet<N, T> operator*(const Jet<N, T>& a, const Jet<N, T>& b) {
    Jet<N, T> r;
    for (int k = 0; k <= N; ++k) {
        T sum = a.d[0] * b.d[k];
        for (int i = 1; i <= k; ++i) sum = sum + binomial(k, i) * (a.d[i] * b.d[k - i]);
        r.d[k] = sum;
    }
    return r;
}
template <int N, class T>
Jet<N, T> reciprocal(const Jet<N, T>& g) {
    Jet<N, T> h;
    h.d[0] = lift<T>(1) / g.d[0];
    for (int k = 1; k <= N; ++k) {
        T sum = g.d[k] * h.d[0];
        for (int i = 1; i < k; ++i) sum = sum + binomial(k, i) * (g.d[i] * h.d[k - i]);
        h.d[k] = -(sum / g.d[0]);
    }
    return h;
}
template <int N, class T>
Jet<N, T> sqrt(const Jet<N, T>& f) {
    using std::sqrt;  // (for doubles; an Interval's sqrt is found by its namespace)
    Jet<N, T> h;
    h.d[0] = sqrt(f.d[0]);
    for (int k = 1; k <= N; ++k) {
        T sum = f.d[k];
        for (int i = 1; i < k; ++i) sum = sum - binomial(k, i) * (h.d[i] * h.d[k - i]);
        h.d[k] = sum / (lift<T>(2) * h.d[0]);
    }
    return h;
}
// The jet of f' (one order less), and f's jet cut to order M.
template <int N, class T>
Jet<N - 1, T> derivative(const Jet<N, T>& f) {
    Jet<N - 1, T> r;
    for (int k = 0; k < N; ++k) r.d[k] = f.d[k + 1];
    return r;
}
template <int M, int N, class T>
Jet<M, T> truncated(const Jet<N, T>& f) {
    Jet<M, T> r;
    for (int k = 0; k <= M; ++k) r.d[k] = f.d[k];
    return r;
}
template <int N, class T>
Jet<N, T> constant(double c) {
    Jet<N, T> r;
    r.d[0] = lift<T>(c);
    return r;
}

template <int N, class T>
JetVec<N, T> operator*(const JetVec<N, T>& a, const Jet<N, T>& b) {
    return {a[0] * b, a[1] * b, a[2] * b};
}
template <int N, class T>
JetVec<N, T> operator+(const JetVec<N, T>& a, const JetVec<N, T>& b) {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
template <int N, class T>
Jet<N, T> dot(const JetVec<N, T>& a, const JetVec<N, T>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
// |a|^2, its value from the squares (tighter where a component's enclosure holds zero).
template <int N, class T>
Jet<N, T> norm2(const JetVec<N, T>& a) {
    Jet<N, T> r = dot(a, a);
    r.d[0] = square(a[0].d[0]) + square(a[1].d[0]) + square(a[2].d[0]);
    return r;
}
template <int N, class T>
JetVec<N, T> cross(const JetVec<N, T>& a, const JetVec<N, T>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
template <int N, class T>
JetVec<N, T> constant(const std::array<double, 3>& c) {
    return {constant<N, T>(c[0]), constant<N, T>(c[1]), constant<N, T>(c[2])};
}
template <int N, class T>
JetVec<N - 1, T> derivative(const JetVec<N, T>& f) {
    return {derivative(f[0]), derivative(f[1]), derivative(f[2])};
}
template <int M, int N, class T>
JetVec<M, T> truncated(const JetVec<N, T>& f) {
    return {truncated<M>(f[0]), truncated<M>(f[1]), truncated<M>(f[2])};
}

// Derivative `order` of component i of a path piece, sum_k c_k u^k, over U (Horner).
template <class T>
T path_derivative(const PolynomialPiece<3>& p, int i, int order, T u) {
    T r = lift<T>(0);
    for (int k = p.degree; k >= order; --k) {
        double f = 1;
        for (int m = 0; m < order; ++m) f *= k - m;
        r = r * u + lift<T>(f * p.coefficients[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)]);
    }
    return r;
}

// Omega(s) and its first two derivatives by arc length over the piece's u in U: the aimed
// direction D by arc length (d/ds f(u) = f_u / |C'|, from C' to C'''' of the piece), then the
// follow_path frame's rates per unit of its parameter (src/lib/rotation/follow_path.cpp):
// Omega = D x D_s + rho D, rho = (up.D)(up.(D x D_s)) / |up x D|^2.
template <class T>
JetVec<2, T> frame_rates(const AngularFrame& frame, const PolynomialPiece<3>& path, T u) {
    JetVec<3, T> c1;  // C' and its derivatives in u
    for (int i = 0; i < 3; ++i) {
        for (int k = 0; k <= 3; ++k) c1[i].d[k] = path_derivative(path, i, k + 1, u);
    }
    const Jet<3, T> g = reciprocal(sqrt(norm2(c1)));  // du/ds = 1 / |C'|
    const JetVec<3, T> f1 = c1 * g;                                      // C_s
    const JetVec<2, T> f2 = derivative(f1) * truncated<2>(g);            // C_ss
    const JetVec<1, T> f3 = derivative(f2) * truncated<1>(g);            // C_sss
    JetVec<3, T> d;  // D by arc length
    if (frame.aim == AngularFrame::Aim::tangent) {
        const JetVec<0, T> f4 = derivative(f3) * truncated<0>(g);        // C_ssss
        for (int i = 0; i < 3; ++i) d[i].d = {f1[i].d[0], f2[i].d[0], f3[i].d[0], f4[i].d[0]};
    } else {
        JetVec<3, T> r;  // target - C
        for (int i = 0; i < 3; ++i) {
            r[i].d = {lift<T>(frame.target[i]) - path_derivative(path, i, 0, u), -f1[i].d[0], -f2[i].d[0], -f3[i].d[0]};
        }
        d = r * reciprocal(sqrt(norm2(r)));
    }
    const JetVec<2, T> e = truncated<2>(d), e1 = derivative(d), up = constant<2, T>(frame.up);
    const JetVec<2, T> w = cross(e, e1);
    const Jet<2, T> rho = dot(up, e) * dot(up, w) * reciprocal(norm2(cross(up, e)));
    return w + e * rho;
}

// Omega and Omega_s at a location, in double precision.
std::array<std::array<double, 3>, 2> rates_at(const AngularFrame& frame, const ArcLength& arc_length, const PathLocation& at) {
    const JetVec<2, double> w = frame_rates(frame, arc_length.path().pieces[at.piece], at.x);
    std::array<std::array<double, 3>, 2> out;
    for (int i = 0; i < 3; ++i) out[0][i] = w[i].d[0], out[1][i] = w[i].d[1];
    return out;
}

double length3(const std::array<double, 3>& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
double dot3(const std::array<double, 3>& a, const std::array<double, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// True when s is a joint of two of the path's pieces (not its ends).
bool at_joint(const ArcLength& arc_length, double s) {
    const auto& starts = arc_length.piece_starts();
    return s > starts.front() && s < starts.back() && std::binary_search(starts.begin(), starts.end(), s);
}

// The unit tangent at a location as the path arrives (left) or leaves: dC/du's direction, or
// where dC/du = 0 (a point of the control polygon repeated) the first nonzero derivative's, whose
// sign flips on the left for an even order (C' ~ C^(k) (u - u0)^(k-1) / (k-1)!).
std::array<double, 3> limit_tangent(const ArcLength& arc_length, const PathLocation& at, bool left) {
    const PolynomialPiece<3>& piece = arc_length.path().pieces[at.piece];
    double scale = 0;
    std::array<std::array<double, 3>, 6> d{};
    for (int k = 1; k <= piece.degree; ++k) {
        for (int i = 0; i < 3; ++i) d[k][i] = path_derivative(piece, i, k, at.x);
        scale = std::max(scale, length3(d[k]));
    }
    for (int k = 1; k <= piece.degree; ++k) {
        const double n = length3(d[k]);
        if (n > 1e-12 * scale) {
            const double sign = left && k % 2 == 0 ? -1 : 1;
            return {sign * d[k][0] / n, sign * d[k][1] / n, sign * d[k][2] / n};
        }
    }
    return {0, 0, 0};
}

std::string place(double s, double length) {
    return "at s = " + number_text(s) + " of the path's " + number_text(length);
}

// The key of the angular limit given (max_angular_speed first).
std::string angular_key(const FastestLimits& limits) {
    return kKey + (limits.max_angular_speed < INFINITY ? ".max_angular_speed" : ".max_angular_acceleration");
}

}  // namespace

AngularFrame angular_frame(const FastestSpec& fastest, const RotationSpec& rotation, const SourceMap& source) {
    AngularFrame frame;
    if (!fastest.max_angular_speed && !fastest.max_angular_acceleration) return frame;
    const std::string key = kKey + (fastest.max_angular_speed ? ".max_angular_speed" : ".max_angular_acceleration");
    const Vec3 up = direction(rotation.up);
    frame.up = {up.x, up.y, up.z};
    switch (rotation.form) {
        case RotationSpec::Form::none:
        case RotationSpec::Form::fixed:
        case RotationSpec::Form::through:  // (refused before: its keys are at absolute times)
            return frame;                  // omega = alpha = 0: the limits hold
        case RotationSpec::Form::follow_path:
            frame.aim = AngularFrame::Aim::tangent;
            return frame;
        case RotationSpec::Form::look_at:
            if (!rotation.look_at_point) {
                source.fail(key, "the rotation looks at a body, so it turns with that body's motion in time, not with the "
                                 "place along the path alone: angular limits need follow_path or look_at a fixed point");
            }
            frame.aim = AngularFrame::Aim::point;
            frame.target = {rotation.look_at_point->x, rotation.look_at_point->y, rotation.look_at_point->z};
            return frame;
    }
    return frame;
}

void add_frame_rates(const AngularFrame& frame, const ArcLength& arc_length, double s, PathGeometry& g) {
    if (frame.aim == AngularFrame::Aim::none) return;
    const auto here = rates_at(frame, arc_length, arc_location(arc_length, s));
    g.angular = g.angular_before = here[0], g.angular_rate = g.angular_rate_before = here[1];
    if (!at_joint(arc_length, s)) return;
    // At a joint Omega_s jumps (C''' does), and so may Omega itself (C'' of a path of degree 2, or
    // the look_at frame at a corner): the body must then stop there, alpha holding Omega's jump s'.
    const auto before = rates_at(frame, arc_length, arc_location(arc_length, s, true));
    g.angular_before = before[0], g.angular_rate_before = before[1];
    const std::array<double, 3> jump{before[0][0] - here[0][0], before[0][1] - here[0][1], before[0][2] - here[0][2]};
    g.angular_jump = length3(jump) > 1e-6 * std::max(length3(before[0]), length3(here[0])) + 1e-9 / arc_length.length();
}

double angular_speed_bound(const FastestLimits& limits, const PathGeometry& g) {
    const double w = length3(g.angular);
    return w > 0 ? limits.max_angular_speed * std::sqrt(g.angular_cap) / w : INFINITY;
}

void narrow_by_angular_acceleration(const FastestLimits& limits, const PathGeometry& g, double x, AccelerationRange& r) {
    const double A = limits.max_angular_acceleration;
    if (!(A < INFINITY) || r.lo > r.hi) return;
    if (g.angular_jump && x > 0) {
        r = {INFINITY, -INFINITY};
        return;
    }
    // Both sides of a joint: there the runtime may pair either piece of the path with either
    // piece of the timing at the one instant of the joint.
    for (const bool before : {false, true}) {
        // |Omega u + Omega_s x| <= A: along e = Omega / |Omega|, |w u + (e.Omega_s) x| <= sqrt(A^2 - p^2 x^2),
        // p = |Omega x Omega_s| / w the part of Omega_s across Omega (which u cannot offset).
        const std::array<double, 3>& omega = before ? g.angular_before : g.angular;
        const std::array<double, 3>& q = before ? g.angular_rate_before : g.angular_rate;
        const double w = length3(omega);
        if (!(w > 0)) {
            if (length3(q) * x > A) r = {INFINITY, -INFINITY};
            continue;
        }
        const std::array<double, 3> c{omega[1] * q[2] - omega[2] * q[1], omega[2] * q[0] - omega[0] * q[2],
                                      omega[0] * q[1] - omega[1] * q[0]};
        const double along = dot3(omega, q) / w * x, across = length3(c) / w * x, rest = A * A - across * across;
        if (!(rest >= 0)) {
            r = {INFINITY, -INFINITY};
            return;
        }
        const double half = std::sqrt(rest);
        r.lo = std::max(r.lo, (-along - half) / w);
        r.hi = std::min(r.hi, (-along + half) / w);
    }
}

std::vector<double> angular_nodes(const FastestLimits& limits, const ArcLength& arc_length, const std::vector<double>& s) {
    const AngularFrame& frame = limits.frame;
    std::vector<double> out;
    if (frame.aim == AngularFrame::Aim::none) return out;
    struct Node {
        double s;
        std::array<std::array<double, 3>, 2> rates;  // Omega, Omega_s
    };
    const auto node = [&](double at, bool left = false) {
        return Node{at, rates_at(frame, arc_length, arc_location(arc_length, at, left))};
    };
    // (Down to the grid's finest, 1/64 of its even intervals, fastest_timing.cpp: a shorter
    // piece's duration would carry the rounding of its end times, which alpha divides by h^2.)
    const double length = arc_length.length();
    const double even = length / static_cast<double>(std::max<std::size_t>(3000, 30 * arc_length.path().pieces.size()));
    const double smallest = even / 64;
    // The phase plane holds the limits at the nodes only: between them the excess grows with
    // the frame's turning over an interval and with the relative change of Omega (the cap
    // W^2 / |Omega|^2 curves; near a zero of Omega the band's s'' is large). An interval is
    // halved until it turns by at most 0.02 rad and Omega changes by at most 2% of itself,
    // |Omega| below which no angular limit can bind (counted as it, for the relative change): 1/20
    // of W / V (the cap above the speed limit) or of Al / A (the band's s'' above the
    // acceleration limit's), and at least 1e-3 / L (a straight stretch's Omega is rounding).
    const double speed = std::min(limits.max_speed, length3(limits.axis_speed));
    const double acceleration = std::min(limits.max_acceleration, length3(limits.axis_acceleration));
    double floor = limits.max_angular_speed < INFINITY ? limits.max_angular_speed / speed : 0;
    if (limits.max_angular_acceleration < INFINITY && acceleration < INFINITY) {
        floor = std::min(floor > 0 ? floor : INFINITY, limits.max_angular_acceleration / acceleration);
    }
    const double binding = floor;
    floor = std::max(floor / 20, 1e-3 / length);
    const auto refine = [&](auto&& self, const Node& a, const Node& b) -> void {
        const double h = b.s - a.s, w = std::max(length3(a.rates[0]), length3(b.rates[0]));
        const double least = std::max(std::min(length3(a.rates[0]), length3(b.rates[0])), floor);
        const double change = std::max(length3(a.rates[1]), length3(b.rates[1])) * h / least;
        // (Where the frame turns fast the body is slow, its pieces last longer: they may be
        // shorter in s by the cap's W / (V |Omega|), down to the grid's merging distance.)
        const double shortest = std::max(2e-4 * even, smallest * std::min(1.0, binding > 0 ? binding / w : 1.0));
        if (!(h >= 2 * shortest)) return;
        const Node m = node(a.s + h / 2);
        // ... and until Omega is within 1e-5 of linear over it (its middle against the ends' mean):
        // x is linear in s on an interval, the cap W^2 / |Omega|^2 curves (most at a peak of |Omega|).
        std::array<double, 3> bend;
        for (int i = 0; i < 3; ++i) bend[i] = m.rates[0][i] - (a.rates[0][i] + b.rates[0][i]) / 2;
        // (Only where the cap is below the other speed limits, the most an axis_speed gives being
        // |axis_speed|: elsewhere it cannot bind.)
        const double curving = length3(bend) / std::max(length3(m.rates[0]), floor);
        const bool capped = limits.max_angular_speed < std::min(limits.max_speed, length3(limits.axis_speed)) * length3(m.rates[0]);
        // The band's alpha = Omega u + Omega_s x bends with Omega and with Omega_s (x u-linear):
        // both within 1e-5 of linear where the band may bind (|Omega| above the floor).
        std::array<double, 3> bend_rate;
        for (int i = 0; i < 3; ++i) bend_rate[i] = m.rates[1][i] - (a.rates[1][i] + b.rates[1][i]) / 2;
        const double rate_curving = length3(bend_rate) / std::max(length3(m.rates[1]), floor / length);
        const bool banded = limits.max_angular_acceleration < INFINITY && length3(m.rates[0]) >= floor;
        if (w * h <= 0.02 && change <= 0.02 && (curving <= 1e-5 || !capped) &&
            (std::max(curving, rate_curving) <= 1e-5 || !banded)) {
            return;
        }
        out.push_back(m.s);
        self(self, a, m);
        self(self, m, b);
    };
    // The extremes of |Omega| between the nodes first (d|Omega|^2/ds = 2 Omega.Omega_s changes
    // sign): a peak of the turning rate is a dip of the cap, a zero of Omega a kink of the band.
    const auto slope = [](const Node& n) { return dot3(n.rates[0], n.rates[1]); };
    Node before = node(s[0]);
    for (std::size_t j = 1; j < s.size(); ++j) {
        // (An interval that ends at a joint of the path takes the rates of the piece it is on.)
        const Node here = node(s[j]), end = at_joint(arc_length, s[j]) ? node(s[j], true) : here;
        if ((slope(before) < 0) != (slope(end) < 0)) {
            double lo = before.s, hi = end.s;
            const bool rising = slope(before) < 0;
            for (int k = 0; k < 60; ++k) {
                const double mid = lo + (hi - lo) / 2;
                if (!(mid > lo && mid < hi)) break;
                ((slope(node(mid)) < 0) == rising ? lo : hi) = mid;
            }
            const Node extreme = node(lo + (hi - lo) / 2);
            // (Not at a node: the grid would merge the two, and might keep this one for a joint.)
            if (extreme.s - before.s >= 2e-4 * even && end.s - extreme.s >= 2e-4 * even) {
                out.push_back(extreme.s);
                refine(refine, before, extreme);
                refine(refine, extreme, end);
            } else {
                refine(refine, before, end);
            }
        } else {
            refine(refine, before, end);
        }
        before = here;
    }
    return out;
}

void prepare_angular_grid(const AngularFrame& frame, const FastestLimits& limits, const ArcLength& arc_length,
                          const std::vector<double>& s, std::vector<PathGeometry>& grid, const SourceMap& source) {
    if (frame.aim == AngularFrame::Aim::none) return;
    const double length = arc_length.length();
    const bool tangent = frame.aim == AngularFrame::Aim::tangent;
    const std::string rotation_key = tangent ? "rotation.follow_path" : "rotation.look_at";
    const auto cusp = [&](double at) {
        source.fail(angular_key(limits), "the path's parameter speed |dC/du| vanishes " + place(at, length) +
                                             " (a cusp): the frame's turning rate per unit length is unbounded there");
    };
    for (std::size_t j = 0; j < s.size(); ++j) {
        if (tangent && at_joint(arc_length, s[j])) {
            // A corner: the follow_path frame turns by the tangent's angle in no distance.
            const auto a = limit_tangent(arc_length, arc_location(arc_length, s[j], true), true);
            const auto b = limit_tangent(arc_length, arc_location(arc_length, s[j]), false);
            const double angle = std::atan2(length3({a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}),
                                            dot3(a, b));
            if (!(angle <= 1e-6)) {
                source.fail(angular_key(limits), "the path has a corner " + place(s[j], length) + " (its tangent turns by " +
                                                     number_text(angle) + " rad there in no distance): the follow_path frame "
                                                     "jumps, which no timing keeps within an angular limit");
            }
        }
        const PathGeometry& g = grid[j];
        std::array<double, 3> d = g.tangent;
        if (!tangent) {
            const PathLocation at = arc_location(arc_length, s[j]);
            const auto p = arc_length.path().pieces[at.piece].jet<0>(at.x).value;
            d = {frame.target[0] - p[0], frame.target[1] - p[1], frame.target[2] - p[2]};
            const double n = length3(d);
            if (!(n > 1e-12 * length)) {
                source.fail("rotation.look_at.point", "the path passes through the target " + place(s[j], length) +
                                                          ": the aim is undefined there, and so are the angular limits");
            }
            for (double& c : d) c /= n;
        }
        if (!std::isfinite(length3(d))) {
            cusp(s[j]);
        }
        const std::array<double, 3> c{frame.up[1] * d[2] - frame.up[2] * d[1], frame.up[2] * d[0] - frame.up[0] * d[2],
                                      frame.up[0] * d[1] - frame.up[1] * d[0]};
        if (!(length3(c) > std::sin(1e-6))) {
            source.fail(rotation_key, std::string(tangent ? "the path's tangent" : "the direction to the target") +
                                          " comes within 1e-6 rad of the up direction " + place(s[j], length) +
                                          ": the frame is undefined there, and so are the angular limits");
        }
        const bool finite = std::isfinite(length3(g.angular)) && std::isfinite(length3(g.angular_rate)) &&
                            std::isfinite(length3(g.angular_before)) && std::isfinite(length3(g.angular_rate_before));
        if (!finite) {
            cusp(s[j]);
        }
    }
    if (!(limits.max_angular_speed < INFINITY)) return;
    // The cap in units of W^2: c = 1 / |Omega|^2 at the nodes and the middles of the intervals;
    // a node takes c less the largest bend (c_a + c_b) / 2 - c_middle of its two intervals (at
    // least a quarter of c: a sharper bend is an extreme the grid has a node at, and the
    // certificate has the last word).
    std::vector<double> bend(s.size(), 0);
    const auto cap = [](const std::array<double, 3>& w) { return 1 / dot3(w, w); };
    for (std::size_t j = 0; j + 1 < s.size(); ++j) {
        const double middle = cap(rates_at(frame, arc_length, arc_location(arc_length, s[j] + (s[j + 1] - s[j]) / 2))[0]);
        const double a = cap(grid[j].angular), b = cap(grid[j + 1].angular);
        if (!(std::isfinite(a) && std::isfinite(b) && std::isfinite(middle))) continue;
        const double excess = std::max(0.0, (a + b) / 2 - middle);
        bend[j] = std::max(bend[j], excess), bend[j + 1] = std::max(bend[j + 1], excess);
    }
    for (std::size_t j = 0; j < s.size(); ++j) {
        const double c = cap(grid[j].angular);
        if (std::isfinite(c) && c > 0) grid[j].angular_cap = std::max(0.25, 1 - bend[j] / c);
    }
}

AngularBox enclose_angular(const AngularFrame& frame, const PolynomialPiece<3>& path, Interval u, Interval s1, Interval s2,
                           Interval s3) {
    AngularBox out;
    if (frame.aim == AngularFrame::Aim::none) return out;
    const JetVec<2> w = frame_rates(frame, path, u);
    const Interval speed2 = square(s1), speed3 = speed2 * s1, three = Interval::point(3) * s1 * s2;
    for (int i = 0; i < 3; ++i) {
        out.omega[i] = w[i].d[0] * s1;
        out.alpha[i] = w[i].d[1] * speed2 + w[i].d[0] * s2;
        out.jerk[i] = w[i].d[2] * speed3 + w[i].d[1] * three + w[i].d[0] * s3;
    }
    // Where the box reaches a zero of |C'| or of |up x D|, an enclosure divides by an interval
    // holding zero ([-inf, inf]) and a product of it with zero is NaN: the whole line then, which
    // no bound accepts (a NaN would be passed over by the comparisons, never a bound).
    for (IntervalVec* v : {&out.omega, &out.alpha, &out.jerk}) {
        for (const Interval& c : *v) {
            if (std::isnan(c.lo) || std::isnan(c.hi)) {
                for (IntervalVec* all : {&out.omega, &out.alpha, &out.jerk}) all->fill({-INFINITY, INFINITY});
                return out;
            }
        }
    }
    return out;
}

std::array<double, 2> angular_rates(const AngularFrame& frame, const ArcLength& arc_length, double s, bool left, double speed,
                                    double acceleration) {
    if (frame.aim == AngularFrame::Aim::none) return {0, 0};
    const auto r = rates_at(frame, arc_length, arc_location(arc_length, s, left));
    std::array<double, 3> alpha;
    for (int i = 0; i < 3; ++i) alpha[i] = r[0][i] * acceleration + r[1][i] * (speed * speed);
    return {length3(r[0]) * std::abs(speed), length3(alpha)};
}

}  // namespace scriptmotion
