// timing.fastest with max_jerk on curved paths (scriptmotion-spec(5) TIMING, "With max_jerk"):
// the built motion keeps every limit, the jerk the whole vector, when sampled densely (the jerk
// by its closed form from the path's derivatives, independent of the certificate's Taylor
// series); the duration never grows with max_jerk and is within 1% of the no-jerk optimum at
// max_jerk = 1e4 A^2 / V; on straight lines, where the optimum is known, the family is never
// faster than it (a check of its certificate) and its excess is measured.

#include "test_support.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/timing/fastest.hpp>
#include "timing/fastest_jerk.hpp"
#include "timing/fastest_jerk_certificate.hpp"
#include "timing/timing_builder.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

std::string triple(double x, double y, double z) {
    return "[" + number_text(x) + ", " + number_text(y) + ", " + number_text(z) + "]";
}

// A random cubic path of 4 to 7 control points in [-1, 1]^3.
std::string random_path(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> c(-1, 1);
    const int n = 4 + static_cast<int>(rng() % 4);
    std::string out = "path:\n  bspline:\n    points: [";
    for (int i = 0; i < n; ++i) out += (i ? ", " : "") + triple(c(rng), c(rng), c(rng));
    return out + "]\n";
}

struct Limits {
    double speed = INFINITY, acceleration = INFINITY, jerk = INFINITY;
    std::array<double, 3> axis_acceleration{INFINITY, INFINITY, INFINITY};
};

// max_speed and max_acceleration, and in one case of three axis_acceleration too.
std::string random_limits(std::mt19937_64& rng, Limits& l) {
    std::uniform_real_distribution<double> speed(0.3, 3), acceleration(0.3, 6);
    l.speed = speed(rng), l.acceleration = acceleration(rng);
    std::string out = "max_speed: " + number_text(l.speed) + ", max_acceleration: " + number_text(l.acceleration);
    if (rng() % 3 == 0) {
        for (double& a : l.axis_acceleration) a = acceleration(rng);
        out += ", axis_acceleration: " + triple(l.axis_acceleration[0], l.axis_acceleration[1], l.axis_acceleration[2]);
    }
    return out;
}

std::string spec(const std::string& path, const std::string& limits, double jerk) {
    return "scriptmotion: 1\n" + path + "timing:\n  fastest: {" + limits + (jerk < INFINITY ? ", max_jerk: " + number_text(jerk) : "") + "}\n";
}

double duration(const Motion& m) { return m.end_time() - m.start_time(); }

std::string four_digits(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", v);
    return text;
}

// The path piece holding the global parameter u, and u within it.
std::pair<std::size_t, double> path_piece(const Motion& m, double u) {
    const auto& path = m.arc_length().path().pieces;
    std::size_t k = 0;
    while (k + 1 < path.size() && path[k].end < u) ++k;
    return {k, (u - path[k].begin) / (path[k].end - path[k].begin)};
}

// j = T s''' + 3 K s' s'' + C_sss s'^3 at t, from the path piece's C', C'', C''' at the
// state's u by the closed forms of tests/math/ (sigma = |C'|, K = (C'' - T sigma') / sigma^2,
// C_sss = (C''' - T sigma'') / sigma^3 - 3 K sigma' / sigma^2).
std::array<double, 3> closed_form_jerk(const Motion& m, double t, TimingHint& hint, bool at_end) {
    const auto& path = m.arc_length().path().pieces;
    const State s = m.at(t);
    const TimingJet jet = m.timing().at(t, hint, at_end);
    const auto [k, x] = path_piece(m, s.path_parameter);
    const double span = path[k].end - path[k].begin;
    const auto c = path[k].jet(x);
    double d1[3], d2[3], d3[3], n2 = 0, d12 = 0, d22 = 0, d13 = 0;
    for (int i = 0; i < 3; ++i) {
        d1[i] = c.d1[i] / span, d2[i] = c.d2[i] / (span * span), d3[i] = c.d3[i] / (span * span * span);
        n2 += d1[i] * d1[i], d12 += d1[i] * d2[i], d22 += d2[i] * d2[i], d13 += d1[i] * d3[i];
    }
    const double sigma = std::sqrt(n2), ds = d12 / sigma, dds = (d22 + d13 - ds * ds) / sigma;
    std::array<double, 3> out{};
    for (int i = 0; i < 3; ++i) {
        const double T = d1[i] / sigma, K = (d2[i] - T * ds) / n2;
        const double L = (d3[i] - T * dds) / (n2 * sigma) - 3 * K * ds / n2;
        out[static_cast<std::size_t>(i)] = T * jet.jerk + 3 * K * jet.speed * jet.acceleration + L * jet.speed * jet.speed * jet.speed;
    }
    return out;
}

// The largest ratio to its limit of |v|, |a|, a_i and |j| over 11 points of every piece of the
// timing: v and a from the motion's own states, j by closed_form_jerk().
double dense_ratio(const Motion& m, const Limits& l) {
    TimingHint hint;
    double worst = 0;
    for (const auto& piece : m.timing().curve().pieces) {
        const double t0 = piece.coefficients[0][0], t1 = piece.has_end_value ? piece.end_value[0] : piece.jet(1).value[0];
        for (int q = 0; q <= 10; ++q) {
            const double t = t0 + (t1 - t0) * q / 10;
            const State s = m.at(t);
            const auto j = closed_form_jerk(m, t, hint, q == 10);
            const double a[3] = {s.acceleration.x, s.acceleration.y, s.acceleration.z};
            worst = std::max({worst, norm(s.velocity) / l.speed, norm(s.acceleration) / l.acceleration,
                              std::sqrt(j[0] * j[0] + j[1] * j[1] + j[2] * j[2]) / l.jerk});
            for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(a[i]) / l.axis_acceleration[i]);
        }
    }
    return worst;
}

}  // namespace

TEST_CASE("fastest jerk: random curved paths keep every limit, the whole jerk vector included, sampled densely") {
    std::mt19937_64 rng(2525);
    std::uniform_real_distribution<double> unit(0, 1);
    double worst = 0, binding = 1;
    for (int k = 0; k < 30; ++k) {
        Limits l;
        const std::string path = random_path(rng), limits = random_limits(rng, l);
        l.jerk = std::pow(10.0, 4 * unit(rng)) * l.acceleration * l.acceleration / l.speed;
        const std::string yaml = spec(path, limits, l.jerk);
        INFO(yaml);
        const Motion m = motion_from_yaml(yaml);
        const double r = dense_ratio(m, l);
        worst = std::max(worst, r);
        binding = std::min(binding, r);
        CHECK(r <= 1 + 1e-12);
        CHECK(r >= 0.99);  // some limit binds
        CHECK(m.timing().curve().pieces.size() > 100);
        // s(t) never decreases, not even by the rounding into the stop at the end: the planned
        // timing built as a spec giving it, without build_timing's "decreases" warning.
        const Spec parsed = parse_spec(yaml, "test.yaml");
        Diagnostics warnings;
        build_timing(plan_fastest(parsed).timing, m.path_length(), false, parsed.source, warnings);
        for (const Diagnostic& w : warnings) CHECK_MESSAGE(w.message.find("decreases") == std::string::npos, w.format());
    }
    MESSAGE("worst dense ratio - 1: " << worst - 1 << ", smallest binding ratio " << binding);
}

TEST_CASE("fastest jerk: the duration never grows with max_jerk, and is within 1% of the no-jerk optimum at 1e4 A^2 / V") {
    std::mt19937_64 rng(2526);
    const double factors[] = {1, 30, 1000, 1e4};
    std::vector<double> at_1e4, at_1, at_30, at_1000;
    for (int k = 0; k < 50; ++k) {
        Limits l;
        const std::string path = random_path(rng), limits = random_limits(rng, l);
        const double d0 = duration(motion_from_yaml(spec(path, limits, INFINITY)));
        double previous = INFINITY;
        for (const double f : factors) {
            const std::string yaml = spec(path, limits, f * l.acceleration * l.acceleration / l.speed);
            INFO(yaml);
            const double d = duration(motion_from_yaml(yaml));
            CHECK(d <= previous);
            // The no-jerk solve is a lower bound to its grid's resolution (its own stretch, from an
            // estimate taken 2% larger, leaves up to about 1e-4: a candidate may then be compressed).
            CHECK(d >= d0 * (1 - 1e-3));
            previous = d;
            (f == 1 ? at_1 : f == 30 ? at_30 : f == 1000 ? at_1000 : at_1e4).push_back(d / d0);
        }
        CHECK(previous <= 1.01 * d0);
    }
    for (auto* v : {&at_1, &at_30, &at_1000, &at_1e4}) std::sort(v->begin(), v->end());
    MESSAGE("duration / no-jerk optimum, median and worst over 50 paths: J = A^2/V: " << at_1[25] << ", " << at_1.back()
            << "; 30 A^2/V: " << at_30[25] << ", " << at_30.back() << "; 1e3 A^2/V: " << at_1000[25] << ", "
            << at_1000.back() << "; 1e4 A^2/V: " << at_1e4[25] << ", " << at_1e4.back());
}

TEST_CASE("fastest jerk: the same bits on every run") {
    const std::string yaml = "scriptmotion: 1\npath:\n  bspline:\n    points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2], [5,0,0]]\n"
                             "timing:\n  fastest: {max_speed: 1.5, max_acceleration: 2, max_jerk: 40}\n";
    const FastestPlan a = plan_fastest(parse_spec(yaml, "a.yaml")), b = plan_fastest(parse_spec(yaml, "a.yaml"));
    CHECK(a.timing.degree == 3);
    CHECK(a.timing.points == b.timing.points);
    CHECK(a.timing.knots == b.timing.knots);
    CHECK(a.method.find("smoothed by a box") != std::string::npos);
}

TEST_CASE("fastest jerk: end speeds and a missing acceleration limit are refused on a curved path") {
    const auto message = [](const std::string& fastest) {
        try {
            motion_from_yaml("scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}\n"
                             "timing:\n  fastest: " + fastest + "\n");
        } catch (const SpecError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(message("{max_speed: 1, max_acceleration: 2, max_jerk: 10, end_speed: 0.5}")
              .find("timing.fastest.end_speed: max_jerk on a curved path is solved rest to rest only") != std::string::npos);
    CHECK(message("{max_speed: 1, max_jerk: 10}").find("timing.fastest.max_jerk: max_jerk needs an acceleration limit") !=
          std::string::npos);
}

TEST_CASE("fastest jerk: on straight lines the family is never faster than the exact optimum; its excess") {
    // The straight line's own solve is the exact jerk-limited optimum (double-S); the curved
    // method run on the same line must not beat it (else its certificate would be wrong).
    std::mt19937_64 rng(2527);
    std::uniform_real_distribution<double> unit(0, 1);
    std::vector<std::pair<double, double>> excess;  // (J V / A^2, duration / optimum)
    for (int k = 0; k < 32; ++k) {
        const double L = std::pow(10.0, -1 + 2 * unit(rng)), V = 1, A = 2, f = std::pow(10.0, 4 * unit(rng)), J = f * A * A / V;
        const std::string yaml = "scriptmotion: 1\npath: {bspline: {points: [[0,0,0], " + triple(L / 3 * 0.6, L / 3 * 0.8, 0) + ", " +
                                 triple(2 * L / 3 * 0.6, 2 * L / 3 * 0.8, 0) + ", " + triple(L * 0.6, L * 0.8, 0) + "]}}\n" +
                                 "timing: {fastest: {max_speed: 1, max_acceleration: 2, max_jerk: " + number_text(J) + "}}\n";
        INFO(yaml);
        const Motion m = motion_from_yaml(yaml);
        const Spec s = parse_spec(yaml, "line.yaml");
        FastestLimits limits;
        limits.max_speed = V, limits.max_acceleration = A, limits.max_jerk = J;
        const FastestPlan plan = solve_curved_jerk(*s.timing, m.arc_length(), false, s.rotation, s.source, limits);
        CHECK(plan.duration >= duration(m) * (1 - 1e-12));
        excess.push_back({f, plan.duration / duration(m)});
        CHECK(plan.duration <= duration(m) * 1.3);
    }
    // The worst and median excess per decade of J V / A^2.
    std::string table;
    for (double decade = 1; decade < 1e4; decade *= 10) {
        std::vector<double> r;
        for (const auto& [f, ratio] : excess) {
            if (f >= decade && f < 10 * decade) r.push_back(ratio);
        }
        if (r.empty()) continue;
        std::sort(r.begin(), r.end());
        table += " [" + four_digits(decade) + ", " + four_digits(10 * decade) + "): median " + four_digits(r[r.size() / 2]) +
                 ", worst " + four_digits(r.back()) + " (" + std::to_string(r.size()) + " lines);";
    }
    MESSAGE("duration / exact optimum by J V / A^2:" << table);
}

TEST_CASE("fastest jerk: the Taylor series enclose v, a, j and the snap of the built motion") {
    // At points (x and u point intervals, u widened by 1e-14): v and a against the motion's
    // states, j against closed_form_jerk(), the snap against its central difference.
    const Motion m = motion_from_yaml("scriptmotion: 1\npath:\n  bspline:\n    points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2], [5,0,0]]\n"
                                      "timing:\n  fastest: {max_speed: 1.5, max_acceleration: 2, max_jerk: 40}\n");
    const auto& pieces = m.timing().curve().pieces;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(0.05, 0.95);
    int checked = 0;
    double largest = 0, worst = 0;
    for (int n = 0; n < 200; ++n) {
        const auto& piece = pieces[rng() % pieces.size()];
        const double x = unit(rng), t = piece.jet(x).value[0];
        const State s = m.at(t);
        const auto [k, u] = path_piece(m, s.path_parameter);
        const auto d = motion_derivatives(piece, Interval::point(x), m.arc_length().path().pieces[k], {u - 1e-14, u + 1e-14}, std::nullopt);
        TimingHint hint;
        const auto j = closed_form_jerk(m, t, hint, false);
        const double h = (piece.jet(1).value[0] - piece.jet(0).value[0]) * 1e-3;
        const auto before = closed_form_jerk(m, t - h, hint, false), after = closed_form_jerk(m, t + h, hint, false);
        const double v[3] = {s.velocity.x, s.velocity.y, s.velocity.z}, a[3] = {s.acceleration.x, s.acceleration.y, s.acceleration.z};
        const double jn = std::sqrt(j[0] * j[0] + j[1] * j[1] + j[2] * j[2]);
        for (std::size_t i = 0; i < 3; ++i) {
            const auto near = [](const Interval& e, double value, double scale, double tolerance) {
                return e.lo - tolerance * scale <= value && value <= e.hi + tolerance * scale && e.hi - e.lo <= tolerance * scale;
            };
            CHECK(near(d[0][i], v[i], norm(s.velocity), 1e-9));
            CHECK(near(d[1][i], a[i], norm(s.acceleration) + 1, 1e-9));
            CHECK(near(d[2][i], j[i], jn + 1, 1e-8));
            // The snap: the difference quotient is off by O(h^2) (and the jerk's rounding / h).
            const double snap = (after[i] - before[i]) / (2 * h);
            const double scale = 1 + std::max({std::abs(after[0] - before[0]), std::abs(after[1] - before[1]), std::abs(after[2] - before[2])}) / (2 * h);
            CHECK(std::abs((d[3][i].lo + d[3][i].hi) / 2 - snap) <= 1e-5 * scale);
            CHECK(d[3][i].hi - d[3][i].lo <= 1e-6 * scale);
            largest = std::max(largest, std::abs(snap)), worst = std::max(worst, std::abs((d[3][i].lo + d[3][i].hi) / 2 - snap) / scale);
        }
        ++checked;
    }
    CHECK(checked == 200);
    MESSAGE("largest snap " << largest << ", worst difference from the difference quotient / (1 + largest component) " << worst);
}
