#include "timing/fastest_jerk.hpp"
#include "timing/fastest_angular.hpp"
#include "timing/fastest_certificate.hpp"
#include "timing/fastest_timing.hpp"
#include "timing/timing_builder.hpp"

#include <scriptmotion/base/number_format.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace scriptmotion {
namespace {

const std::string kKey = "timing.fastest";
constexpr double kRounding = 1e-12;  // the certificate's bound, relative (scriptmotion-spec(5) TIMING)
// The widths: the no-jerk duration D0 times 2^(-k/2), k = 0..34 (down to 2^-17 D0, 8e-6 D0); a
// width whose shortest phases could not carry its jerk (below) ends the list.
constexpr int kWidths = 35;
// The shortest phase kept: the rounding of a phase's control points (a few ulps of the length L)
// over its duration cubed is jerk noise, kept below 1e-4 of the candidate's jerk scale
// (range of s'' / width) by phases of at least cbrt(kNoise L / scale).
constexpr double kNoise = 1e-10;

// The no-jerk timing's speed: linear between its knots (the slope between consecutive
// Greville control points of a quadratic B-spline is its derivative at the knot between them).
struct BaseSpeed {
    std::vector<double> t, v;  // knots t_0..t_n, speeds there (0 at both ends: rest to rest)

    explicit BaseSpeed(const TimingSpec& base) {
        const auto& p = base.points;
        const std::size_t n = p.size() - 2;
        for (std::size_t j = 0; j <= n; ++j) {
            t.push_back(base.knots[j + 2]);
            v.push_back(j == 0 || j == n ? 0.0 : (p[j + 1][1] - p[j][1]) / (p[j + 1][0] - p[j][0]));
        }
    }
    // The speed at times that increase from call to call (cursor: the interval of the last one).
    double at(double time, std::size_t& cursor) const {
        if (!(time > t.front()) || !(time < t.back())) return 0;
        while (t[cursor + 1] < time) ++cursor;
        const double h = t[cursor + 1] - t[cursor];
        return v[cursor] + (v[cursor + 1] - v[cursor]) * ((time - t[cursor]) / h);
    }
};

// One constant-jerk phase and the state at its start.
struct Phase {
    double t = 0, h = 0, jerk = 0;
    double s = 0, v = 0, a = 0;
};

// The state integrated over the phases from rest at s = 0; the end state (s, v, a).
std::array<double, 3> integrate(std::vector<Phase>& phases) {
    double s = 0, v = 0, a = 0;
    for (Phase& p : phases) {
        p.s = s, p.v = v, p.a = a;
        const double h = p.h, j = p.jerk;
        s += v * h + a * h * h / 2 + j * h * h * h / 6;
        v += a * h + j * h * h / 2;
        a += j * h;
    }
    return {s, v, a};
}

// The jerk of every phase corrected by c0 + c1 x + c2 x^2 (x: the phase's middle, 0..1 over
// the motion) so that the end state is (length, 0, 0): three linear equations (the effect of
// each term on the end acceleration, speed and position), by Cramer's rule.
void correct_end(std::vector<Phase>& phases, double length, const std::array<double, 3>& end) {
    const double t0 = phases.front().t, e = phases.back().t + phases.back().h, d = e - t0;
    double m[3][3] = {};
    for (const Phase& p : phases) {
        const double mid = p.t + p.h / 2, x = (mid - t0) / d, left = e - mid;
        const double effect[3] = {p.h, p.h * left, p.h * (left * left / 2 + p.h * p.h / 24)};
        for (int r = 0; r < 3; ++r) {
            double power = 1;
            for (int c = 0; c < 3; ++c) m[r][c] += effect[r] * power, power *= x;
        }
    }
    const double rhs[3] = {-end[2], -end[1], length - end[0]};
    const auto det = [](const double a[3][3]) {
        return a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    };
    const double whole = det(m);
    if (!(std::abs(whole) > 0)) return;
    double c[3];
    for (int k = 0; k < 3; ++k) {
        double a[3][3];
        for (int r = 0; r < 3; ++r) {
            for (int q = 0; q < 3; ++q) a[r][q] = q == k ? rhs[r] : m[r][q];
        }
        c[k] = det(a) / whole;
    }
    for (Phase& p : phases) {
        const double x = (p.t + p.h / 2 - t0) / d;
        p.jerk += c[0] + x * (c[1] + x * c[2]);
    }
}

// Into the stop at the end (s - L a triple root of the last piece), the rounding of its power
// basis can make ds/dt a few ulps below 0 just before the end: its second inner point (and the
// first, to keep them in order) is lowered by ulps, up to 64, until build_timing() no longer
// warns that s decreases on it (a piece between triple knots depends on its own points alone;
// its power basis on the times too, so this is done on the scaled timing).
void settle_stop(TimingSpec& timing) {
    const std::size_t n = timing.points.size();
    TimingSpec last = timing;
    last.points.assign(timing.points.end() - 4, timing.points.end());
    last.knots.assign(timing.knots.end() - 8, timing.knots.end());
    const double second = last.points[2][1];
    for (int q = 0; q <= 64; ++q) {
        last.points[2][1] = second;
        for (int k = 0; k < q; ++k) last.points[2][1] = std::nextafter(last.points[2][1], -INFINITY);
        last.points[1][1] = std::min(last.points[1][1], last.points[2][1]);
        Diagnostics warnings;
        build_timing(last, last.points[3][1], false, SourceMap{}, warnings);
        if (warnings.empty()) break;
    }
    timing.points[n - 3] = last.points[1];
    timing.points[n - 2] = last.points[2];
}

// The Bezier points (t, s) of phase k as cubic_spline() gives them: from its start state; the
// last ends at the path's end; every s within its phase, in order.
std::array<std::array<double, 2>, 4> bezier(const std::vector<Phase>& phases, std::size_t k, double length) {
    const Phase& p = phases[k];
    const bool last = k + 1 == phases.size();
    const double t1 = last ? p.t + p.h : phases[k + 1].t, h = p.h;
    const double s0 = k == 0 ? 0 : std::clamp(p.s, phases[k - 1].s, length);
    const double s1 = last ? length : std::clamp(phases[k + 1].s, p.s, length);
    const double inner = std::clamp(p.s + p.v * h / 3, p.s, s1);
    return {{{p.t, s0}, {p.t + h / 3, inner}, {t1 - h / 3, std::clamp(p.s + 2 * p.v * h / 3 + p.a * h * h / 6, inner, s1)}, {t1, s1}}};
}

// The phases as a cubic B-spline in v = t with triple knots (bezier() of each).
TimingSpec cubic_spline(const std::vector<Phase>& phases, double length) {
    TimingSpec out;
    out.form = TimingSpec::Form::bspline;
    out.degree = 3;
    out.knots.assign(4, phases.front().t);
    out.points.push_back({phases.front().t, 0});
    for (std::size_t k = 0; k < phases.size(); ++k) {
        const auto b = bezier(phases, k, length);
        out.points.insert(out.points.end(), b.begin() + 1, b.end());
        out.knots.insert(out.knots.end(), k + 1 == phases.size() ? 4 : 3, b[3][0]);
    }
    return out;
}

// The base smoothed by a box of width w: s_w'' = (s0'(t) - s0'(t - w)) / w, piecewise linear
// with corners at the base's knots and at those + w; corners closer than the shortest phase to
// the last kept one are dropped (s_w'' interpolated between the kept ones: within the range of
// the exact one, and so is its jerk), then the end state corrected. Empty where the width is
// too short for its own jerk (kNoise).
std::vector<Phase> smoothed(const BaseSpeed& base, double w, double length) {
    const std::vector<double>& t = base.t;
    const std::size_t n = t.size() - 1;
    double lo = 0, hi = 0;
    for (std::size_t j = 0; j < n; ++j) {
        const double u = (base.v[j + 1] - base.v[j]) / (t[j + 1] - t[j]);
        lo = std::min(lo, u), hi = std::max(hi, u);
    }
    const double shortest = std::cbrt(kNoise * length * w / (hi - lo));
    if (!(shortest <= w / 4)) return {};
    const double end = t[n] + w;
    std::vector<double> corners{t[0]};
    for (std::size_t i = 1, k = 0; i <= n || k < n;) {
        // The next corner of the two increasing lists t_i and t_k + w.
        const double next = i <= n && (k >= n || t[i] <= t[k] + w) ? t[i++] : t[k++] + w;
        if (next - corners.back() >= shortest && end - next >= shortest) corners.push_back(next);
    }
    corners.push_back(end);
    std::vector<double> a(corners.size(), 0.0);
    std::size_t now = 0, before = 0;
    for (std::size_t q = 1; q + 1 < corners.size(); ++q) {
        const double here = base.at(corners[q], now);
        a[q] = (here - base.at(corners[q] - w, before)) / w;
    }
    // Corners where s'' does not bend (to 1e-9 of the jerk scale: a cruise, a stretch of one
    // s'') are dropped too: fewer pieces, the same motion.
    const double bend = 1e-9 * (hi - lo) / w;
    std::vector<double> kept{corners[0]}, kept_a{a[0]};
    for (std::size_t q = 1; q + 1 < corners.size(); ++q) {
        const double left = (a[q] - kept_a.back()) / (corners[q] - kept.back()), right = (a[q + 1] - a[q]) / (corners[q + 1] - corners[q]);
        if (std::abs(left - right) > bend) kept.push_back(corners[q]), kept_a.push_back(a[q]);
    }
    kept.push_back(corners.back()), kept_a.push_back(a.back());
    std::vector<Phase> phases(kept.size() - 1);
    for (std::size_t q = 0; q + 1 < kept.size(); ++q) {
        phases[q].t = kept[q];
        phases[q].h = kept[q + 1] - kept[q];
        phases[q].jerk = (kept_a[q + 1] - kept_a[q]) / phases[q].h;
    }
    // (Two rounds: the second removes what the rounding of the first left.)
    for (int round = 0; round < 2; ++round) correct_end(phases, length, integrate(phases));
    integrate(phases);
    return phases;
}

// t moved to start + lambda (t - start) in every knot and point.
TimingSpec scaled(TimingSpec timing, double start, double lambda) {
    for (auto& p : timing.points) p[0] = start + (p[0] - start) * lambda;
    for (double& k : timing.knots) k = start + (k - start) * lambda;
    return timing;
}

// The limits of one kind scaled by f (speed: max_speed, axis_speed and max_angular_speed; else
// the accelerations, max_angular_acceleration among them: alpha scales as s'' and s'^2).
void scale_kind(FastestLimits& l, bool speed, double f) {
    if (speed) {
        l.max_speed *= f;
        for (double& v : l.axis_speed) v *= f;
        l.max_angular_speed *= f;
    } else {
        l.max_acceleration *= f;
        for (double& a : l.axis_acceleration) a *= f;
        l.max_angular_acceleration *= f;
    }
}


// The candidate at a point of a phase tau into it: (s, s', s'', s''').
std::array<double, 4> state_at(const Phase& p, double tau) {
    return {p.s + tau * (p.v + tau * (p.a / 2 + tau * p.jerk / 6)), p.v + tau * (p.a + tau * p.jerk / 2), p.a + tau * p.jerk, p.jerk};
}

// The ratios of one state (s', s'', s''') where the path is g: v / limit, a / limit, and |j . T|
// = |s''' - |K|^2 s'^3| (T . C_sss = -|K|^2), a lower bound of |j|.
void sample(SampledRatios& out, const FastestLimits& l, const std::array<double, 4>& x, const PathGeometry& g, bool jerk) {
    const double v = x[1], v2 = v * v, acceleration = x[2];
    double k2 = 0;
    for (int i = 0; i < 3; ++i) k2 += g.curvature[i] * g.curvature[i];
    out.speed_ratio = std::max(out.speed_ratio, std::abs(v) / l.max_speed);
    out.acceleration_ratio = std::max(out.acceleration_ratio, std::sqrt(acceleration * acceleration + k2 * v2 * v2) / l.max_acceleration);
    for (int i = 0; i < 3; ++i) {
        out.speed_ratio = std::max(out.speed_ratio, std::abs(g.tangent[i] * v) / l.axis_speed[i]);
        out.acceleration_ratio = std::max(out.acceleration_ratio, std::abs(g.tangent[i] * acceleration + g.curvature[i] * v2) / l.axis_acceleration[i]);
    }
    // omega = Omega s', alpha = Omega s'' + Omega_s s'^2 (zero without a turning frame).
    double w2 = 0, alpha2 = 0;
    for (int i = 0; i < 3; ++i) {
        const double alpha = g.angular[i] * acceleration + g.angular_rate[i] * v2;
        w2 += g.angular[i] * g.angular[i], alpha2 += alpha * alpha;
    }
    out.speed_ratio = std::max(out.speed_ratio, std::sqrt(w2) * std::abs(v) / l.max_angular_speed);
    out.acceleration_ratio = std::max(out.acceleration_ratio, std::sqrt(alpha2) / l.max_angular_acceleration);
    if (jerk) out.jerk = std::max(out.jerk, std::abs(x[3] - k2 * v2 * v));
}

// The path at the base's knots (by arc length, once for every candidate).
struct Nodes {
    std::vector<double> s;
    std::vector<PathGeometry> geometry;
};
Nodes path_nodes(const BaseSpeed& base, const ArcLength& arc_length, const AngularFrame& frame) {
    Nodes out;
    double s = 0;
    for (std::size_t j = 0; j < base.t.size(); ++j) {
        if (j > 0) s += (base.v[j - 1] + base.v[j]) * (base.t[j] - base.t[j - 1]) / 2;
        s = std::min(s, arc_length.length());
        out.s.push_back(s);
        out.geometry.push_back(path_geometry(arc_length, arc_location(arc_length, s)));
        add_frame_rates(frame, arc_length, s, out.geometry.back());
    }
    return out;
}

// Lower bounds of a candidate's ratios: of speed and acceleration from its exact state where it
// passes each node (the time within the phase by Newton on s, which increases), of the jerk at
// the middles of the built pieces of its 8 phases of the largest |s'''| (where the jerk peaks,
// between nodes when the width is short).
SampledRatios sampled_ratios(const std::vector<Phase>& phases, const Nodes& nodes, const FastestLimits& l, const ArcLength& arc_length) {
    SampledRatios out;
    std::size_t k = 0;
    for (std::size_t j = 0; j < nodes.s.size(); ++j) {
        const double target = nodes.s[j];
        while (k + 1 < phases.size() && phases[k + 1].s <= target) ++k;
        const Phase& p = phases[k];
        // Newton from the linear guess, kept within a bracket (bisection where it leaves it).
        double lo = 0, hi = p.h, tau = std::clamp(p.v > 0 ? (target - p.s) / p.v : p.h / 2, 0.0, p.h);
        std::array<double, 4> x = state_at(p, tau);
        for (int q = 0; q < 60; ++q) {
            (x[0] < target ? lo : hi) = tau;
            double next = x[1] > 0 ? tau - (x[0] - target) / x[1] : lo + (hi - lo) / 2;
            if (std::abs(next - tau) <= 1e-12 * p.h || !(hi > lo)) break;
            if (!(next > lo && next < hi)) next = lo + (hi - lo) / 2;
            tau = next;
            x = state_at(p, tau);
        }
        sample(out, l, x, nodes.geometry[j], false);
    }
    std::vector<std::size_t> strongest(phases.size());
    for (std::size_t q = 0; q < phases.size(); ++q) strongest[q] = q;
    const std::size_t top = std::min<std::size_t>(8, phases.size());
    std::partial_sort(strongest.begin(), strongest.begin() + static_cast<std::ptrdiff_t>(top), strongest.end(),
                      [&](std::size_t x, std::size_t y) { return std::abs(phases[x].jerk) > std::abs(phases[y].jerk) || (std::abs(phases[x].jerk) == std::abs(phases[y].jerk) && x < y); });
    for (std::size_t q = 0; q < top; ++q) {
        // The jerk of the built piece, not of the phase: the rounding of its control points is
        // up to 1e-4 of it (kNoise), far more than the other samples' rounding.
        const std::size_t which = strongest[q];
        TimingSpec piece;
        piece.form = TimingSpec::Form::bspline;
        piece.degree = 3;
        const auto b = bezier(phases, which, arc_length.length());
        piece.points.assign(b.begin(), b.end());
        piece.knots.assign(4, piece.points.front()[0]);
        piece.knots.insert(piece.knots.end(), 4, piece.points.back()[0]);
        const Timing built = runtime_timing(piece);
        TimingHint hint;
        const TimingJet jet = built.at((built.begin() + built.end()) / 2, hint, false);
        const double at = std::clamp(jet.distance, 0.0, arc_length.length());
        PathGeometry g = path_geometry(arc_length, arc_location(arc_length, at));
        add_frame_rates(l.frame, arc_length, at, g);
        sample(out, l, {jet.distance, jet.speed, jet.acceleration, jet.jerk}, g, true);
    }
    return out;
}

}  // namespace

double cube_root_above(double x) {
    if (!(x > 0)) return 0;
    double y = std::cbrt(x);
    while (y * y * y < x) y = std::nextafter(y, INFINITY);
    while (true) {
        const double below = std::nextafter(y, 0.0);
        if (!(below * below * below >= x)) return y;
        y = below;
    }
}

std::vector<JerkCandidate> jerk_candidates(const TimingSpec& base, const FastestLimits& limits, const ArcLength& arc_length) {
    const BaseSpeed speed(base);
    const double length = arc_length.length(), d0 = speed.t.back() - speed.t.front();
    const Nodes nodes = path_nodes(speed, arc_length, limits.frame);
    std::vector<JerkCandidate> out;
    for (int k = 0; k < kWidths; ++k) {
        const double w = d0 * std::exp2(-0.5 * k);
        const std::vector<Phase> phases = smoothed(speed, w, length);
        if (phases.empty()) break;
        JerkCandidate c;
        c.width = w;
        c.end = phases.back().t + phases.back().h;
        c.sampled = sampled_ratios(phases, nodes, limits, arc_length);
        out.push_back(std::move(c));
    }
    return out;
}

TimingSpec candidate_timing(const TimingSpec& base, double width, double length) {
    return cubic_spline(smoothed(BaseSpeed(base), width, length), length);
}

void certify_candidate(JerkCandidate& c, const TimingSpec& base, const FastestLimits& limits, const ArcLength& arc_length) {
    // Against limits just under the sampled maxima (a box above a limit refines to 1e-3 of the
    // excess), so that its bounds are tight whatever the real limits are.
    constexpr double kUnder = 1 - 1e-4;
    FastestLimits reference = limits;
    scale_kind(reference, true, c.sampled.speed_ratio * kUnder);
    scale_kind(reference, false, c.sampled.acceleration_ratio * kUnder);
    reference.max_jerk = c.sampled.jerk * kUnder;
    const FastestCertificate proven = certify_fastest(reference, runtime_timing(candidate_timing(base, c.width, arc_length.length())), arc_length);
    c.speed_ratio = proven.speed_ratio * c.sampled.speed_ratio * kUnder;
    c.acceleration_ratio = proven.acceleration_ratio * c.sampled.acceleration_ratio * kUnder;
    c.jerk = proven.jerk_ratio * reference.max_jerk;
    c.certified = true;
}

FastestPlan solve_curved_jerk(const TimingSpec& spec, const ArcLength& arc_length, bool closed_path, const RotationSpec& rotation,
                              const SourceMap& source, const FastestLimits& limits) {
    if (limits.start_speed != 0 || limits.end_speed != 0) {
        source.fail(kKey + (limits.start_speed != 0 ? ".start_speed" : ".end_speed"),
                    "max_jerk on a curved path is solved rest to rest only so far (a time scaling of the whole motion "
                    "would change the end speeds; scriptmotion-spec(5) TIMING): remove the end speed or max_jerk");
    }
    if (!(std::min({limits.max_acceleration, limits.axis_acceleration[0], limits.axis_acceleration[1], limits.axis_acceleration[2]}) <
          INFINITY)) {
        source.fail(kKey + ".max_jerk", "max_jerk needs an acceleration limit too (max_acceleration or axis_acceleration)");
    }
    TimingSpec without = spec;
    without.fastest.max_jerk.reset();
    const FastestPlan base = solve_fastest(without, arc_length, closed_path, rotation, source);
    const double start = spec.fastest.start, J = limits.max_jerk;
    // The margin over the certified ratios covers the rounding of the scaled times (a phase's
    // duration, rounded at the scale of the whole motion's) and what the final certificate, which
    // must prove each bound within 1e-12 of its limit, cannot tighten within its box budget (up to
    // 1e-5 of the jerk on a few of 260 random solves at 1e-9): a retry (a larger margin for that J
    // alone) would break the monotony in J.
    double margin = 1e-5;
    std::vector<JerkCandidate> family = jerk_candidates(base.timing, limits, arc_length);
    for (int attempt = 0; attempt < 8; ++attempt, margin *= 4) {
        // The scaled duration of a candidate: lambda = max(speed ratio, sqrt(acceleration ratio),
        // cbrt(jerk / J)) x (1 + margin) times its duration, from its proven ratios, or from the
        // sampled ones (lower bounds, less 1e-9 for rounding) before it is certified: candidates
        // are certified in the order of the lower bounds, until the next cannot be shorter.
        const auto lambda = [&](double v, double a, double j) {
            return std::max({v, std::sqrt(a), cube_root_above(j / J)}) * (1 + margin);
        };
        const auto scaled_end = [&](const JerkCandidate& c, double l) { return start + (c.end - start) * l; };
        std::vector<std::pair<double, std::size_t>> order;
        for (std::size_t k = 0; k < family.size(); ++k) {
            const SampledRatios& r = family[k].sampled;
            order.push_back({scaled_end(family[k], lambda(r.speed_ratio, r.acceleration_ratio, r.jerk) * (1 - 1e-9)), k});
        }
        std::sort(order.begin(), order.end());
        std::size_t best = family.size();
        double shortest = INFINITY, best_lambda = 1;
        for (const auto& [bound, k] : order) {
            if (bound > shortest) break;
            JerkCandidate& c = family[k];
            if (!c.certified) certify_candidate(c, base.timing, limits, arc_length);
            const double l = lambda(c.speed_ratio, c.acceleration_ratio, c.jerk), end = scaled_end(c, l);
            if (end < shortest || (end == shortest && k < best)) shortest = end, best = k, best_lambda = l;
        }
        if (best == family.size()) break;
        FastestPlan plan;
        plan.timing = scaled(candidate_timing(base.timing, family[best].width, arc_length.length()), start, best_lambda);
        settle_stop(plan.timing);
        const Timing timing = runtime_timing(plan.timing);
        const FastestCertificate c = certify_fastest(limits, timing, arc_length);
        if (c.speed_ratio <= 1 + kRounding && c.acceleration_ratio <= 1 + kRounding && c.jerk_ratio <= 1 + kRounding) {
            plan.duration = timing.end() - timing.begin();
            plan.maxima = c.maxima;
            plan.method = "the no-jerk optimum (" + base.method + ", duration " + number_text(base.duration) +
                          ", to the grid's resolution a lower bound of the jerk-limited one) smoothed by a box of width " +
                          number_text(family[best].width) + " (candidate " + std::to_string(best + 1) + " of " +
                          std::to_string(family.size()) + ") and scaled in time by " + number_text(best_lambda) + ": " +
                          number_text(plan.duration / base.duration) + " times the no-jerk duration";
            return plan;
        }
    }
    source.fail(kKey, "the solved timing could not be certified within the limits (a bug: please report the spec)");
}

}  // namespace scriptmotion
