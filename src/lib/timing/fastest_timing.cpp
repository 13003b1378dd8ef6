#include "timing/fastest_timing.hpp"
#include "timing/fastest_angular.hpp"
#include "timing/fastest_certificate.hpp"
#include "timing/fastest_double_s.hpp"
#include "timing/fastest_jerk.hpp"
#include "timing/fastest_limits.hpp"
#include "timing/timing_builder.hpp"
#include "curve/path_builder.hpp"
#include "curve/polynomial.hpp"

#include <scriptmotion/curve/bspline.hpp>

#include <scriptmotion/base/number_format.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace scriptmotion {
namespace {

const std::string kKey = "timing.fastest";
// The certificate's bound, relative, for every limit (scriptmotion-spec(5) TIMING).
constexpr double kRounding = 1e-12;

// The limits of the spec, each positive and finite, at least one speed limit.
FastestLimits checked_limits(const FastestSpec& f, const SourceMap& source) {
    FastestLimits limits;
    const auto positive = [&](const std::optional<double>& v, const char* name, double& out) {
        if (!v) return;
        if (!(*v > 0) || !std::isfinite(*v)) {
            source.fail(kKey + "." + name, "expected a positive, finite limit, found " + number_text(*v));
        }
        out = *v;
    };
    const auto axes = [&](const std::optional<std::array<double, 3>>& v, const char* name, std::array<double, 3>& out) {
        if (!v) return;
        for (int i = 0; i < 3; ++i) {
            if (!((*v)[i] > 0) || !std::isfinite((*v)[i])) {
                source.fail(kKey + "." + name + "[" + std::to_string(i) + "]",
                            "expected a positive, finite limit, found " + number_text((*v)[i]) +
                                " (an axis without a limit takes a large one, e.g. 1e30)");
            }
        }
        out = *v;
    };
    positive(f.max_speed, "max_speed", limits.max_speed);
    positive(f.max_acceleration, "max_acceleration", limits.max_acceleration);
    positive(f.max_jerk, "max_jerk", limits.max_jerk);
    positive(f.max_angular_speed, "max_angular_speed", limits.max_angular_speed);
    positive(f.max_angular_acceleration, "max_angular_acceleration", limits.max_angular_acceleration);
    axes(f.axis_speed, "axis_speed", limits.axis_speed);
    axes(f.axis_acceleration, "axis_acceleration", limits.axis_acceleration);
    if (!f.max_speed && !f.axis_speed) {
        source.fail(kKey, "expected a speed limit, 'max_speed' or 'axis_speed' (without one the fastest timing has "
                          "no finite speed)");
    }
    for (const char* name : {"start_speed", "end_speed"}) {
        const double v = std::string(name) == "start_speed" ? f.start_speed : f.end_speed;
        if (!(v >= 0)) source.fail(kKey + "." + name, "expected a speed >= 0 along the path, found " + number_text(v));
    }
    limits.start_speed = f.start_speed;
    limits.end_speed = f.end_speed;
    return limits;
}

// The grid in s: max(3000, 30 x spans) even intervals, each cut into as many equal parts as
// needed for the path to turn by at most kTurn over each (up to 64), and the places where a tangent
// component T_i is zero (there the axis acceleration limit alone caps the speed, |K_i| x <= A_i,
// in a dip of the maximum velocity curve too narrow for an even grid) and the path's piece
// joints, all exact by arc length.
constexpr double kTurn = 0.02;  // radians

// `located`: for each node, where it is on the path and its geometry where the even grid
// located it already (else not located).
struct GridNode {
    double s = 0;
    bool located = false;
    PathLocation where;
    PathGeometry geometry;
    // (At equal s, a located node first: it is the one kept.)
    bool operator<(const GridNode& o) const { return s < o.s || (s == o.s && located && !o.located); }
};

std::vector<double> grid_nodes(const ArcLength& arc_length, const FastestLimits& limits,
                               std::vector<GridNode>* located = nullptr) {
    const auto& pieces = arc_length.path().pieces;
    const double length = arc_length.length();
    const std::size_t n = std::max<std::size_t>(3000, 30 * pieces.size());
    std::vector<GridNode> s;
    const double even = length / static_cast<double>(n);
    double before = 0;  // the curvature at the previous even node
    GridNode last;      // the path's end
    for (std::size_t j = 0; j <= n; ++j) {
        const double here = j == n ? length : length * static_cast<double>(j) / static_cast<double>(n);
        const PathLocation where = arc_location(arc_length, here);
        const PathGeometry geometry = path_geometry(arc_length, where);
        const auto& k = geometry.curvature;
        const double kappa = std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]);
        if (j > 0) {
            // Where the path turns by more than kTurn over an interval, the interval is cut finer.
            const double previous = s.back().s, parts = std::min(64.0, std::ceil(std::max(kappa, before) * even / kTurn));
            for (double q = 1; q < parts; ++q) s.push_back({previous + (here - previous) * q / parts, false, {}, {}});
        }
        s.push_back({here, true, where, geometry});
        before = kappa;
        if (j == n) last = s.back();
    }
    const std::size_t even_part = s.size();  // (in order, to rounding)
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        s.push_back({arc_length.piece_starts()[p], false, {}, {}});
        for (int i = 0; i < 3; ++i) {
            Polynomial c;
            c.degree = pieces[p].degree;
            for (int k = 0; k <= c.degree; ++k) c.c[k] = pieces[p].coefficients[k][i];
            for (double x : real_roots(c.derivative(), 0, 1)) s.push_back({arc_length.at({p, x}), false, {}, {}});
        }
    }
    // (Nodes at equal s that neither comes first in are equal, so any sort gives these.)
    const auto middle = s.begin() + static_cast<std::ptrdiff_t>(even_part);
    if (std::is_sorted(s.begin(), middle)) {
        std::sort(middle, s.end());
        std::inplace_merge(s.begin(), middle, s.end());
    } else {
        std::sort(s.begin(), s.end());
    }
    if (limits.frame.aim != AngularFrame::Aim::none) {
        std::vector<double> at(s.size());
        for (std::size_t j = 0; j < s.size(); ++j) at[j] = s[j].s;
        for (const double v : angular_nodes(limits, arc_length, at)) s.push_back({v, false, {}, {}});
        std::sort(s.begin(), s.end());
    }
    // Nodes closer than 1e-4 of an even interval are one (the first kept; the ends exact): a
    // shorter piece's duration would carry the rounding of its end times.
    const double close = 1e-4 * even;
    std::vector<double> out{0};
    if (located) *located = {s.front().s == 0 ? s.front() : GridNode{}};
    for (const GridNode& v : s) {
        if (v.s > out.back() + close && v.s < length - close) {
            out.push_back(v.s);
            if (located) located->push_back(v);
        }
    }
    out.push_back(length);
    if (located) located->push_back(last);
    return out;
}

// s(t) piecewise quadratic on the grid, C1, as a quadratic B-spline in v = t with simple knots
// at the grid times: its control points are the middle Bezier points of the pieces,
// (t_j + h_j / 2, s_j + v_j h_j / 2) (the Greville abscissae: t is linear in v on every piece),
// and the ends; the joints are the B-spline's own, so s' is continuous by construction.
TimingSpec quadratic_timing(double start, const std::vector<double>& s, const std::vector<double>& v,
                            const std::vector<double>& h) {
    TimingSpec out;
    out.form = TimingSpec::Form::bspline;
    out.degree = 2;
    const std::size_t n = h.size();
    std::vector<double> t(n + 1, start);
    for (std::size_t j = 0; j < n; ++j) t[j + 1] = t[j] + h[j];
    out.knots = {t[0], t[0], t[0]};
    out.points.push_back({t[0], s[0]});
    for (std::size_t j = 0; j < n; ++j) {
        const double hj = t[j + 1] - t[j];
        // (Within [s_j, s_j+1]: into a stop, v_j h_j / 2 is the interval's length, which it may round above.)
        out.points.push_back({t[j] + hj / 2, std::clamp(s[j] + v[j] * hj / 2, s[j], s[j + 1])});
        const int copies = j + 1 == n ? 3 : 1;
        for (int c = 0; c < copies; ++c) out.knots.push_back(t[j + 1]);
    }
    out.points.push_back({t[n], s[n]});
    return out;
}

// Constant-jerk phases as a cubic B-spline in v = t with triple knots: its control points are
// each phase's Bezier points (s'' continuous to rounding, s''' jumping at the knots).
TimingSpec cubic_timing(double start, double length, double v0, const std::vector<JerkPhase>& phases) {
    TimingSpec out;
    out.form = TimingSpec::Form::bspline;
    out.degree = 3;
    double t = start, s = 0, v = v0, a = 0;
    out.knots = {t, t, t, t};
    out.points.push_back({t, 0});
    for (std::size_t k = 0; k < phases.size(); ++k) {
        const double h = phases[k].duration, j = phases[k].jerk;
        const double t1 = k + 1 == phases.size() ? start + [&] {
            double sum = 0;
            for (const JerkPhase& p : phases) sum += p.duration;
            return sum;
        }() : t + h;
        // (Each s within [s, s1] and s1 within the path: the sums may round past the path's end.)
        const double s1 = k + 1 == phases.size() ? length : std::clamp(s + v * h + a * h * h / 2 + j * h * h * h / 6, s, length);
        const double span = t1 - t, inner = std::clamp(s + v * h / 3, s, s1);
        out.points.push_back({t + span / 3, inner});
        out.points.push_back({t1 - span / 3, std::clamp(s + 2 * v * h / 3 + a * h * h / 6, inner, s1)});
        out.points.push_back({t1, s1});
        const int copies = k + 1 == phases.size() ? 4 : 3;
        for (int c = 0; c < copies; ++c) out.knots.push_back(t1);
        v += a * h + j * h * h / 2;
        a += j * h;
        s = s1;
        t = t1;
    }
    return out;
}

// The cubic piece through the Bezier points p[0..3] (t, s) as the runtime builds it (the piece
// of a spline with triple knots depends on its own points alone).
PiecewisePolynomial<2> built_piece(const std::array<double, 2>* p) {
    BSpline<2> piece;
    piece.degree = 3;
    piece.knots = {p[0][0], p[0][0], p[0][0], p[0][0], p[3][0], p[3][0], p[3][0], p[3][0]};
    piece.points.assign(p, p + 4);
    return to_piecewise(piece);
}

// The largest |s'''| of a built cubic piece, as the runtime evaluates it.
double built_jerk(const PiecewisePolynomial<2>& curve) {
    const double begin = curve.pieces[0].begin, end = curve.pieces[0].end;
    const Timing timing(curve);
    TimingHint hint;
    double out = 0;
    for (const double x : {0.0, 0.5, 1.0}) out = std::max(out, std::abs(timing.at(begin + (end - begin) * x, hint, x == 1).jerk));
    return out;
}

// Where s decreases on a runtime piece, as build_motion's check finds it (timing_builder.cpp:
// the sign of ds/dx in the middle of each interval between its roots): -1 in the piece's first
// half, 1 in its second, 0 nowhere.
int reversal(const PolynomialPiece<2>& piece) {
    Polynomial s;
    s.degree = piece.degree;
    for (int k = 0; k <= s.degree; ++k) s.c[k] = piece.coefficients[k][1];
    const Polynomial ds = s.derivative();
    // A linear ds/dx at least 0 at both ends is so everywhere, in rounded arithmetic too (each
    // rounded operation is monotone): no roots to look for.
    if (ds.degree <= 1 && ds(0) >= 0 && ds(1) >= 0) return 0;
    std::vector<double> cuts = real_roots(ds, 0, 1);
    cuts.insert(cuts.begin(), 0.0);
    cuts.push_back(1.0);
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double middle = (cuts[i] + cuts[i + 1]) / 2;
        if (cuts[i + 1] > cuts[i] && ds(middle) < 0) return middle < 0.5 ? -1 : 1;
    }
    return 0;
}

// The rounding of a phase's control points (absolute, of the order of the path's length) over
// its duration cubed can put its jerk above J, and into a stop it can make s decrease (inner
// points out of order, or the power basis's ds/dt a few ulps below 0): each phase's end s (the
// last phase's third point, its end being the path's end) is moved by up to 64 ulps to the
// nearest value whose points are in order, whose built piece does not reverse and whose built
// jerk is within J (1 + 1e-13), or else the ordered one with the least jerk.
void settle_jerk(TimingSpec& timing, double J) {
    const std::size_t phases = (timing.points.size() - 1) / 3;
    for (std::size_t k = 0; k < phases; ++k) {
        std::array<double, 2>* p = &timing.points[3 * k];
        double& free = k + 1 == phases ? p[2][1] : p[3][1];
        const double base = free, first = p[1][1];
        double best = free, best_first = first, least = INFINITY;
        bool ordered_best = false;
        // Into a stop at the end (all of the last phase's inner points at the path's end, ds/dt a
        // double root there), the first inner point too is lowered by up to 8 ulps.
        for (int lowered = 0; lowered <= (k + 1 == phases ? 8 : 0) && !(ordered_best && least <= J * (1 + 1e-13)); ++lowered) {
        p[1][1] = first;
        for (int q = 0; q < lowered; ++q) p[1][1] = std::nextafter(p[1][1], -INFINITY);
        for (int m = 0; m <= 128; ++m) {
            const int steps = (m + 1) / 2 * (m % 2 ? 1 : -1);
            double v = base;
            for (int q = 0; q < std::abs(steps); ++q) v = std::nextafter(v, steps > 0 ? INFINITY : -INFINITY);
            free = v;
            const PiecewisePolynomial<2> curve = built_piece(p);
            const bool ordered = p[0][1] <= p[1][1] && p[1][1] <= p[2][1] && p[2][1] <= p[3][1] &&
                                 (k + 1 == phases || p[3][1] <= p[4][1]) && reversal(curve.pieces[0]) == 0;
            const double j = built_jerk(curve);
            if ((ordered && !ordered_best) || (ordered == ordered_best && j < least)) {
                least = j, best = v, best_first = p[1][1], ordered_best = ordered;
            }
            if (ordered && j <= J * (1 + 1e-13)) break;
        }
        }
        free = best;
        p[1][1] = best_first;
    }
}

// The control points' s are non-decreasing, but the runtime's power-basis coefficients of a piece
// that ends (or starts) at rest round, and ds/dt can then be a few ulps below 0 at its end: the
// piece's middle point is moved by ulps (down for its end, up for its start) until no piece of
// the built quadratic timing decreases (at most 64 rounds; the certificate runs on the result).
// (settle_jerk does this for the cubic one, whose jerk it must keep.) The built curve of the
// result where its last round built it (none moved), else empty.
PiecewisePolynomial<2> settle_monotone(TimingSpec& timing) {
    if (timing.degree != 2) return {};
    for (int round = 0; round < 64; ++round) {
        BSpline<2> spline;
        spline.degree = timing.degree;
        spline.knots = timing.knots;
        spline.points.assign(timing.points.begin(), timing.points.end());
        PiecewisePolynomial<2> curve = to_piecewise(spline);
        bool moved = false;
        for (std::size_t j = 0; j < curve.pieces.size(); ++j) {
            const int where = reversal(curve.pieces[j]);
            if (where == 0) continue;
            double& s = timing.points[j + 1][1];  // the piece's middle point (simple knots)
            s = std::nextafter(s, where > 0 ? -INFINITY : INFINITY);
            moved = true;
        }
        if (!moved) return curve;
    }
    return {};
}

}  // namespace

// (to_piecewise of the spline: one cycle, so `returns` is moot.)
Timing runtime_timing(const TimingSpec& timing) {
    BSpline<2> spline;
    spline.degree = timing.degree;
    spline.knots = timing.knots;
    spline.points.assign(timing.points.begin(), timing.points.end());
    return Timing(to_piecewise(spline), 1, true);
}

namespace {

// Every t of a bspline timing moved to start + lambda (t - start).
void stretch(TimingSpec& timing, double start, double lambda) {
    for (auto& p : timing.points) p[0] = start + (p[0] - start) * lambda;
    for (double& k : timing.knots) k = start + (k - start) * lambda;
}

// A speed found on the grid, to the 4 digits the grid resolves.
std::string approximately(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", v);
    return text;
}

std::string location(double s, double length) {
    return "at s = " + number_text(s) + " of the path's " + number_text(length);
}

}  // namespace

FastestPlan solve_fastest(const TimingSpec& spec, const ArcLength& arc_length, bool closed_path,
                          const RotationSpec& rotation, const SourceMap& source, PiecewisePolynomial<2>* curve) {
    (void)closed_path;
    if (spec.repeat != 1) {
        source.fail("timing.repeat", "repeat is not allowed with timing.fastest (it solves one motion from start to end)");
    }
    if (rotation.form == RotationSpec::Form::through) {
        source.fail("rotation.through", "rotation keys at absolute times cannot be combined with timing.fastest, whose "
                                        "duration is solved for: use follow_path, look_at or fixed, or a timing with "
                                        "a known duration");
    }
    FastestLimits limits = checked_limits(spec.fastest, source);
    limits.frame = angular_frame(spec.fastest, rotation, source);
    const double length = arc_length.length(), start = spec.fastest.start;
    std::vector<GridNode> located;
    const std::vector<double> s = grid_nodes(arc_length, limits, &located);
    const std::size_t n = s.size() - 1;
    std::vector<PathGeometry> grid(n + 1);
    std::vector<PathLocation> nodes(n + 1);  // where the grid's s are on the path
    bool straight = true;  // zero curvature and one direction everywhere (to rounding)
    for (std::size_t j = 0; j <= n; ++j) {
        nodes[j] = located[j].located ? located[j].where : arc_location(arc_length, s[j]);
        grid[j] = located[j].located ? located[j].geometry : path_geometry(arc_length, nodes[j]);
        add_frame_rates(limits.frame, arc_length, s[j], grid[j]);
        const auto &k = grid[j].curvature, &t = grid[j].tangent, &t0 = grid[0].tangent;
        straight = straight && std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]) * length <= 1e-12 &&
                   t[0] * t0[0] + t[1] * t0[1] + t[2] * t0[2] >= 1 - 1e-12;
    }
    prepare_angular_grid(limits.frame, limits, arc_length, s, grid, source);
    for (const bool at_start : {true, false}) {
        const double v = at_start ? limits.start_speed : limits.end_speed, bound = speed_bound(limits, grid[at_start ? 0 : n]);
        if (v > bound) {
            source.fail(kKey + (at_start ? ".start_speed" : ".end_speed"),
                        "the speed " + number_text(v) + " is above the speed limit " + number_text(bound) +
                            " of max_speed and axis_speed" +
                            (limits.frame.aim != AngularFrame::Aim::none ? " and max_angular_speed " : " ") +
                            (at_start ? "at the start" : "at the end") + " of the path");
        }
    }

    FastestPlan plan;
    const bool rest_to_rest = limits.start_speed == 0 && limits.end_speed == 0;
    const FastestLimits given = limits;
    std::array<double, 3> line{};  // a straight line with jerk: its V, A and J
    if (limits.max_jerk < INFINITY) {
        // A curved path: the no-jerk optimum smoothed and scaled (fastest_jerk.hpp).
        if (!straight) return solve_curved_jerk(spec, arc_length, closed_path, rotation, source, limits);
        // A straight line: every limit is one on s alone.
        double V = limits.max_speed, A = limits.max_acceleration;
        for (int i = 0; i < 3; ++i) {
            const double t = std::abs(grid[0].tangent[i]);
            if (t > 0) V = std::min(V, limits.axis_speed[i] / t), A = std::min(A, limits.axis_acceleration[i] / t);
        }
        if (!(A < INFINITY)) source.fail(kKey + ".max_jerk", "max_jerk needs an acceleration limit too (max_acceleration or axis_acceleration)");
        line = {V, A, limits.max_jerk};
    }
    // The straight line's profile for its limits (V, A, J).
    const auto solve_line = [&] {
        const DoubleS profile = double_s(length, limits.start_speed, limits.end_speed, line[0], line[1], line[2]);
        if (!profile.refused.empty()) source.fail(kKey, profile.refused);
        plan.timing = cubic_timing(start, length, limits.start_speed, profile.phases);
        settle_jerk(plan.timing, limits.max_jerk);
        plan.method = "the time-optimal jerk-limited profile of a straight line (" + std::to_string(profile.phases.size()) +
                      " constant-jerk phases, peak speed " + number_text(profile.peak_speed) + ")";
    };
    if (limits.max_jerk < INFINITY) solve_line();
    bool solve = limits.max_jerk == INFINITY;  // (again, after the limits are lowered)
    double margin = limits.max_jerk < INFINITY ? 1e-13 : 1e-10;  // of each correction, relative
    for (int attempt = 0; attempt < 12; ++attempt) {
        if (solve) {
            solve = false;
            PhasePlaneFailure failure;
            const PhasePlaneProfile profile = solve_phase_plane(limits, grid, s, failure);
            if (failure.failed) {
                source.fail(kKey + (failure.at_start ? ".start_speed" : ".end_speed"),
                            std::string(failure.at_start ? "the start speed " + number_text(limits.start_speed)
                                                         : "the end speed " + number_text(limits.end_speed)) +
                                " cannot be met " + location(failure.s, length) + ": the acceleration limits allow at most about " +
                                approximately(failure.reachable) +
                                (failure.at_start ? " there (the body could not slow down in time)"
                                                  : " there (from the start speed, within the path)"));
            }
            std::vector<double> v(n + 1), h(n);
            for (std::size_t j = 0; j <= n; ++j) v[j] = std::sqrt(profile.squared_speed[j]);
            for (std::size_t j = 0; j < n; ++j) {
                if (!(v[j] + v[j + 1] > 0)) {
                    source.fail(kKey, "the limits force the body to stop " + location(s[j], length) +
                                          " and stay there (a corner of the path where the acceleration limits allow no "
                                          "speed)");
                }
                h[j] = 2 * (s[j + 1] - s[j]) / (v[j] + v[j + 1]);
            }
            plan.timing = quadratic_timing(start, s, v, h);
            plan.method = "phase-plane forward/backward passes on " + std::to_string(n) +
                          " intervals of s (s'' constant on each)";
        }
        if (rest_to_rest && limits.max_jerk == INFINITY && attempt == 0) {
            // The grid's excess between its nodes, estimated and stretched away before the
            // certificate (whose one pass is the cost), which then proves or corrects it.
            const Timing solved = runtime_timing(plan.timing);
            const FastestCertificate e = estimate_fastest(given, solved, arc_length,
                                                          solved.curve().pieces.size() == n ? std::span<const PathGeometry>(grid)
                                                                                            : std::span<const PathGeometry>());
            // (Its excess taken 2% larger: the samples miss a little of the peaks, and a second
            // certificate pass costs more than the 1e-5 or so of the duration this gives away.)
            const auto larger = [](double r) { return 1 + 1.02 * std::max(0.0, r - 1); };
            const double lambda = std::max({larger(e.speed_ratio), std::sqrt(larger(e.acceleration_ratio)), 1.0});
            if (lambda > 1) stretch(plan.timing, start, lambda * (1 + margin));
        }
        PiecewisePolynomial<2> settled = settle_monotone(plan.timing);
        const Timing timing = settled.pieces.empty() ? runtime_timing(plan.timing) : Timing(std::move(settled), 1, true);
        const FastestCertificate c =
            certify_fastest(given, timing, arc_length, timing.curve().pieces.size() == n && limits.max_jerk == INFINITY
                                                           ? std::span<const PathLocation>(nodes)  // one piece per interval
                                                           : std::span<const PathLocation>(),
                            straight ? std::optional(grid[0].tangent) : std::nullopt);
        // Within kRounding of every limit: what rounding of the solved numbers leaves.
        if (c.speed_ratio <= 1 + kRounding && c.acceleration_ratio <= 1 + kRounding && c.jerk_ratio <= 1 + kRounding) {
            plan.duration = timing.end() - timing.begin();
            plan.maxima = c.maxima;
            if (curve) *curve = timing.curve();
            return plan;
        }
        if (rest_to_rest && limits.max_jerk == INFINITY) {
            // s(start + (t - start) / lambda): speeds / lambda, accelerations / lambda^2, jerk / lambda^3.
            // The margin grows fourfold per attempt: each stretch rounds the pieces' durations anew.
            const double lambda = std::max({c.speed_ratio, std::sqrt(c.acceleration_ratio), std::cbrt(c.jerk_ratio), 1.0});
            stretch(plan.timing, start, lambda * (1 + margin));
            margin *= 4;
        } else if (limits.max_jerk == INFINITY) {
            // Given end speeds: the limits shrink by the measured excess instead.
            const double vs = 1 / std::max(1.0, c.speed_ratio) / (1 + margin);
            const double as = 1 / std::max(1.0, c.acceleration_ratio) / (1 + margin);
            margin *= 4;
            limits.max_speed *= vs;
            limits.max_acceleration *= as;
            for (int i = 0; i < 3; ++i) limits.axis_speed[i] *= vs, limits.axis_acceleration[i] *= as;
            limits.max_angular_speed *= vs, limits.max_angular_acceleration *= as;
            limits.start_speed = std::min(limits.start_speed, speed_bound(limits, grid[0]));
            limits.end_speed = std::min(limits.end_speed, speed_bound(limits, grid[n]));
            solve = true;
            if (limits.start_speed != given.start_speed || limits.end_speed != given.end_speed) {
                source.fail(kKey, "the start or end speed is at a speed limit, which the solved timing could not certify "
                                  "within rounding; lower it slightly");
            }
        } else {
            // A straight line with given end speeds: its own limits lowered by the excess.
            line[0] /= std::max(1.0, c.speed_ratio) * (1 + margin);
            line[1] /= std::max(1.0, c.acceleration_ratio) * (1 + margin);
            line[2] /= std::max(1.0, c.jerk_ratio) * (1 + margin);
            margin *= 4;
            solve_line();
        }
    }
    source.fail(kKey, "the solved timing could not be certified within the limits (a bug: please report the spec)");
}

FastestPlan plan_fastest(const Spec& spec) {
    const SourceMap& source = spec.source;
    if (!spec.path) source.fail("", "missing key 'path' (timing.fastest solves the timing of a path + timing spec)");
    if (!spec.timing || spec.timing->form != TimingSpec::Form::fastest) {
        source.fail("timing", "expected timing.fastest: there is nothing to plan in another timing form");
    }
    Diagnostics warnings;
    const CheckedPath path = build_path(*spec.path, source, warnings);
    return solve_fastest(*spec.timing, ArcLength(path.path), spec.path->closed, spec.rotation, source);
}

}  // namespace scriptmotion
