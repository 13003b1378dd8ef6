// timing.fastest (scriptmotion-spec(5) TIMING): the solved timing keeps every limit when the
// built motion is sampled densely (an independent check of the certificate), binds (it is not
// merely slow), matches closed forms on straight lines, is deterministic, and `plan` writes a
// spec that evaluates to the same bytes. The anchors (TOPP-RA, Ruckig) are in tests/fastest/.

#include "test_support.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/summary/summary.hpp>
#include <scriptmotion/timing/fastest.hpp>
#include "timing/fastest_certificate.hpp"
#include "timing/timing_builder.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <optional>
#include <random>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

std::string list(const std::vector<double>& v) {
    std::string out = "[";
    for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + number_text(v[i]);
    return out + "]";
}

// A random cubic path of 4 to 8 control points in [-1, 1]^3.
std::string random_path(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> coordinate(-1, 1);
    const int n = 4 + static_cast<int>(rng() % 5);
    std::string out = "path:\n  bspline:\n    points: [";
    for (int i = 0; i < n; ++i) out += (i ? ", " : "") + list({coordinate(rng), coordinate(rng), coordinate(rng)});
    return out + "]\n";
}

struct Limits {
    double speed = INFINITY, acceleration = INFINITY;
    std::array<double, 3> axis_speed{INFINITY, INFINITY, INFINITY}, axis_acceleration{INFINITY, INFINITY, INFINITY};
    double start_speed = 0, end_speed = 0;
};

// A random limit set: always a speed limit, the rest by chance; end speeds in 1 case of 4.
std::string random_limits(std::mt19937_64& rng, Limits& l) {
    std::uniform_real_distribution<double> speed(0.3, 3), acceleration(0.3, 6), unit(0, 1);
    std::string out = "timing:\n  fastest:\n";
    const int which = static_cast<int>(rng() % 4);
    if (which != 1) l.speed = speed(rng), out += "    max_speed: " + number_text(l.speed) + "\n";
    if (which == 1 || which == 3) {
        for (double& v : l.axis_speed) v = speed(rng);
        out += "    axis_speed: " + list({l.axis_speed.begin(), l.axis_speed.end()}) + "\n";
    }
    if (which != 2) l.acceleration = acceleration(rng), out += "    max_acceleration: " + number_text(l.acceleration) + "\n";
    if (which >= 2) {
        for (double& a : l.axis_acceleration) a = acceleration(rng);
        out += "    axis_acceleration: " + list({l.axis_acceleration.begin(), l.axis_acceleration.end()}) + "\n";
    }
    if (rng() % 4 == 0) {
        const double bound = std::min({l.speed, l.axis_speed[0], l.axis_speed[1], l.axis_speed[2]});
        l.start_speed = 0.3 * bound * unit(rng), l.end_speed = 0.3 * bound * unit(rng);
        out += "    start_speed: " + number_text(l.start_speed) + "\n    end_speed: " + number_text(l.end_speed) + "\n";
    }
    return out;
}

// The largest value / limit over n samples evenly over the motion, from the sampled states.
struct Sampled {
    double speed = 0, acceleration = 0;
};
Sampled sampled_ratios(const Motion& m, const Limits& l, std::size_t n) {
    const std::vector<State> states = even_states(m, n);
    Sampled out;
    for (const State& s : states) {
        const double v[3] = {s.velocity.x, s.velocity.y, s.velocity.z}, a[3] = {s.acceleration.x, s.acceleration.y, s.acceleration.z};
        out.speed = std::max(out.speed, norm(s.velocity) / l.speed);
        out.acceleration = std::max(out.acceleration, norm(s.acceleration) / l.acceleration);
        for (int i = 0; i < 3; ++i) {
            out.speed = std::max(out.speed, std::abs(v[i]) / l.axis_speed[i]);
            out.acceleration = std::max(out.acceleration, std::abs(a[i]) / l.axis_acceleration[i]);
        }
    }
    return out;
}

// The motion of yaml, or none where it is refused, the refusal's message then `expected`.
template <class Expected>
std::optional<Motion> motion_or_refusal(const std::string& yaml, Expected expected) {
    try {
        return motion_from_yaml(yaml);
    } catch (const SpecError& e) {
        const std::string what = e.what();
        CHECK_MESSAGE(expected(what), what);
        return std::nullopt;
    }
}

// How often the solved timing of yaml runs backwards: its control points' s decreasing, and
// build_timing's "s(t) decreases" warning on it (which build_motion sets aside for the fastest
// form, so the timing is built here as `plan` writes it).
int reversals(const std::string& yaml, double length) {
    const Spec spec = parse_spec(yaml, "test.yaml");
    const FastestPlan plan = plan_fastest(spec);
    int out = 0;
    for (std::size_t k = 1; k < plan.timing.points.size(); ++k) out += plan.timing.points[k][1] < plan.timing.points[k - 1][1];
    Diagnostics warnings;
    build_timing(plan.timing, length, false, spec.source, warnings);
    for (const Diagnostic& w : warnings) {
        INFO(w.format());
        CHECK(w.message.find("decreases") == std::string::npos);
        out += w.message.find("decreases") != std::string::npos;
    }
    return out;
}

}  // namespace

TEST_CASE("fastest: 200 random paths x limit sets keep every limit, sampled densely, and bind") {
    std::mt19937_64 rng(25);
    int solved = 0;
    double worst = 0, loosest = 1;
    for (int k = 0; k < 200; ++k) {
        Limits l;
        const std::string yaml = "scriptmotion: 1\n" + random_path(rng) + random_limits(rng, l);
        INFO(yaml);
        // Only a start or end speed the path cannot meet may be refused.
        const std::optional<Motion> built = motion_or_refusal(yaml, [](const std::string& what) {
            return what.find("start_speed") != std::string::npos || what.find("end_speed") != std::string::npos;
        });
        if (!built) continue;
        const Motion& m = *built;
        ++solved;
        const Sampled r = sampled_ratios(m, l, 20001);
        worst = std::max({worst, r.speed, r.acceleration});
        CHECK(r.speed <= 1 + 1e-9);
        CHECK(r.acceleration <= 1 + 1e-9);
        // Fastest: some limit is reached (to the grid's resolution) ...
        loosest = std::min(loosest, std::max(r.speed, r.acceleration));
        CHECK(std::max(r.speed, r.acceleration) >= 0.999);
        // ... and info's own extreme finder agrees that the norms hold.
        const MotionSummary s = summarize(m);
        CHECK(s.max_speed.value <= l.speed * (1 + 1e-12));
        CHECK(s.max_acceleration.value <= l.acceleration * (1 + 1e-12));
        // s(t) never decreases, not even by the rounding of a stop's last coefficients.
        CHECK(reversals(yaml, m.path_length()) == 0);
    }
    MESSAGE("solved " << solved << " of 200; worst sampled ratio " << worst << ", smallest binding ratio " << loosest);
    CHECK(solved >= 180);
}

TEST_CASE("fastest: a straight line without jerk takes the trapezoid's time L/V + V/A, to the grid's resolution") {
    const Motion m = motion_from_yaml("scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [1,1.3333333333333333,0], [2,2.6666666666666665,0], [3,4,0]]}}\n"
                                      "timing: {fastest: {max_speed: 2, max_acceleration: 1.5}}\n");
    const double exact = 5.0 / 2 + 2 / 1.5;
    const double duration = m.end_time() - m.start_time();
    CHECK(duration >= exact * (1 - 1e-12));
    CHECK(duration <= exact * (1 + 1e-3));
}

TEST_CASE("fastest: a straight line with jerk is the double-S profile (the issue's 1.7 s)") {
    const Motion m = motion_from_yaml("scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [0.2,0.26666666666666666,0], [0.4,0.5333333333333333,0], [0.6,0.8,0]]}}\n"
                                      "timing: {fastest: {max_speed: 1, max_acceleration: 2, max_jerk: 10}}\n");
    CHECK(m.end_time() - m.start_time() == doctest::Approx(1.7).epsilon(1e-13));
    // Accelerate 0.2 s at jerk 10, 0.3 s at 2, 0.2 s at jerk -10: the speed at 0.1 s is 10 0.1^2 / 2.
    CHECK(m.at(0.1).speed() == doctest::Approx(0.05).epsilon(1e-12));
    CHECK(m.at(0.85).speed() == doctest::Approx(1).epsilon(1e-12));
    // The same line unevenly parametrised: the same profile (its certificate takes the line's
    // constant tangent, not one enclosed from C' and C'', which would lower the limits).
    const Motion uneven = motion_from_yaml("scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [0.06,0.08,0], [0.3,0.4,0], [0.6,0.8,0]]}}\n"
                                           "timing: {fastest: {max_speed: 1, max_acceleration: 2, max_jerk: 10}}\n");
    CHECK(uneven.end_time() - uneven.start_time() == doctest::Approx(1.7).epsilon(1e-13));
}

TEST_CASE("fastest: the same bits on every run, and plan's spec evaluates to the same bytes") {
    const std::string yaml = "scriptmotion: 1\n"
                             "path:\n  bspline:\n    points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2], [5,0,0]]\n"
                             "timing:\n  fastest: {max_speed: 1.5, max_acceleration: 2, axis_acceleration: [1, 1, 1], "
                             "end_speed: 0.2}\nrotation: {follow_path: {}}\n";
    const FastestPlan a = plan_fastest(parse_spec(yaml, "a.yaml")), b = plan_fastest(parse_spec(yaml, "a.yaml"));
    CHECK(a.timing.points == b.timing.points);
    CHECK(a.timing.knots == b.timing.knots);
    ScratchDir dir("fastest-plan");
    write_file(dir / "fastest.yaml", yaml);
    const CommandResult plan = run_cli("plan '" + (dir / "fastest.yaml").string() + "' -o '" + (dir / "planned.yaml").string() + "'");
    REQUIRE(plan.status == 0);
    CHECK(plan.err.empty());
    const std::string planned = read_file(dir / "planned.yaml");
    CHECK(planned.find("bspline:") != std::string::npos);
    CHECK(planned.find("fastest") != std::string::npos);  // the comment says what produced it
    CHECK(planned.find("rotation: {follow_path: {}}") != std::string::npos);
    const CommandResult one = run_cli("eval '" + (dir / "fastest.yaml").string() + "' --samples 2001");
    const CommandResult two = run_cli("eval '" + (dir / "planned.yaml").string() + "' --samples 2001");
    REQUIRE(one.status == 0);
    REQUIRE(two.status == 0);
    CHECK(one.out.size() > 100000);
    CHECK(one.out == two.out);
}

TEST_CASE("fastest: bad and infeasible requests are located errors naming the key") {
    const auto message = [](const std::string& fastest, const std::string& extra = "") {
        try {
            motion_from_yaml("scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}\n"
                             "timing:\n  fastest: " + fastest + "\n" + extra);
        } catch (const SpecError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(message("{max_speed: -1}") == "test.yaml:4:24: error: timing.fastest.max_speed: expected a positive, finite limit, found -1");
    CHECK(message("{max_acceleration: 2}").find("timing.fastest: expected a speed limit") != std::string::npos);
    CHECK(message("{axis_speed: [1, 0, 1]}").find("timing.fastest.axis_speed[1]: expected a positive") != std::string::npos);
    CHECK(message("{max_speed: 1, start_speed: 2}").find("timing.fastest.start_speed: the speed 2 is above the speed limit 1") !=
          std::string::npos);
    CHECK(message("{max_speed: 1, max_acceleration: 0.1, start_speed: 1}").find("timing.fastest.start_speed: the start speed 1 cannot be met") !=
          std::string::npos);
    // (Angular limits without a turning rotation hold with omega = 0: tests/test_fastest_angular.cpp.)
    CHECK(message("{max_speed: 1, max_angular_speed: 1}") == "no error");
    CHECK(message("{max_speed: 1}", "rotation: {through: [{t: 0, q: [1,0,0,0]}, {t: 1, q: [1,0,0,0]}]}")
              .find("rotation.through: rotation keys at absolute times cannot be combined with timing.fastest") != std::string::npos);
}

TEST_CASE("fastest: the feeder tray example keeps half of mu g and reaches it") {
    const Motion m = build_motion(load_spec(std::string(SCRIPTMOTION_SOURCE_DIR) + "/specs/fastest/feeder_fastest.yaml"));
    Limits l;
    l.speed = 400;
    l.acceleration = 0.5 * 0.8 * 9810;
    const Sampled r = sampled_ratios(m, l, 100001);
    CHECK(r.acceleration <= 1 + 1e-9);
    CHECK(r.speed <= 1 + 1e-9);
    CHECK(r.acceleration >= 0.9999);
    CHECK(m.warnings().empty());
    // The timing `plan` writes, validated: no reversal into the stop at the end (it had one).
    CHECK(reversals(read_file(std::string(SCRIPTMOTION_SOURCE_DIR) + "/specs/fastest/feeder_fastest.yaml"), m.path_length()) == 0);
}

TEST_CASE("fastest: straight lines with jerk keep every limit within 1e-12 relative, checked densely") {
    // Random lengths, limits and end speeds, so that some phases are short (jerk carries the
    // rounding of s over the cube of a phase's duration).
    std::mt19937_64 rng(2512);
    std::uniform_real_distribution<double> unit(0, 1);
    double worst = 0;
    int solved = 0;
    for (int k = 0; k < 300; ++k) {
        const double L = std::pow(10.0, -1 + 3 * unit(rng)), V = std::pow(10.0, -1 + 2 * unit(rng));
        const double A = std::pow(10.0, -1 + 2 * unit(rng)), J = std::pow(10.0, 2 * unit(rng)) * A * A / V;
        const bool ends = k % 3 == 0;
        const double v0 = ends ? V * unit(rng) : 0, vf = ends ? V * unit(rng) : 0;
        const std::string yaml = "scriptmotion: 1\npath: {bspline: {points: [[0,0,0], " + list({L / 3 * 0.6, L / 3 * 0.8, 0}) + ", " +
                                 list({2 * L / 3 * 0.6, 2 * L / 3 * 0.8, 0}) + ", " + list({L * 0.6, L * 0.8, 0}) + "]}}\n" +
                                 "timing: {fastest: {max_speed: " + number_text(V) + ", max_acceleration: " + number_text(A) +
                                 ", max_jerk: " + number_text(J) + ", start_speed: " + number_text(v0) + ", end_speed: " +
                                 number_text(vf) + "}}\n";
        INFO(yaml);
        const std::optional<Motion> built =
            motion_or_refusal(yaml, [&](const std::string& what) { return ends && what.find("too short") != std::string::npos; });
        if (!built) continue;
        const Motion& m = *built;
        ++solved;
        // Every piece of the built timing: its jerk at both ends and 9 points inside; speed and
        // acceleration there too (the dense check, independent of the certificate's interval bounds).
        TimingHint hint;
        double ratio = 0;
        for (const auto& piece : m.timing().curve().pieces) {
            const double t0 = piece.coefficients[0][0], t1 = piece.has_end_value ? piece.end_value[0] : piece.jet(1).value[0];
            for (int q = 0; q <= 10; ++q) {
                const TimingJet jet = m.timing().at(t0 + (t1 - t0) * q / 10, hint, q == 10);
                ratio = std::max({ratio, std::abs(jet.speed) / V, std::abs(jet.acceleration) / A, std::abs(jet.jerk) / J});
            }
        }
        worst = std::max(worst, ratio);
        CHECK(ratio <= 1 + 1e-12);
        CHECK(reversals(yaml, m.path_length()) == 0);
    }
    MESSAGE("solved " << solved << " of 300; worst ratio - 1: " << worst - 1);
    CHECK(solved >= 250);
}

TEST_CASE("fastest: the certificate's bound is above every densely sampled value and close to the largest") {
    // ease_in_out timings on random paths, each limit set to its largest sampled value: the
    // proven bound must not be below it (soundness), and refines to within 1e-4 of it.
    std::mt19937_64 rng(77);
    double loosest = 0;
    int regular = 0, tight_count = 0;
    for (int k = 0; k < 30; ++k) {
        const std::string yaml = "scriptmotion: 1\n" + random_path(rng) + "timing: {ease_in_out: {duration: 2}}\n";
        INFO(yaml);
        const Motion m = motion_from_yaml(yaml);
        Limits l;
        l.speed = l.acceleration = 1;
        l.axis_speed = l.axis_acceleration = {1, 1, 1};
        const std::size_t n = 20001;
        std::vector<double> times(n);
        for (std::size_t i = 0; i < n; ++i) times[i] = 2.0 * static_cast<double>(i) / static_cast<double>(n - 1);
        std::vector<State> states(n);
        m.sample(times, states);
        FastestLimits limits;
        limits.max_speed = limits.max_acceleration = 0;
        limits.axis_speed = limits.axis_acceleration = {0, 0, 0};
        for (const State& s : states) {
            limits.max_speed = std::max(limits.max_speed, norm(s.velocity));
            limits.max_acceleration = std::max(limits.max_acceleration, norm(s.acceleration));
            const double v[3] = {s.velocity.x, s.velocity.y, s.velocity.z}, a[3] = {s.acceleration.x, s.acceleration.y, s.acceleration.z};
            for (int i = 0; i < 3; ++i) {
                limits.axis_speed[i] = std::max(limits.axis_speed[i], std::abs(v[i]));
                limits.axis_acceleration[i] = std::max(limits.axis_acceleration[i], std::abs(a[i]));
            }
        }
        const FastestCertificate c = certify_fastest(limits, m.timing(), m.arc_length());
        CHECK(c.speed_ratio >= 1 - 1e-14);
        CHECK(c.acceleration_ratio >= 1 - 1e-14);
        // Tight where the path's parameter speed |C'(u)| stays above 1/20 of its largest (near a
        // cusp of the parametrization 1 / |C'| defeats the enclosures: sound, but loose).
        double fastest = 0, slowest = INFINITY;
        for (const auto& piece : m.arc_length().path().pieces) {
            for (int q = 0; q <= 100; ++q) {
                const auto jet = piece.jet(q / 100.0);
                const double r = std::sqrt(jet.d1[0] * jet.d1[0] + jet.d1[1] * jet.d1[1] + jet.d1[2] * jet.d1[2]);
                fastest = std::max(fastest, r), slowest = std::min(slowest, r);
            }
        }
        if (slowest < fastest / 20) continue;
        ++regular;
        // Tight to 1e-4 (the largest value found, a lower bound evaluated where the boxes were
        // halved, within 1e-2): not yet on every such path (one single-piece timing over a
        // whole path stays loose: an open defect of the refinement, not of soundness).
        const bool tight = c.speed_ratio <= 1 + 1e-4 && c.acceleration_ratio <= 1 + 1e-4 &&
                           std::all_of(c.maxima.begin(), c.maxima.end(), [](const FastestMaximum& x) { return x.value >= x.limit * (1 - 1e-2); });
        if (tight) {
            ++tight_count;
            loosest = std::max({loosest, c.speed_ratio - 1, c.acceleration_ratio - 1});
        }
    }
    MESSAGE(regular << " of 30 regular, " << tight_count << " of them tight; largest bound above the sampled maximum there, relative: " << loosest);
    CHECK(regular >= 15);
    CHECK(tight_count >= regular - 1);
}

TEST_CASE("fastest: build_motion's timing is build_timing's of the planned spline, bit for bit") {
    // build_motion takes the solver's own velocity curve (checked_timing) where it keeps one;
    // the planned timing.bspline, built as a user's, must give the same pieces, ends and cycle.
    const std::string path = "path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2], [5,0,0]";
    for (const std::string& yaml :
         {"scriptmotion: 1\n" + path + "]}}\ntiming: {fastest: {max_speed: 1.5, max_acceleration: 2}}\n",
          "scriptmotion: 1\n" + path + "], closed: true}}\ntiming: {fastest: {max_speed: 1.5, max_acceleration: 2}}\n",
          "scriptmotion: 1\n" + path + "]}}\ntiming: {fastest: {max_speed: 1, axis_acceleration: [1, 1, 1], end_speed: 0.2}}\n",
          std::string("scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [1,1,0], [2,2,0], [3,3,0]]}}\n"
                      "timing: {fastest: {max_speed: 2, max_acceleration: 3, max_jerk: 20}}\n"),
          "scriptmotion: 1\n" + path + "]}}\ntiming: {fastest: {max_speed: 1.5, max_acceleration: 2, max_jerk: 100}}\n"}) {
        CAPTURE(yaml);
        const Spec spec = parse_spec(yaml, "test.yaml");
        const Motion m = build_motion(spec);
        Diagnostics warnings;
        const Timing built = build_timing(plan_fastest(spec).timing, m.path_length(), spec.path->closed, spec.source, warnings);
        const auto &a = m.timing().curve().pieces, &b = built.curve().pieces;
        REQUIRE(a.size() == b.size());
        bool same = true;
        for (std::size_t k = 0; k < a.size(); ++k) {
            same = same && a[k].degree == b[k].degree && a[k].begin == b[k].begin && a[k].end == b[k].end &&
                   a[k].end_value == b[k].end_value && a[k].has_end_value == b[k].has_end_value;
            for (int c = 0; c <= a[k].degree; ++c) same = same && a[k].coefficients[c] == b[k].coefficients[c];
        }
        CHECK(same);
        CHECK(m.timing().begin() == built.begin());
        CHECK(m.timing().end() == built.end());
        CHECK(m.timing().cycle_advance() == built.cycle_advance());
    }
}
