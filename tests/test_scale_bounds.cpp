// The numeric range (scriptmotion-spec(5), NUMERIC RANGE): every bound on both sides (just
// inside: accepted and finite everywhere; just outside: refused at its key with its message),
// and random specs of any scale, which either give finite output everywhere or are refused
// with a located message.

#include "test_support.hpp"

#include "curve/path_builder.hpp"  // path_piece_speeds
#include "spec/numeric_range.hpp"  // the bounds themselves

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/output/svg_plot.hpp>
#include <scriptmotion/summary/summary.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <random>
#include <regex>
#include <sstream>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const Quat& q) { return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z); }
bool finite(const State& s) {
    return std::isfinite(s.time) && finite(s.position) && finite(s.velocity) && finite(s.acceleration) &&
           finite(s.orientation) && finite(s.angular_velocity) && finite(s.angular_acceleration) &&
           std::isfinite(s.distance) && std::isfinite(s.path_parameter) && std::isfinite(s.speed());
}
bool finite(const Extreme& e) { return std::isfinite(e.value) && std::isfinite(e.time) && finite(e.position); }

// A computed NaN or infinity written as text ("nan", "-nan", "inf"), as a word.
const std::regex kNonFinite("\\b(nan|inf|infinity)\\b", std::regex::icase);

// What eval, info and plot would print is finite: the states at `samples` times (both ends
// included, and each end's one-sided side), the summary of `info`, and every number of the SVG
// plot (which must also be text: no NUL or other control bytes).
void check_finite_everywhere(const Motion& motion, int samples = 24) {
    const double t0 = motion.start_time(), t1 = motion.end_time();
    REQUIRE(std::isfinite(t0));
    REQUIRE(std::isfinite(t1));
    SampleHint hint;
    for (int i = 0; i <= samples; ++i) {
        const double t = i == samples ? t1 : t0 + (t1 - t0) * i / samples;
        const State s = motion.at(t, hint);
        INFO("t = " << t);
        REQUIRE(finite(s));
        REQUIRE(finite(motion.at(t)));  // cold, too
    }
    const MotionSummary summary = summarize(motion);
    for (const Extreme& e : {summary.min_speed, summary.max_speed, summary.max_acceleration, summary.max_angular_speed,
                             summary.max_angular_acceleration, summary.max_curvature}) {
        REQUIRE(finite(e));
    }
    REQUIRE(std::isfinite(summary.path_length));
    std::ostringstream svg;
    write_svg_plot(svg, motion, PlotOptions{});
    const std::string text = svg.str();
    REQUIRE_FALSE(std::regex_search(text, kNonFinite));
    REQUIRE(std::none_of(text.begin(), text.end(), [](char c) {
        return (static_cast<unsigned char>(c) < 0x20 && c != '\n') || c == 0x7f;
    }));
    static const std::regex number("[-+]?[0-9]*\\.?[0-9]+(e[-+]?[0-9]+)?");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it) {
        REQUIRE(std::isfinite(std::strtod(it->str().c_str(), nullptr)));
    }
}

// The outcome of building a spec from YAML.
struct Built {
    std::optional<Motion> motion;
    std::optional<Diagnostic> error;
};

Built build(const std::string& yaml) {
    Built out;
    try {
        out.motion = motion_from_yaml(yaml);
    } catch (const SpecError& e) {
        out.error = e.diagnostic();
    }
    return out;
}

// A refusal a user can act on: at a line and column, and without a computed NaN or infinity.
void check_located(const Diagnostic& d) {
    INFO(d.format());
    CHECK(d.where.line > 0);
    CHECK(d.where.column > 0);
    CHECK_FALSE(std::regex_search(d.message, kNonFinite));
}

// Accepted, and finite everywhere.
void check_accepted(const std::string& yaml) {
    INFO(yaml);
    const Built b = build(yaml);
    if (b.error) FAIL("refused: " << b.error->format());
    check_finite_everywhere(*b.motion);
}

// Refused at `key` with a message that contains `words`.
void check_refused(const std::string& yaml, const std::string& key, const std::string& words) {
    INFO(yaml);
    const Built b = build(yaml);
    REQUIRE_MESSAGE(b.error.has_value(), "accepted, expected a refusal at " << key);
    check_located(*b.error);
    CHECK(b.error->key_path == key);
    CHECK_MESSAGE(b.error->message.find(words) != std::string::npos, b.error->message);
}

std::string num(double v) { return number_text(v); }

// A cubic B-spline path: four control points, shape times `scale` plus `offset` along x.
std::string bspline_path(double scale, double offset = 0) {
    const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 1}};
    std::string out = "path:\n  bspline:\n    points: [";
    for (int i = 0; i < 4; ++i) {
        out += std::string(i ? ", " : "") + "[" + num(offset + p[i][0] * scale) + ", " + num(p[i][1] * scale) + ", " +
               num(p[i][2] * scale) + "]";
    }
    return out + "]\n";
}

// A duration that keeps the speed about 1 on a path of this scale, within the time range.
double duration_for(double scale) { return std::clamp(scale, 1e-50, 1e50); }

std::string spec(const std::string& path, const std::string& timing, const std::string& rest = "") {
    return "scriptmotion: 1\n" + path + "timing:\n" + timing + rest;
}

std::string constant_speed(double duration, double start = 0) {
    return "  constant_speed: {start: " + num(start) + ", duration: " + num(duration) + "}\n";
}
std::string ease_in_out(double duration, double start = 0) {
    return "  ease_in_out: {start: " + num(start) + ", duration: " + num(duration) + "}\n";
}

// The smallest and largest |dC/dx| of the unit shape of bspline_path() (one piece).
PieceSpeeds unit_shape_speeds() {
    const Motion m = motion_from_yaml(spec(bspline_path(1), constant_speed(1)));
    return path_piece_speeds(m.arc_length().path()).front();
}

// The boundary of acceptance in a positive parameter, by bisection on its logarithm between
// `accepted` and `refused` (accepted at the first, refused at the second).
double boundary(const std::function<bool(double)>& accepts, double accepted, double refused) {
    for (int i = 0; i < 30; ++i) {
        const double mid = std::sqrt(accepted) * std::sqrt(refused);
        (accepts(mid) ? accepted : refused) = mid;
    }
    return std::sqrt(accepted) * std::sqrt(refused);
}

}  // namespace

TEST_CASE("scale bounds: points within 1e150 of the origin, through points at least 1e-150 apart") {
    // A shape a tenth of its distance from the origin: |dC/dx| = 3e149 at most.
    check_accepted(spec(bspline_path(1e149, kLargestCoordinate - 1e149), constant_speed(1e50)));
    check_refused(spec(bspline_path(1e149, 1.0000001 * kLargestCoordinate - 1e149), constant_speed(1e50)),
                  "path.bspline.points[1]", "lies more than 1e150 length units from the origin");
    const auto keys = [](double x) {
        // Chords of nearly equal length at equal times, so that s(t) does not overshoot.
        return "scriptmotion: 1\nkeys:\n  - {t: 0, p: [" + num(x - 2e148) + ", 0, 0]}\n  - {t: 1e50, p: [" + num(x - 1e148) +
               ", 1e147, 0]}\n  - {t: 2e50, p: [" + num(x) + ", 0, 1e147]}\n";
    };
    check_accepted(keys(kLargestCoordinate));
    check_refused(keys(1.0000001 * kLargestCoordinate), "keys[2].p", "lies more than 1e150 length units from the origin");
    // One short chord in a path of size 1 (uniform breakpoints, so they stay distinct).
    const auto through = [](double d) {
        return spec("path:\n  through: [[0, 0, 0], [1, 0, 0], [1, " + num(d) + ", 0], [2, 0, 1]]\n  parameterization: uniform\n",
                    constant_speed(1));
    };
    check_accepted(through(kSmallestPathSpeed));
    check_refused(through(0.99 * kSmallestPathSpeed), "path.through[2]",
                  "point 2 is only about 9.9e-151 length units from point 1");
    // With chord breakpoints the step must also survive the sum before it: 1 + 2^-40 does.
    const auto chord = [](double d) {
        return spec("path:\n  through: [[0, 0, 0], [1, 0, 0], [1, " + num(d) + ", 0], [2, 0, 1]]\n  parameterization: chord\n",
                    constant_speed(1));
    };
    check_accepted(chord(0x1p-40));
    check_refused(chord(0x1p-54), "path.through[2]", "rounds to u_1 = 1 in double precision");
}

TEST_CASE("scale bounds: |dC/dx| of every piece within [1e-150, 1e150], and points that coincide only when they do") {
    const PieceSpeeds unit = unit_shape_speeds();
    const double largest = static_cast<double>(unit.largest), smallest = static_cast<double>(unit.smallest);
    REQUIRE(smallest > 0.1);  // a piece without a stop or a near cusp
    const auto path = [](double scale) { return spec(bspline_path(scale), constant_speed(duration_for(scale))); };
    check_accepted(path(0.999 * kLargestPathSpeed / largest));
    check_refused(path(1.001 * kLargestPathSpeed / largest), "path.bspline.points",
                  "are more than about 1e150 length units apart");
    check_accepted(path(1.001 * kSmallestPathSpeed / smallest));
    check_refused(path(0.999 * kSmallestPathSpeed / smallest), "path.bspline.points",
                  "the path is too small for double precision at its piece on u in [0, 1]");
    // 1e-200 apart is a scale problem; equal points are a zero-length path.
    check_refused(path(1e-200), "path.bspline.points", "the path is too small for double precision");
    check_refused(spec("path:\n  bspline:\n    points: [[0.3, 0.7, 0.1], [0.3, 0.7, 0.1], [0.3, 0.7, 0.1], [0.3, 0.7, 0.1]]\n",
                       constant_speed(1)),
                  "path.bspline.points", "the path has zero length: all control points coincide");
    // With follow_path, [1e-100, 1e100]: dK/ds takes 1/|C'|^3.
    const std::string follow = "rotation:\n  follow_path: {up: [0.6, 0, 0.8]}\n";
    const auto following = [&](double scale) { return spec(bspline_path(scale), ease_in_out(duration_for(scale)), follow); };
    check_accepted(following(0.999 * kLargestFollowPathSpeed / largest));
    check_refused(following(1.001 * kLargestFollowPathSpeed / largest), "path.bspline.points",
                  "with rotation.follow_path the path's derivative |dC/dx|");
    check_accepted(following(1.001 * kSmallestFollowPathSpeed / smallest));
    check_refused(following(0.999 * kSmallestFollowPathSpeed / smallest), "path.bspline.points",
                  "with rotation.follow_path the path's derivative |dC/dx|");
}

TEST_CASE("scale bounds: knot spans within [1e-30, 1e30]") {
    // Only the ratios of knots shape a B-spline: the same curve with its knots scaled by h.
    const auto path = [](double h) {
        return spec("path:\n  bspline:\n    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2], [5, 0, 0]]\n    knots: [0, 0, 0, 0, " +
                        num(h) + ", " + num(2 * h) + ", " + num(2 * h) + ", " + num(2 * h) + ", " + num(2 * h) + "]\n",
                    constant_speed(1));
    };
    check_accepted(path(kShortestKnotSpan));
    check_refused(path(0.99 * kShortestKnotSpan), "path.bspline.knots[4]", "knots 3 and 4 are about 9.9e-31 apart");
    check_accepted(path(kLongestKnotSpan));
    check_refused(path(1.01 * kLongestKnotSpan), "path.bspline.knots[4]", "knots 3 and 4 are about 1e+30 apart");
    // The velocity spline's knots too.
    check_refused(spec(bspline_path(1), "  bspline:\n    points: [[0, 0], [1, 0.3], [2, 0.6], [3, 0.8], [4, 1]]\n"
                                        "    knots: [0, 0, 0, 0, 1e-40, 1, 1, 1, 1]\n  distance: fraction\n"),
                  "timing.bspline.knots[4]", "knots 3 and 4 are about 1e-40 apart");
}

TEST_CASE("scale bounds: every timing piece spans dt/dx within [1e-60, 1e60]") {
    // Small paths for short times, so that the rates stay within 1e150 (a separate bound).
    for (const auto& form : {constant_speed, ease_in_out}) {
        const std::string key = form(1, 0).find("constant") != std::string::npos ? "timing.constant_speed.duration"
                                                                                 : "timing.ease_in_out.duration";
        check_accepted(spec(bspline_path(1e-40), form(kShortestTime, 0)));
        check_refused(spec(bspline_path(1e-40), form(0.99 * kShortestTime, 0)), key,
                      "is below the 1e-60 time units a double holds for a timing piece");
        check_accepted(spec(bspline_path(1), form(kLongestTime, 0)));
        check_refused(spec(bspline_path(1), form(1.01 * kLongestTime, 0)), key,
                      "the duration 1.01e+60 is above the 1e60 time units");
        // The duration really spanned: 1e16 + 1 rounds to 1e16, 1e16 + 2 does not.
        check_accepted(spec(bspline_path(1), form(2, 1e16)));
        check_refused(spec(bspline_path(1), form(1, 1e16)), key, "the duration 1 is lost against the start time 1e+16");
    }
    const auto keys = [](double h) {
        return "scriptmotion: 1\nkeys:\n  - {t: 0, p: [0, 0, 0]}\n  - {t: " + num(h) + ", p: [1e-40, 2e-40, 0]}\n  - {t: " +
               num(2 * h) + ", p: [3e-40, 3e-40, 1e-40]}\n";
    };
    check_accepted(keys(kShortestTime));
    check_refused(keys(0.99 * kShortestTime), "keys[1]", "are only about 9.9e-61 time units apart, below the 1e-60");
    const auto through = [](double h) {
        return spec(bspline_path(1), "  through: [[0, 0], [" + num(h) + ", 0.5], [" + num(2 * h) + ", 1]]\n  distance: fraction\n");
    };
    check_accepted(through(kLongestTime));
    check_refused(through(1.01 * kLongestTime), "timing.through[1]", "are about 1e+60 time units apart, above the 1e60");
    // A velocity spline of four control points is one cubic piece with t(x) = 3 a x.
    const auto velocity = [](double a) {
        return spec(bspline_path(1), "  bspline:\n    points: [[0, 0], [" + num(a) + ", 0.3], [" + num(2 * a) + ", 0.7], [" +
                                         num(3 * a) + ", 1]]\n  distance: fraction\n");
    };
    check_accepted(velocity(0.99 * kLongestTime / 3));
    check_refused(velocity(1.01 * kLongestTime / 3), "timing.bspline",
                  "the velocity spline's piece on v in [0, 1] runs at dt/dx up to about 1e+60 time units (x the");
    // rotation.through: its keys' spacing.
    const auto rotation = [](double h, double duration) {
        return spec(bspline_path(1e-40), constant_speed(duration),
                    "rotation:\n  through:\n    - {t: 0, q: [1, 0, 0, 0]}\n    - {t: " + num(h) +
                        ", axis: [1, 0, 0], angle_deg: 90}\n    - {t: " + num(2 * h) + ", axis: [0, 1, 0], angle_deg: 90}\n");
    };
    check_accepted(rotation(kShortestTime, 2 * kShortestTime));
    check_refused(rotation(0.99 * kShortestTime, 2 * 0.99 * kShortestTime), "rotation.through[1].t",
                  "this key is only about 9.9e-61 time units after the one before");
    check_refused(rotation(1.01 * kLongestTime, kLongestTime), "rotation.through[1].t",
                  "this key is about 1e+60 time units after the one before");
}

TEST_CASE("scale bounds: end angular velocities within 1e70 rad per time unit") {
    const auto rotation = [](double w) {
        return spec(bspline_path(1), constant_speed(2),
                    "rotation:\n  through:\n    - {t: 0, q: [1, 0, 0, 0]}\n    - {t: 1, axis: [1, 0, 0], angle_deg: 90}\n"
                    "    - {t: 2, axis: [0, 1, 0], angle_deg: 90}\n  start_angular_velocity: [" + num(w) + ", 0, 0]\n");
    };
    check_accepted(rotation(kLargestAngularVelocity));
    check_refused(rotation(1.01 * kLargestAngularVelocity), "rotation.start_angular_velocity",
                  "is above the 1e70 rad per time unit");
}

TEST_CASE("scale bounds: speed, acceleration and jerk at most 1e150, the distance at most 1e300") {
    // Bisection on the duration finds where each rate bound refuses; 2% either side is
    // accepted and finite, or refused by that rule at the duration. On a straight line whose
    // control points are evenly spaced (C'' = 0, so no centripetal part) the timing's own rates
    // are the motion's: the bound is checked against the sampled rates there too.
    const auto line = [](double step) {  // a power of two, so that C'' = C''' = 0 exactly
        return "path:\n  bspline:\n    points: [[0, 0, 0], [" + num(step) + ", 0, 0], [" + num(2 * step) + ", 0, 0], [" +
               num(3 * step) + ", 0, 0]]\n";
    };
    // A near cusp (|C'| falls to about 1e-10 of its largest at x = 1/2) whose tangent turns in
    // the y-z plane, away from up: follow_path's angular acceleration goes as |K|^2 S'^2 there.
    const std::string near_cusp = "path:\n  bspline:\n    points: [[0, 0, 0], [1, 1, 0], [0, 1, 0], [1, 0, 1e-10]]\n";
    struct Case {
        std::string name, path;
        std::function<std::string(double)> timing;
        std::string key, words;
        double accepted, refused;  // durations bracketing the boundary
    };
    const std::vector<Case> cases = {
        // L / D (its bound exact); no acceleration, no jerk.
        {"speed", line(0x1p332), [](double d) { return constant_speed(d); }, "timing.constant_speed.duration",
         "the speed could reach about", 1, 1e-55},
        // 6 L / D^2 before the speed 1.5 L / D and the jerk 12 L / D^3, at L = 9.2e149.
        {"acceleration", line(0x3p495), [](double d) { return ease_in_out(d); }, "timing.ease_in_out.duration",
         "the acceleration could reach about", 1e3, 1e-2},
        // 12 L / D^3 (its bound exact) before 18 L / D^2, at L = 2.6e100.
        {"jerk", line(0x1p332), [](double d) { return ease_in_out(d); }, "timing.ease_in_out.duration",
         "the jerk S''' could reach about", 1e10, 1e-20},
        // |K| S'^2, about (1/L) (L/D)^2, before the speed L / D.
        {"centripetal", bspline_path(1e100), [](double d) { return constant_speed(d); }, "timing.constant_speed.duration",
         "|K| S'^2 on the path's bends up to about", 1, 1e-40},
        {"follow_path", near_cusp, [](double d) { return ease_in_out(d); }, "timing.ease_in_out.duration",
         "the follow_path frame's angular", 1, 1e-58},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        const std::string rest = c.name == "follow_path" ? "rotation:\n  follow_path: {up: [0.6, 0, 0.8]}\n" : "";
        const auto yaml = [&](double d) { return spec(c.path, c.timing(d), rest); };
        // The rule that refuses here, not an earlier one: bisect only over what this rule refuses.
        const auto accepts = [&](double d) {
            const Built b = build(yaml(d));
            if (b.error) REQUIRE_MESSAGE(b.error->message.find("could reach") != std::string::npos, b.error->format());
            return !b.error.has_value();
        };
        const double d = boundary(accepts, c.accepted, c.refused);
        check_accepted(yaml(d * 1.02));
        check_refused(yaml(d / 1.02), c.key, c.words);
        if (c.name == "speed" || c.name == "acceleration" || c.name == "jerk") {
            // On these pieces t is linear: the bound is the rate the motion really reaches.
            const Motion m = motion_from_yaml(yaml(d * 1.02));
            double most = 0;
            TimingHint hint;
            for (int i = 0; i <= 400; ++i) {
                const TimingJet j = m.timing().at(m.start_time() + (m.end_time() - m.start_time()) * i / 400, hint);
                most = std::max(most, std::abs(c.name == "speed" ? j.speed : c.name == "acceleration" ? j.acceleration : j.jerk));
            }
            MESSAGE(c.name << ": refused below duration " << d << ", where it reaches " << most);
            CHECK(most <= kLargestRate);
            CHECK(most >= kLargestRate / 1.1);  // 2% inside
        }
    }
    // The distance: on a closed path s may be any number; 1e300 is the most.
    const auto closed = [](double s) {
        return spec("path:\n  bspline:\n    closed: true\n    points: [[0, 0, 0], [4, 0, 0], [4, 4, 0], [0, 4, 1]]\n",
                    "  through: [[0, " + num(s) + "], [1, " + num(s) + "]]\n");
    };
    check_accepted(closed(kLargestDistance));
    check_refused(closed(1.01 * kLargestDistance), "timing.through", "the distance s along the path would reach about 1e+300");
}

TEST_CASE("scale bounds: directions and quaternions of any size are normalised exactly; only zero is refused") {
    // Scaled by a power of two before |v|^2 is taken: 1e-300 and 1e300 times a direction give
    // the bits of the direction itself (|v|^2 underflowed or overflowed before: "has no
    // direction", "the zero quaternion", "quaternion is too large").
    const auto orientation = [](const std::string& rotation) {
        return motion_from_yaml(spec(bspline_path(1), constant_speed(2), "rotation:\n" + rotation)).at(0.7);
    };
    const auto through = [](const std::string& a, const std::string& q) {
        return "  through:\n    - {t: 0, q: [" + q + "]}\n    - {t: 2, axis: [" + a + "], angle_deg: 75}\n";
    };
    const State unit = orientation(through("0.25, 0, 0.5", "0.5, 0.25, 0, 0"));
    const auto times = [](double k, double v) { return number_text(k * v); };
    for (const double k : {0x1p-1000, 0x1p1000, 0x1p-1070}) {
        INFO("scale " << k);
        const State scaled = orientation(through(times(k, 0.25) + ", 0, " + times(k, 0.5),
                                                 times(k, 0.5) + ", " + times(k, 0.25) + ", 0, 0"));
        CHECK(scaled.orientation == unit.orientation);
        CHECK(scaled.angular_velocity == unit.angular_velocity);
        const State fixed = orientation("  fixed: [" + times(k, 0.5) + ", " + times(k, 0.25) + ", 0, 0]\n");
        CHECK(fixed.orientation == orientation("  fixed: [0.5, 0.25, 0, 0]\n").orientation);
        const State follow = orientation("  follow_path: {forward: [" + times(k, 1) + ", " + times(k, 0.5) + ", 0], up: [0, " +
                                         times(k, 0.5) + ", " + times(k, 1) + "]}\n");
        CHECK(follow.orientation == orientation("  follow_path: {forward: [1, 0.5, 0], up: [0, 0.5, 1]}\n").orientation);
    }
    check_refused(spec(bspline_path(1), constant_speed(2), "rotation:\n  fixed: [0, 0, 0, 0]\n"), "rotation.fixed",
                  "the zero quaternion is not a rotation");
    check_refused(spec(bspline_path(1), constant_speed(2), "rotation:\n" + through("0, 0, 0", "1, 0, 0, 0")),
                  "rotation.through[1].axis", "the axis [0, 0, 0] has no direction");
}

TEST_CASE("scale bounds: info ends and is exact when the start is far larger than the duration") {
    // Its golden-section search narrowed the bracket to 1e-12 of the duration, finer than the
    // doubles near t = 3600 (4.5e-13 apart) for a duration of 0.01: it never ended.
    const Motion motion = motion_from_yaml(spec(bspline_path(1), constant_speed(0.01, 3600)));
    const MotionSummary summary = summarize(motion);
    const double speed = motion.path_length() / (motion.end_time() - motion.start_time());
    CHECK(summary.max_speed.value == doctest::Approx(speed).epsilon(1e-12));
    CHECK(summary.min_speed.value == doctest::Approx(speed).epsilon(1e-12));
    check_finite_everywhere(motion);
}

namespace {

// A random spec of any scale: a B-spline, through or keys path of size 10^U(-150, 150),
// sometimes far from the origin; a timing of any form whose start and durations are
// 10^U(-100, 100); sometimes repeated on a closed path; and any rotation form.
std::string random_spec(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> unit(0, 1), sym(-1, 1);
    const auto chance = [&](double p) { return unit(rng) < p; };
    const auto power = [&](double lo, double hi) { return std::pow(10.0, lo + (hi - lo) * unit(rng)); };
    const auto text = [](double v) {
        char b[40];
        std::snprintf(b, sizeof b, "%.17g", v);
        return std::string(b);
    };
    const double length = power(-150, 150);
    const double offset = chance(0.2) ? length * power(0, 3) * (chance(0.5) ? 1 : -1) : 0;
    const auto point = [&] {
        return "[" + text(offset + length * sym(rng)) + ", " + text(length * sym(rng)) + ", " + text(length * sym(rng)) + "]";
    };
    // One time scale per spec: mostly that of a speed of 10^U(-30, 30) on this path, else any.
    const double scale = chance(0.7) ? length * power(-30, 30) : power(-100, 100);
    const double sign = chance(0.5) ? 1 : -1;
    const double start = chance(0.5) ? 0 : chance(0.5) ? sign * scale * power(0, 10) : sign * power(-100, 100);
    const auto span = [&] { return scale * (0.5 + 1.5 * unit(rng)); };
    std::vector<double> times{start};  // the key times of the timing's own forms
    const int keys = 3 + static_cast<int>(rng() % 3);
    for (int i = 1; i < keys; ++i) times.push_back(times.back() + span());
    std::string out = "scriptmotion: 1\n";
    const int path_form = static_cast<int>(rng() % 3);
    bool closed = false;
    double t_end = 0;
    if (path_form == 2) {  // keys
        out += "keys:\n";
        for (double t : times) out += "  - {t: " + text(t) + ", p: " + point() + "}\n";
        t_end = times.back();
    } else {
        closed = chance(0.25);
        if (path_form == 0) {
            const int degree = 2 + static_cast<int>(rng() % 4);
            out += "path:\n  bspline:\n    degree: " + std::to_string(degree) + (closed ? "\n    closed: true" : "") + "\n    points: [";
            const int n = degree + 1 + static_cast<int>(rng() % 3);
            for (int i = 0; i < n; ++i) out += (i ? ", " : "") + point();
            out += "]\n";
        } else {
            out += "path:\n  through: [";
            const int n = 3 + static_cast<int>(rng() % 3);
            for (int i = 0; i < n; ++i) out += (i ? ", " : "") + point();
            const char* forms[] = {"uniform", "chord", "centripetal"};
            out += std::string("]\n  parameterization: ") + forms[rng() % 3] + (closed ? "\n  closed: true" : "") + "\n";
        }
        out += "timing:\n";
        const int timing_form = static_cast<int>(rng() % 4);
        double duration = 0;
        if (timing_form < 2) {
            duration = span();
            out += std::string("  ") + (timing_form == 0 ? "constant_speed" : "ease_in_out") + ": {start: " + text(start) +
                   ", duration: " + text(duration) + "}\n";
            times = {start, start + duration};
        } else {
            // s from 0 to 1 of the path, increasing (a closed path may run past 1).
            std::vector<double> s{0};
            for (std::size_t i = 1; i < times.size(); ++i) s.push_back(i + 1 == times.size() ? 1 : s.back() + (1 - s.back()) * unit(rng));
            const std::string degree = std::to_string(std::min<std::size_t>(3, times.size() - 1));
            out += timing_form == 2 ? "  through: [" : "  bspline:\n    degree: " + degree + "\n    points: [";
            for (std::size_t i = 0; i < times.size(); ++i) out += (i ? ", " : "") + ("[" + text(times[i]) + ", " + text(s[i]) + "]");
            out += "]\n  distance: fraction\n";
        }
        if (closed && timing_form != 2 && chance(0.5)) {
            const int repeat = 2 + static_cast<int>(rng() % 1000);
            out += "  repeat: " + std::to_string(repeat) + "\n";
            times.back() = times.front() + (times.back() - times.front()) * repeat;
        }
        t_end = times.back();
    }
    switch (rng() % 5) {
        case 0: out += "rotation:\n  fixed: [" + text(power(-100, 100)) + ", " + text(sym(rng)) + ", 0, 0]\n"; break;
        case 1: out += "rotation:\n  follow_path: {up: [" + text(sym(rng)) + ", " + text(sym(rng)) + ", 1]}\n"; break;
        case 2:
            if (path_form != 2) {
                out += "rotation:\n  through:\n    - {t: " + text(times.front()) + ", q: [1, 0, 0, 0]}\n    - {t: " + text(t_end) +
                       ", axis: [" + text(sym(rng)) + ", " + text(sym(rng)) + ", 1], angle_deg: " + text(360 * sym(rng)) + "}\n";
                if (chance(0.5)) out += "  start_angular_velocity: [" + text(power(-80, 80)) + ", 0, 0]\n";
            }
            break;
        default: break;  // none
    }
    return out;
}

}  // namespace

TEST_CASE("scale bounds: random specs of any scale give finite output everywhere, or a located refusal") {
    std::mt19937_64 rng(20261214);
    int accepted = 0, refused = 0;
    for (int i = 0; i < 240; ++i) {
        const std::string yaml = random_spec(rng);
        INFO("spec " << i << ":\n" << yaml);
        const Built b = build(yaml);
        if (b.error) {
            ++refused;
            check_located(*b.error);
        } else {
            ++accepted;
            check_finite_everywhere(*b.motion, 12);
        }
    }
    MESSAGE("random specs: " << accepted << " accepted (finite everywhere), " << refused << " refused with a location");
    CHECK(accepted >= 60);  // both outcomes are exercised
    CHECK(refused >= 60);
}
