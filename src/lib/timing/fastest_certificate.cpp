#include "timing/fastest_certificate.hpp"
#include "timing/fastest_interval.hpp"
#include "timing/fastest_angular.hpp"
#include "timing/fastest_jerk_certificate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>

namespace scriptmotion {

PathGeometry path_geometry(const ArcLength& arc_length, const PathLocation& where) {
    const auto jet = arc_length.path().pieces[where.piece].jet(where.x);
    const Vec3 d1{jet.d1[0], jet.d1[1], jet.d1[2]}, d2{jet.d2[0], jet.d2[1], jet.d2[2]};
    const double n2 = dot(d1, d1), n = std::sqrt(n2), g = dot(d1, d2) * (1 / n2);
    const Vec3 t = d1 * (n * (1 / n2)), k = (d2 - d1 * g) * (1 / n2);
    return {{t.x, t.y, t.z}, {k.x, k.y, k.z}};
}

PathLocation arc_location(const ArcLength& arc_length, double s, bool left) {
    const auto& starts = arc_length.piece_starts();
    const std::size_t pieces = starts.size() - 1;
    // The piece: the last whose start is below s (or at most s, from the right).
    std::size_t q = static_cast<std::size_t>(
        (left ? std::lower_bound(starts.begin(), starts.end(), s) : std::upper_bound(starts.begin(), starts.end(), s)) - starts.begin());
    q = std::min(pieces - 1, q == 0 ? 0 : q - 1);
    if (!(s > starts[q])) return {q, 0};
    if (!(s < starts[q + 1])) return {q, 1};
    const auto& piece = arc_length.path().pieces[q];
    double lo = 0, hi = 1, x = (s - starts[q]) / (starts[q + 1] - starts[q]);
    for (int k = 0; k < 100; ++k) {
        const double r = arc_length.at({q, x}) - s;
        if (r == 0) break;
        (r < 0 ? lo : hi) = x;
        const auto jet = piece.jet<1>(x);
        const double sigma = std::sqrt(jet.d1[0] * jet.d1[0] + jet.d1[1] * jet.d1[1] + jet.d1[2] * jet.d1[2]);
        double next = x - r / sigma;
        if (!(next > lo && next < hi)) next = lo + (hi - lo) / 2;
        if (next == x || hi - lo <= 0x1p-52 * hi) break;
        x = next;
    }
    return {q, x};
}

namespace {

constexpr int kDepth = 40;            // boxes down to 2^-40 of a piece
constexpr double kTolerance = 1e-12;  // a bound within this of the limit, relative, is accepted
constexpr double kTight = 1e-13;      // above the limit: the bound is refined to this of the largest value found
constexpr double kExcess = 1e-3;      // ... or to this of its excess over the limit
constexpr int kBudget = 1 << 16;        // boxes per piece: then the bounds found so far stand (loose, never wrong)

// One limit and the quantity g it bounds: |g| <= limit, or g <= limit^2 where `squared`.
struct Check {
    std::string key;
    double limit = 0;
    enum Kind { speed, axis_speed, acceleration, axis_acceleration, jerk, angular_speed, angular_acceleration } kind = speed;
    int axis = 0;
    bool squared() const { return kind == acceleration || kind == jerk || kind == angular_speed || kind == angular_acceleration; }
    /// Whether its quantity (jerk) or its rate (the accelerations') takes the box's j.
    bool takes_jerk() const { return kind == acceleration || kind == axis_acceleration || kind == jerk; }
};

// Derivatives 1 to 3 of the components of a piece, sum_k c_k x^k, enclosed over an interval X
// by Horner's rule; the coefficients f c_k (f = k (k - 1) ..., small integers: exact) enclosed
// once per piece, not per box.
template <int Dim>
class Derivatives {
public:
    /// Those of p (in place: set per piece of the timing, no temporary copied in).
    void assign(const PolynomialPiece<Dim>& p) {
        degree_ = p.degree;
        for (std::size_t i = 0; i < static_cast<std::size_t>(Dim); ++i) {
            for (int order = 1; order <= 3; ++order) {
                for (int k = p.degree; k >= order; --k) {
                    double f = 1;
                    for (int m = 0; m < order; ++m) f *= k - m;
                    c_[i][static_cast<std::size_t>(order - 1)][static_cast<std::size_t>(k)] =
                        Interval::point(f) * Interval::point(p.coefficients[static_cast<std::size_t>(k)][i]);
                }
            }
        }
    }
    /// Derivative `order` (1 to 3) of component i over x.
    Interval operator()(int i, int order, Interval x) const {
        const auto& c = c_[static_cast<std::size_t>(i)][static_cast<std::size_t>(order - 1)];
        Interval r = Interval::point(0);
        int k = degree_;
        if (k >= order && x.lo >= 0 && x.hi < INFINITY) {
            // The product r x as Interval's operator* rounds it, cheaper where x >= 0 (every x and u
            // but a few radii): the first step's 0 x is the widened zero [-tiny, tiny], and r x is
            // least at r.lo and largest at r.hi, the four rounded products' extremes among two.
            r = Interval{-0x1p-1074, 0x1p-1074} + c[static_cast<std::size_t>(k--)];
            for (; k >= order; --k) {
                r = Interval::widened(std::min(r.lo * x.lo, r.lo * x.hi), std::max(r.hi * x.lo, r.hi * x.hi)) +
                    c[static_cast<std::size_t>(k)];
            }
            return r;
        }
        for (; k >= order; --k) r = r * x + c[static_cast<std::size_t>(k)];
        return r;
    }

private:
    int degree_ = 0;
    std::array<std::array<std::array<Interval, kMaxDegree + 1>, 3>, static_cast<std::size_t>(Dim)> c_{};
};

// S' to S''' of the timing and v, a, j of the motion, enclosed over a box of the timing's x and
// the path's u (article eqs. 1.4.37, 1.4.38; tests/math/ for the jerk of a path by arc length).
// `Angular`: a turning frame's omega, alpha and d alpha/dt too (fastest_angular.hpp); without
// it the box stays lean (one is built and copied per box).
struct NoAngular {};
template <bool Angular>
struct Box {
    Interval s1, s2;
    IntervalVec v, a, j;
    [[no_unique_address]] std::conditional_t<Angular, AngularBox, NoAngular> angular;
};

// The path's T = C_s, K = C_ss and (with `jerk`) L = C_sss enclosed over u.
struct PathBox {
    IntervalVec t, k, l;
    // (What L takes besides: C', C'', |C'|, |C'|^2 and |C'|' over the box.)
    IntervalVec c1, c2;
    Interval sigma, sigma2, ds;
    bool jerk = false;  // l enclosed
};

// L added to a path enclosure over the same u.
[[gnu::flatten]] void add_jerk(PathBox& p, const Derivatives<3>& derivative, Interval u) {
    if (p.jerk) return;
    p.jerk = true;
    IntervalVec c3;
    for (int i = 0; i < 3; ++i) c3[i] = derivative(i, 3, u);
    const Interval dds = (dot(p.c2, p.c2) + dot(p.c1, c3) - square(p.ds)) / p.sigma;  // sigma''
    for (int i = 0; i < 3; ++i) {
        p.l[i] = ((c3[i] * p.sigma - p.c1[i] * dds) / (p.sigma2 * p.sigma) - Interval::point(3) * p.k[i] * p.ds / p.sigma) / p.sigma;
    }
}

[[gnu::flatten]] PathBox enclose_path(const Derivatives<3>& derivative, Interval u, bool jerk) {
    PathBox out;
    IntervalVec &c1 = out.c1, &c2 = out.c2;
    for (int i = 0; i < 3; ++i) c1[i] = derivative(i, 1, u), c2[i] = derivative(i, 2, u);
    // sigma = |C'|, T = C' / sigma, K = C_ss, L = C_sss (d/ds = d/du / sigma).
    out.sigma2 = norm2(c1), out.sigma = sqrt(out.sigma2);
    out.ds = dot(c1, c2) / out.sigma;  // sigma'
    for (int i = 0; i < 3; ++i) {
        out.t[i] = c1[i] / out.sigma;
        out.k[i] = (c2[i] - out.t[i] * out.ds) / out.sigma2;
    }
    if (jerk) add_jerk(out, derivative, u);
    return out;
}

// What a box's s''' takes from the timing besides its t''' and s''' over x: t', t'', s', the
// cross term t' s'' - s' t'' and 1/t', 1/t'^2.
struct TimingParts {
    Interval t1, t2, d1, cross, r, r2;
};

// S''' over x (the timing's s''' and t''' with the parts).
Interval third_rate(const Derivatives<2>& derivative, Interval x, const TimingParts& p) {
    const Interval t3 = derivative(0, 3, x), d3 = derivative(1, 3, x), r4 = square(p.r2);
    return (d3 * p.t1 - p.d1 * t3) * r4 - Interval::point(3) * p.t2 * p.cross * (r4 * p.r);
}

// A box's j from its S''' and, as in enclose(), the line's tangent or the path's enclosure.
template <bool Angular>
void add_motion_jerk(Box<Angular>& out, Interval s3, const PathBox* path, const std::optional<std::array<double, 3>>& line) {
    if (line) {
        for (int i = 0; i < 3; ++i) out.j[i] = Interval::point((*line)[static_cast<std::size_t>(i)]) * s3;
        return;
    }
    const Interval speed3 = square(out.s1) * out.s1;
    for (int i = 0; i < 3; ++i) {
        out.j[i] = path->t[i] * s3 + Interval::point(3) * path->k[i] * out.s1 * out.s2 + path->l[i] * speed3;
    }
}

// `line`: the unit tangent of a straight path, where T is that constant and K = L = 0 exactly
// (enclosing them from C' and C'' of an unevenly parametrised line would be needlessly loose);
// else `path`, the path's enclosure over the box's u. `jerk`: j enclosed too (else left
// empty): a box's jerk is needed only by a jerk limit and, as the rate of |a| and a_i, by a box
// that its own enclosure does not settle (`parts`, where given, keeps what it takes then). With
// a turning frame (angular limits), omega, alpha and d alpha/dt over the path piece `piece` at
// the box's u.
template <bool Angular>
[[gnu::flatten]] Box<Angular> enclose(const Derivatives<2>& derivative, Interval x, const PathBox* path,
                                      const std::optional<std::array<double, 3>>& line, bool jerk, const AngularFrame& frame,
                                      const PolynomialPiece<3>& piece, Interval u, TimingParts* parts = nullptr) {
    TimingParts p;
    p.t1 = derivative(0, 1, x), p.t2 = derivative(0, 2, x);
    p.d1 = derivative(1, 1, x);
    const Interval d2 = derivative(1, 2, x);
    p.r = Interval::point(1) / p.t1, p.r2 = square(p.r);
    const Interval r3 = p.r2 * p.r;
    p.cross = d2 * p.t1 - p.d1 * p.t2;
    if (parts) *parts = p;
    Box<Angular> out;
    out.s1 = p.d1 * p.r;
    out.s2 = p.cross * r3;
    Interval s3;
    if (jerk || Angular) s3 = third_rate(derivative, x, p);
    if constexpr (Angular) out.angular = enclose_angular(frame, piece, u, out.s1, out.s2, s3);
    if (line) {
        for (int i = 0; i < 3; ++i) {
            const Interval t = Interval::point((*line)[static_cast<std::size_t>(i)]);
            out.v[i] = t * out.s1, out.a[i] = t * out.s2;
        }
    } else {
        const Interval speed2 = square(out.s1);
        for (int i = 0; i < 3; ++i) {
            const Interval &t = path->t[i], &k = path->k[i];
            out.v[i] = t * out.s1;
            out.a[i] = t * out.s2 + k * speed2;
        }
    }
    if (jerk) add_motion_jerk(out, s3, path, line);
    return out;
}

// The quantity of a check over a box and its time derivative.
// (Always inlined: called per check per box, and its switch grew past what the compiler inlines.)
template <bool Angular>
[[gnu::always_inline]] inline Interval quantity(const Check& c, const Box<Angular>& b) {
    switch (c.kind) {
        case Check::speed: return b.s1;
        case Check::axis_speed: return b.v[c.axis];
        case Check::acceleration: return norm2(b.a);
        case Check::axis_acceleration: return b.a[c.axis];
        case Check::jerk: return norm2(b.j);
        case Check::angular_speed:
            if constexpr (Angular) return norm2(b.angular.omega);
            break;
        case Check::angular_acceleration:
            if constexpr (Angular) return norm2(b.angular.alpha);
            break;
    }
    return {};
}
template <bool Angular>
[[gnu::always_inline]] inline Interval rate(const Check& c, const Box<Angular>& b) {
    switch (c.kind) {
        case Check::speed: return b.s2;
        case Check::axis_speed: return b.a[c.axis];
        case Check::acceleration: return Interval::point(2) * dot(b.a, b.j);
        case Check::axis_acceleration: return b.j[c.axis];
        case Check::jerk: break;  // (its rate, from the snap: jerk_squared_rate())
        case Check::angular_speed:
            if constexpr (Angular) return Interval::point(2) * dot(b.angular.omega, b.angular.alpha);
            break;
        case Check::angular_acceleration:
            if constexpr (Angular) return Interval::point(2) * dot(b.angular.alpha, b.angular.jerk);
            break;
    }
    return {-INFINITY, INFINITY};
}

double horner(const PolynomialPiece<2>& p, int i, double x) {
    double r = 0;
    for (int k = p.degree; k >= 0; --k) r = r * x + p.coefficients[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
    return r;
}

// A lower bound of |C'| over [ua, ub] of a path piece: the interval enclosure, over halves
// where that of the whole reaches zero (a component of C' changing sign), down to 2^-16.
double smallest_rate(const Derivatives<3>& path, double ua, double ub, int depth = 0) {
    IntervalVec c1;
    for (int i = 0; i < 3; ++i) c1[i] = path(i, 1, {ua, ub});
    const double here = sqrt(norm2(c1)).lo;
    if (here > 0 || depth == 16) return here;
    const double um = ua + (ub - ua) / 2;
    return std::min(smallest_rate(path, ua, um, depth + 1), smallest_rate(path, um, ub, depth + 1));
}

// A stretch of one timing piece, x in [xa, xb], on one path piece, u in [ua, ub].
struct Segment {
    double xa = 0, xb = 1;
    std::size_t piece = 0;
    double ua = 0, ub = 1, sa = 0, sb = 0;
    double sigma_min = 0;
};

// (`Angular`: whether the frame turns; the boxes then carry its rates.)
template <bool Angular>
class Certifier {
    using Box = scriptmotion::Box<Angular>;

public:
    Certifier(const std::vector<Check>& checks, const ArcLength& arc_length, std::optional<std::array<double, 3>> line,
              const AngularFrame& frame)
        : checks_(checks), arc_(arc_length), line_(line), frame_(frame), upper_(checks.size(), 0), lower_(checks.size(), 0),
          when_(checks.size(), 0) {
        for (const Check& c : checks) jerk_limit_ = jerk_limit_ || c.kind == Check::jerk;
    }

    // A segment; its sigma_min is set here.
    void piece(const PolynomialPiece<2>& timing, Segment segment) {
        if (timing_ != &timing) timing_d_.assign(timing);
        if (path_ != &arc_.path().pieces[segment.piece]) path_d_.assign(arc_.path().pieces[segment.piece]);
        timing_ = &timing;
        path_ = &arc_.path().pieces[segment.piece];
        segment.sigma_min = smallest_rate(path_d_, segment.ua, segment.ub);
        segment_ = segment;
        // Where the previous segment ended at this one's start (the timing's pieces join exactly,
        // on the same path piece), its u and path enclosure serve again.
        Interval ua;
        PathBox path_a;
        if (carry_.valid && carry_.piece == segment.piece && segment.xa == 0 && horner(timing, 1, 0) == carry_.s &&
            std::max(carry_.u.lo, segment.ua) <= std::min(carry_.u.hi, segment.ub)) {
            ua = {std::max(carry_.u.lo, segment.ua), std::min(carry_.u.hi, segment.ub)};
            path_a = carry_.path;
        } else {
            ua = u_at(segment.xa);
            if (!line_) path_a = enclose_path(path_d_, ua, jerk_limit_);
        }
        // The end's u enclosure covers the next piece's start too (its s, the end value, differs
        // from the polynomial's at x = 1 by rounding).
        const bool joins = segment.xb == 1 && timing.has_end_value;
        const Interval ub = u_at(segment.xb, joins ? std::abs(timing.end_value[1] - horner(timing, 1, 1)) : 0);
        PathBox path_b;
        if (!line_) path_b = enclose_path(path_d_, ub, jerk_limit_);
        carry_ = {joins, segment.piece, joins ? timing.end_value[1] : 0, ub, path_b};
        const Box a = point(segment.xa, path_a, ua), b = point(segment.xb, path_b, ub);
        const std::uint32_t all = (1u << checks_.size()) - 1;
        boxes_ = 0;
        refine(segment.xa, segment.xb, a, b, ua, ub, all, 0);
    }
    double ratio(std::size_t c) const {
        return (checks_[c].squared() ? std::sqrt(upper_[c]) : upper_[c]) / checks_[c].limit;
    }
    double largest(std::size_t c) const { return checks_[c].squared() ? std::sqrt(lower_[c]) : lower_[c]; }
    double when(std::size_t c) const { return when_[c]; }

private:
    // The path's u where the timing piece is at x: Newton on the exact arc length S(u) = s(x),
    // and a radius that covers S's own error (1e-15 of the length) and the residual.
    // `extra`: a distance in s the root of another s may be from this one's, covered too.
    Interval u_at(double x, double extra = 0) const {
        const double s = horner(*timing_, 1, x);
        const Segment& g = segment_;
        double u = g.sb > g.sa ? g.ua + (g.ub - g.ua) * std::clamp((s - g.sa) / (g.sb - g.sa), 0.0, 1.0) : g.ua;
        double residual = 0, sigma = 0;
        // (At most two steps from the linear guess on a grid's short piece; more on a long one.)
        for (int k = 0; k < 40; ++k) {
            residual = arc_.at({g.piece, u}) - s;
            const auto jet = path_->jet<1>(u);
            sigma = std::sqrt(jet.d1[0] * jet.d1[0] + jet.d1[1] * jet.d1[1] + jet.d1[2] * jet.d1[2]);
            if (std::abs(residual) <= 1e-15 * arc_.length()) break;
            u = std::clamp(u - residual / sigma, g.ua, g.ub);
        }
        // The root is within error / min |C'| of u: the minimum over the segment where that is
        // at least half the local |C'|, else over the radius that half the local |C'| gives, where
        // the enclosure confirms it, else over the segment.
        const double error = std::abs(residual) + 1e-15 * arc_.length() + 4e-16 * std::abs(s) + extra;
        double radius = error / g.sigma_min;
        if (!(g.sigma_min >= sigma / 2)) {
            const double local = 2 * error / sigma;
            if (smallest_rate(path_d_, u - local, u + local) >= sigma / 2) radius = local;
        }
        if (!(radius < INFINITY)) return {g.ua, g.ub};
        return {std::max(g.ua, u - radius), std::min(g.ub, u + radius)};
    }
    Box point(double x, const PathBox& path, Interval u) {
        const Box b = enclose<Angular>(timing_d_, Interval::point(x), &path, line_, jerk_limit_, frame_, *path_, u);
        const double t = horner(*timing_, 0, x);
        for (std::size_t c = 0; c < checks_.size(); ++c) {
            const Interval q = quantity(checks_[c], b);
            const double value = std::max(0.0, std::abs((q.lo + q.hi) / 2));
            if (value > lower_[c]) lower_[c] = value, when_[c] = t;
        }
        return b;
    }
    // The bound a box must prove for check c: the limit, or above it a bound close enough to the
    // largest value found for the correction it gives (a stretch of the timing) to cost nothing
    // measurable.
    double threshold(std::size_t c) const {
        const Check& check = checks_[c];
        const double limit = check.squared() ? check.limit * check.limit * (1 + 2 * kTolerance) : check.limit * (1 + kTolerance);
        const double tight = std::max(lower_[c] * (check.squared() ? 1 + 2 * kTight : 1 + kTight),
                                      lower_[c] + kExcess * (lower_[c] - limit));
        return std::max(limit, tight);
    }
    void refine(double xa, double xb, const Box& a, const Box& b, Interval ua, Interval ub, std::uint32_t pending, int depth) {
        ++boxes_;
        PathBox path = line_ ? PathBox{} : enclose_path(path_d_, {ua.lo, ub.hi}, jerk_limit_);
        TimingParts parts;
        Box whole = enclose<Angular>(timing_d_, {xa, xb}, &path, line_, jerk_limit_, frame_, *path_, {ua.lo, ub.hi}, &parts);
        // The box's own enclosure first: it settles the checks far from their limits.
        bool rates_take_jerk = false;
        for (std::size_t c = 0; c < checks_.size(); ++c) {
            if (!(pending >> c & 1)) continue;
            const double bound = quantity(checks_[c], whole).magnitude();
            if (bound <= threshold(c)) upper_[c] = std::max(upper_[c], bound), pending &= ~(1u << c);
            else rates_take_jerk = rates_take_jerk || checks_[c].takes_jerk();
        }
        if (!pending) return;
        if (rates_take_jerk && !jerk_limit_) {
            if (!line_) add_jerk(path, path_d_, {ua.lo, ub.hi});
            add_motion_jerk(whole, third_rate(timing_d_, {xa, xb}, parts), &path, line_);
        }
        // The middle, where a check's rate changes sign or the box is halved.
        const double xm = xa + (xb - xa) / 2;
        Interval um;
        Box m;
        bool middle = false;
        const auto evaluate_middle = [&] {
            if (middle) return;
            middle = true;
            um = u_at(xm);
            m = point(xm, line_ ? PathBox{} : enclose_path(path_d_, um, jerk_limit_), um);
        };
        // Half the box's duration: t' over the box times half its width in x.
        const double half = timing_d_(0, 1, {xa, xb}).hi * (xb - xa) / 2;
        for (std::size_t c = 0; c < checks_.size(); ++c) {
            if (!(pending >> c & 1)) continue;
            const Check& check = checks_[c];
            const Interval g = quantity(check, whole);
            const Interval dg = check.kind == Check::jerk ? jerk_squared_rate(*timing_, {xa, xb}, *path_, {ua.lo, ub.hi}, line_)
                                                          : rate(check, whole);
            double bound = g.magnitude();
            if (!dg.contains_zero()) {
                bound = std::min(bound, std::max(quantity(check, a).magnitude(), quantity(check, b).magnitude()));
            } else {
                evaluate_middle();
                bound = std::min(bound, quantity(check, m).magnitude() + dg.magnitude() * half);
            }
            if (bound <= threshold(c) || depth == kDepth || !(xb - xa > 0) || boxes_ > kBudget) {
                upper_[c] = std::max(upper_[c], bound);
                pending &= ~(1u << c);
            }
        }
        if (!pending) return;
        evaluate_middle();
        refine(xa, xm, a, m, ua, um, pending, depth + 1);
        refine(xm, xb, m, b, um, ub, pending, depth + 1);
    }

    const std::vector<Check>& checks_;
    const ArcLength& arc_;
    std::optional<std::array<double, 3>> line_;
    bool jerk_limit_ = false;  // a jerk check: every box encloses j
    AngularFrame frame_;
    // The last segment's end, where it joins the next piece of the timing.
    struct Carry {
        bool valid = false;
        std::size_t piece = 0;
        double s = 0;
        Interval u;
        PathBox path;
    } carry_;
    const PolynomialPiece<2>* timing_ = nullptr;
    const PolynomialPiece<3>* path_ = nullptr;
    Derivatives<2> timing_d_;  // of *timing_
    Derivatives<3> path_d_;    // of *path_
    Segment segment_;
    int boxes_ = 0;

    std::vector<double> upper_, lower_, when_;
};

}  // namespace

FastestCertificate certify_fastest(const FastestLimits& limits, const Timing& timing, const ArcLength& arc_length,
                                   std::span<const PathLocation> ends, const std::optional<std::array<double, 3>>& line) {
    std::vector<Check> checks;
    const char* axis_names[] = {"[0]", "[1]", "[2]"};
    if (limits.max_speed < INFINITY) checks.push_back({"max_speed", limits.max_speed, Check::speed, 0});
    for (int i = 0; i < 3; ++i) {
        if (limits.axis_speed[i] < INFINITY) {
            checks.push_back({std::string("axis_speed") + axis_names[i], limits.axis_speed[i], Check::axis_speed, i});
        }
    }
    if (limits.max_acceleration < INFINITY) checks.push_back({"max_acceleration", limits.max_acceleration, Check::acceleration, 0});
    for (int i = 0; i < 3; ++i) {
        if (limits.axis_acceleration[i] < INFINITY) {
            checks.push_back({std::string("axis_acceleration") + axis_names[i], limits.axis_acceleration[i], Check::axis_acceleration, i});
        }
    }
    if (limits.max_jerk < INFINITY) checks.push_back({"max_jerk", limits.max_jerk, Check::jerk, 0});
    if (limits.max_angular_speed < INFINITY) checks.push_back({"max_angular_speed", limits.max_angular_speed, Check::angular_speed, 0});
    if (limits.max_angular_acceleration < INFINITY) {
        checks.push_back({"max_angular_acceleration", limits.max_angular_acceleration, Check::angular_acceleration, 0});
    }

    // (The boxes carry the frame's rates only where it turns.)
    const auto run = [&](auto&& certifier) {
        const auto& pieces = timing.curve().pieces;
        const auto& starts = arc_length.piece_starts();
        ArcLengthHint hint;
        for (std::size_t p = 0; p < pieces.size(); ++p) {
            const PolynomialPiece<2>& piece = pieces[p];
            const double s0 = piece.coefficients[0][1], s1 = piece.has_end_value ? piece.end_value[1] : horner(piece, 1, 1);
            PathLocation a = ends.empty() ? arc_length.locate(s0, hint) : ends[p];
            PathLocation b = ends.empty() ? arc_length.locate(s1, hint, true) : ends[p + 1];
            if (b.piece > a.piece && b.x == 0) b = {b.piece - 1, 1};
            // One segment per path piece the timing piece crosses; x at each joint by bisection on s(x).
            double xa = 0;
            for (std::size_t q = a.piece; q <= b.piece; ++q) {
                double xb = 1;
                if (q < b.piece) {
                    double lo = xa, hi = 1;
                    for (int k = 0; k < 200 && hi - lo > 0; ++k) {
                        const double mid = lo + (hi - lo) / 2;
                        if (mid <= lo || mid >= hi) break;
                        (horner(piece, 1, mid) < starts[q + 1] ? lo : hi) = mid;
                    }
                    xb = hi;
                }
                Segment g;
                g.xa = xa, g.xb = xb, g.piece = q;
                g.ua = q == a.piece ? a.x : 0, g.ub = q == b.piece ? b.x : 1;
                // (s at the ends, for Newton's first guess: the piece's own, or the path piece's joints.)
                g.sa = q == a.piece ? s0 : starts[q], g.sb = q == b.piece ? s1 : starts[q + 1];
                // The ends of u widened by the rounding of the arc length's inverse.
                const double slack = 1e-12 * (g.ub - g.ua) + 1e-15;
                g.ua = std::max(0.0, g.ua - slack), g.ub = std::min(1.0, g.ub + slack);
                certifier.piece(piece, g);
                xa = xb;
            }
        }
        FastestCertificate out;
        for (std::size_t c = 0; c < checks.size(); ++c) {
            out.maxima.push_back({checks[c].key, checks[c].limit, certifier.largest(c), certifier.when(c)});
            const double r = certifier.ratio(c);
            // (omega scales as s', alpha as s'' and s'^2: they are corrected as speeds and accelerations.)
            double& kind = checks[c].kind == Check::speed || checks[c].kind == Check::axis_speed || checks[c].kind == Check::angular_speed
                               ? out.speed_ratio
                           : checks[c].kind == Check::jerk                                           ? out.jerk_ratio
                                                                                                     : out.acceleration_ratio;
            kind = std::max(kind, r);
        }
        return out;
    };
    if (limits.frame.aim != AngularFrame::Aim::none) return run(Certifier<true>(checks, arc_length, line, limits.frame));
    return run(Certifier<false>(checks, arc_length, line, limits.frame));
}

FastestCertificate estimate_fastest(const FastestLimits& limits, const Timing& timing, const ArcLength& arc_length,
                                   std::span<const PathGeometry> ends) {
    FastestCertificate out;
    TimingHint timing_hint;
    // Per piece, the ratios at its ends and middle: speed, axis speeds, |a|, axis accelerations, jerk,
    // |omega| (a speed, as it scales) and |alpha| (an acceleration).
    constexpr int kQuantities = 11;
    const auto& pieces = timing.curve().pieces;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        const auto& piece = pieces[p];
        const double t0 = piece.coefficients[0][0], t1 = piece.has_end_value ? piece.end_value[0] : horner(piece, 0, 1);
        double q[3][kQuantities];
        for (int k = 0; k < 3; ++k) {
            const double t = k == 2 ? t1 : t0 + (t1 - t0) * k / 2;
            const TimingJet jet = timing.at(t, timing_hint, k == 2);
            const PathGeometry g = k != 1 && !ends.empty() ? ends[p + k / 2]
                                                           : path_geometry(arc_length, arc_location(arc_length, jet.distance, k == 2));
            double a2 = 0;
            q[k][0] = std::abs(jet.speed) / limits.max_speed;
            for (int i = 0; i < 3; ++i) {
                const double a = g.tangent[i] * jet.acceleration + g.curvature[i] * (jet.speed * jet.speed);
                a2 += a * a;
                q[k][1 + i] = std::abs(g.tangent[i] * jet.speed) / limits.axis_speed[i];
                q[k][5 + i] = std::abs(a) / limits.axis_acceleration[i];
            }
            q[k][4] = std::sqrt(a2) / limits.max_acceleration;
            q[k][8] = std::abs(jet.jerk) / limits.max_jerk;
            const auto w = angular_rates(limits.frame, arc_length, jet.distance, k == 2, jet.speed, jet.acceleration);
            q[k][9] = w[0] / limits.max_angular_speed, q[k][10] = w[1] / limits.max_angular_acceleration;
        }
        for (int c = 0; c < kQuantities; ++c) {
            // The largest sample, or the vertex of the parabola through the three where it is a
            // maximum inside (the excess of a grid solution peaks between its nodes).
            const double y0 = q[0][c], y1 = q[1][c], y2 = q[2][c], curvature = y0 - 2 * y1 + y2;
            double r = std::max({y0, y1, y2});
            if (curvature < 0) {
                const double x = std::clamp((y0 - y2) / (2 * curvature), -1.0, 1.0);  // vertex, in half-widths from the middle
                const double vertex = y1 + x * (y2 - y0) / 2 + curvature * x * x / 2;
                // (The angular rates' vertex at most as far above the samples as the middle is above
                // the ends: where Omega or s'' change fast they are far from a parabola, whose vertex
                // then lies far above them; the certificate finds their peaks.)
                r = std::max(r, c < 9 ? vertex : std::min(vertex, r + std::max(0.0, y1 - std::max(y0, y2))));
            }
            double& kind = c < 4 || c == 9 ? out.speed_ratio : c < 8 || c == 10 ? out.acceleration_ratio : out.jerk_ratio;
            kind = std::max(kind, r);
        }
    }
    return out;
}

}  // namespace scriptmotion
