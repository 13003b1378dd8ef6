// The angular limits of timing.fastest (scriptmotion-spec(5) TIMING): the solved motion keeps
// max_angular_speed and max_angular_acceleration when its omega and alpha are sampled densely
// (an independent check of the certificate), binds, and refuses what no timing can meet with
// the place; the certificate's enclosures of omega, alpha and d alpha/dt hold the motion's own
// values and their finite differences.

#include "test_support.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/summary/timing_report.hpp>
#include <scriptmotion/timing/fastest.hpp>
#include "timing/fastest_angular.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <optional>
#include <random>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

// A camera dolly's path: 5 to 9 control points over the floor, z within 0.3 (its tangent stays
// far from the up direction z, where the follow_path frame is undefined).
std::string dolly_path(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> floor(-2, 2), height(-0.3, 0.3);
    const int n = 5 + static_cast<int>(rng() % 5);
    std::string out = "path: {bspline: {points: [";
    for (int i = 0; i < n; ++i) {
        const double x = floor(rng), y = floor(rng), z = height(rng);  // (in this order: operands of + are unsequenced)
        out += std::string(i ? ", " : "") + "[" + number_text(x) + ", " + number_text(y) + ", " + number_text(z) + "]";
    }
    return out + "]}}\n";
}

struct AngularLimits {
    double speed = INFINITY, acceleration = INFINITY, angular_speed = INFINITY, angular_acceleration = INFINITY;
};

// Random limits with at least one angular one; end speeds in 1 case of 4.
std::string random_limits(std::mt19937_64& rng, AngularLimits& l) {
    std::uniform_real_distribution<double> unit(0, 1);
    l.speed = 0.5 + 2.5 * unit(rng);
    std::string out = "timing:\n  fastest:\n    max_speed: " + number_text(l.speed) + "\n";
    if (rng() % 2) l.acceleration = 1 + 5 * unit(rng), out += "    max_acceleration: " + number_text(l.acceleration) + "\n";
    const int which = static_cast<int>(rng() % 3);
    if (which != 1) l.angular_speed = 0.3 + 2.7 * unit(rng), out += "    max_angular_speed: " + number_text(l.angular_speed) + "\n";
    if (which != 0) {
        l.angular_acceleration = 0.5 + 9.5 * unit(rng);
        out += "    max_angular_acceleration: " + number_text(l.angular_acceleration) + "\n";
    }
    if (rng() % 4 == 0) {
        const double v0 = 0.1 * unit(rng), v1 = 0.1 * unit(rng);
        out += "    start_speed: " + number_text(v0) + "\n    end_speed: " + number_text(v1) + "\n";
    }
    return out;
}

// The largest value / limit of each quantity over n samples evenly over the motion.
struct Ratios {
    double speed = 0, acceleration = 0, angular_speed = 0, angular_acceleration = 0;
};
Ratios sampled(const Motion& m, const AngularLimits& l, std::size_t n) {
    const std::vector<State> states = even_states(m, n);
    Ratios r;
    for (const State& s : states) {
        r.speed = std::max(r.speed, norm(s.velocity) / l.speed);
        r.acceleration = std::max(r.acceleration, norm(s.acceleration) / l.acceleration);
        r.angular_speed = std::max(r.angular_speed, norm(s.angular_velocity) / l.angular_speed);
        r.angular_acceleration = std::max(r.angular_acceleration, norm(s.angular_acceleration) / l.angular_acceleration);
    }
    return r;
}

// Every sampled quantity within 1e-12 of its limit, relative (the certificate's bound).
void check_within_limits(const Ratios& r) {
    CHECK(r.speed <= 1 + 1e-12);
    CHECK(r.acceleration <= 1 + 1e-12);
    CHECK(r.angular_speed <= 1 + 1e-12);
    CHECK(r.angular_acceleration <= 1 + 1e-12);
}

std::string error_of(const std::string& yaml) {
    try {
        motion_from_yaml(yaml);
    } catch (const SpecError& e) {
        return e.what();
    }
    return "no error";
}

const char* kRotations[] = {"rotation: {follow_path: {forward: [1, 0, 0], up: [0, 0, 1]}}\n",
                            "rotation: {look_at: {point: [0.5, -3.5, 1.5], forward: [1, 0, 0], up: [0, 0, 1]}}\n"};

}  // namespace

TEST_CASE("fastest angular: random dolly paths with follow_path and look_at keep the angular limits, sampled densely, and bind") {
    std::mt19937_64 rng(2525);
    int solved = 0, angular_binds = 0, close = 0;
    double worst = 0, loosest = 1;
    std::vector<double> seconds;  // each case's second largest ratio, of two limits or more
    for (int k = 0; k < 40; ++k) {
        AngularLimits l;
        const std::string yaml = "scriptmotion: 1\n" + dolly_path(rng) + random_limits(rng, l) + kRotations[k % 2];
        INFO(yaml);
        std::optional<Motion> built;
        try {
            built = motion_from_yaml(yaml);
        } catch (const SpecError& e) {
            // Only given end speeds that the path cannot meet may be refused.
            const std::string what = e.what();
            CHECK_MESSAGE((what.find("start_speed") != std::string::npos || what.find("end_speed") != std::string::npos), what);
            continue;
        }
        ++solved;
        const Motion& m = *built;
        const Ratios r = sampled(m, l, 20001);
        worst = std::max({worst, r.speed, r.acceleration, r.angular_speed, r.angular_acceleration});
        check_within_limits(r);
        // Binds: info's extreme finder puts some limit at its value, within 1e-3 always and
        // within 1e-5 mostly (the grid's excess between nodes is stretched away over the whole
        // timing, so the other limits keep that much below theirs), an angular one often.
        const std::optional<TimingReport> report = timing_report(m);
        REQUIRE(report);
        double top = 0, angular = 0, second = 0;
        for (const LimitReport& x : report->limits) {
            CHECK(x.value <= x.limit * (1 + 1e-12));
            second = std::max(second, std::min(top, x.value / x.limit));
            top = std::max(top, x.value / x.limit);
            if (x.key.find("angular") != std::string::npos) angular = std::max(angular, x.value / x.limit);
        }
        loosest = std::min(loosest, top);
        CHECK(top >= 1 - 1e-3);
        close += top >= 1 - 1e-5;
        // (A timing stretched as a whole for one limit's excess keeps every other limit below
        // its value by that much: the second largest ratio shows it.)
        if (report->limits.size() >= 2) seconds.push_back(second);
        angular_binds += angular >= 1 - 1e-5;
    }
    MESSAGE("solved " << solved << " of 40; worst sampled ratio " << worst << ", smallest binding ratio " << loosest
                      << "; within 1e-5 in " << close << ", an angular limit within 1e-5 in " << angular_binds);
    std::sort(seconds.begin(), seconds.end());
    REQUIRE(!seconds.empty());
    MESSAGE("second largest ratio: median " << seconds[seconds.size() / 2] << ", lower quartile " << seconds[seconds.size() / 4] << ", least "
                                            << seconds.front());
    CHECK(seconds[seconds.size() / 2] >= 1 - 1e-4);
    CHECK(solved >= 35);
    CHECK(close >= solved * 3 / 4);
    CHECK(angular_binds >= solved / 3);
}

TEST_CASE("fastest angular: the enclosures of omega, alpha and d alpha/dt hold the motion's values and its finite differences") {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(0, 1);
    int compared = 0;
    for (int k = 0; k < 8; ++k) {
        const std::string yaml = "scriptmotion: 1\n" + dolly_path(rng) + "timing: {ease_in_out: {duration: 3}}\n" + kRotations[k % 2];
        INFO(yaml);
        const Motion m = motion_from_yaml(yaml);
        const Spec spec = parse_spec(yaml, "test.yaml");
        FastestSpec f;
        f.max_angular_speed = 1;
        const AngularFrame frame = angular_frame(f, spec.rotation, spec.source);
        REQUIRE(frame.aim == (k % 2 ? AngularFrame::Aim::point : AngularFrame::Aim::tangent));
        const ArcLength& arc = m.arc_length();
        for (int q = 0; q < 50; ++q) {
            const double t = 0.05 + 2.9 * unit(rng), h = 1e-5;
            ArcLengthHint hint;
            const State s = m.at(t), before = m.at(t - h), after = m.at(t + h);
            const PathLocation at = arc.locate(s.distance, hint);
            // (Away from the timing's knots and the path's joints, where s'' or C''' jump.)
            if (!m.breakpoints(t - 2 * h, t + 2 * h).empty()) continue;
            TimingHint th;
            const TimingJet jet = m.timing().at(t, th);
            const AngularBox box = enclose_angular(frame, arc.path().pieces[at.piece], Interval::point(at.x), Interval::point(jet.speed),
                                                   Interval::point(jet.acceleration), Interval::point(jet.jerk));
            const Vec3 omega = s.angular_velocity, alpha = s.angular_acceleration;
            // Central differences at h and h / 2, extrapolated (Richardson: error O(h^4), where the
            // frame turns fast near the target and its rates' higher derivatives are large).
            const State near_before = m.at(t - h / 2), near_after = m.at(t + h / 2);
            const Vec3 fd_alpha = ((near_after.angular_velocity - near_before.angular_velocity) / h * 4 -
                                   (after.angular_velocity - before.angular_velocity) / (2 * h)) / 3;
            const Vec3 fd_jerk = ((near_after.angular_acceleration - near_before.angular_acceleration) / h * 4 -
                                  (after.angular_acceleration - before.angular_acceleration) / (2 * h)) / 3;
            const double scale_w = norm(omega) + 1e-9, scale_a = norm(alpha) + norm(omega), scale_j = norm(fd_jerk) + scale_a;
            const double w[3] = {omega.x, omega.y, omega.z}, a[3] = {alpha.x, alpha.y, alpha.z};
            const double fa[3] = {fd_alpha.x, fd_alpha.y, fd_alpha.z}, fj[3] = {fd_jerk.x, fd_jerk.y, fd_jerk.z};
            for (int i = 0; i < 3; ++i) {
                // The runtime's own evaluation (other formulas, rounded) within 1e-12 of the enclosure ...
                CHECK(box.omega[i].lo - 1e-12 * scale_w <= w[i]);
                CHECK(w[i] <= box.omega[i].hi + 1e-12 * scale_w);
                CHECK(box.alpha[i].lo - 1e-12 * scale_a <= a[i]);
                CHECK(a[i] <= box.alpha[i].hi + 1e-12 * scale_a);
                // ... and the finite differences of the built motion's rates.
                CHECK(std::abs(fa[i] - (box.alpha[i].lo + box.alpha[i].hi) / 2) <= 1e-6 * scale_a);
                CHECK(std::abs(fj[i] - (box.jerk[i].lo + box.jerk[i].hi) / 2) <= 1e-4 * scale_j);
            }
            ++compared;
        }
    }
    CHECK(compared >= 300);
}

TEST_CASE("fastest angular: what no timing can meet is a located error naming the limit and the place") {
    const std::string curve = "scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [1,2,0], [3,3,0.5], [4,1,1], [6,2,1], [7,0,0]]}}\n";
    const std::string follow = kRotations[0];
    // A corner (a control point three times): the follow_path frame jumps by the tangent's turn.
    CHECK(error_of("scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [1,0,0], [2,0,0], [2,0,0], [2,0,0], [2,1,0.2], [2,2,0.5]]}}\n"
                   "timing: {fastest: {max_speed: 2, max_angular_speed: 1}}\n" + follow) ==
          "test.yaml:3:53: error: timing.fastest.max_angular_speed: the path has a corner at s = 1.9999999999999998 of the path's "
          "4.06259924190033 (its tangent turns by 1.5707963267948961 rad there in no distance): the follow_path frame jumps, "
          "which no timing keeps within an angular limit");
    // A start speed above the angular speed's cap where the path starts turning.
    const std::string corner = "scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [1,0,0], [1,1,0], [2,1,0]]}}\n";
    const std::string fast_start = error_of(corner + "timing: {fastest: {max_speed: 2, max_angular_speed: 0.1, start_speed: 1}}\n" + follow);
    CHECK(fast_start.find("timing.fastest.start_speed: the speed 1 is above the speed limit") != std::string::npos);
    CHECK(fast_start.find("of max_speed and axis_speed and max_angular_speed at the start of the path") != std::string::npos);
    // A start speed the angular acceleration cannot brake before the path turns faster.
    const std::string braking =
        error_of(corner + "timing: {fastest: {max_speed: 2, max_angular_acceleration: 0.01, start_speed: 0.2}}\n" + follow);
    CHECK(braking.find("timing.fastest.start_speed: the start speed 0.2 cannot be met at s = ") != std::string::npos);
    // Undefined frames: the target on the path, the tangent along up.
    CHECK(error_of(curve + "timing: {fastest: {max_speed: 2, max_angular_speed: 1}}\n"
                           "rotation: {look_at: {point: [7, 0, 0], forward: [1, 0, 0], up: [0, 0, 1]}}\n")
              .find("rotation.look_at.point: the path passes through the target at s = ") != std::string::npos);
    CHECK(error_of("scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [0,0,1], [0,0,2], [1,0,3]]}}\n"
                   "timing: {fastest: {max_speed: 2, max_angular_speed: 1}}\n" + follow)
              .find("rotation.follow_path: the path's tangent comes within 1e-6 rad of the up direction at s = 0 of the path's") !=
          std::string::npos);
    // Limits themselves, and combinations not supported.
    CHECK(error_of(curve + "timing: {fastest: {max_speed: 2, max_angular_acceleration: -1}}\n" + follow)
              .find("timing.fastest.max_angular_acceleration: expected a positive, finite limit, found -1") != std::string::npos);
    // A scene aims a look_at body from world positions: its rotation depends on time.
    const std::string scene = scene_build_error(
        "scriptmotion: 1\nbodies:\n"
        "  target:\n    path: {bspline: {points: [[0,5,0], [1,5,0], [2,5,0], [3,5,0]]}}\n"
        "    timing: {constant_speed: {duration: 2}}\n"
        "  camera:\n    path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,0.5], [4,1,1]]}}\n"
        "    timing: {fastest: {max_speed: 1, max_angular_speed: 1}}\n"
        "    rotation: {look_at: {body: target}}\n");
    CHECK(scene.find("timing.fastest.max_angular_speed: a scene aims a look_at body from world positions") != std::string::npos);
}

TEST_CASE("fastest angular: without a turning rotation the limits hold with omega = 0 and change nothing") {
    const std::string base = "scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [1,2,0], [3,3,0.5], [4,1,1]]}}\n";
    const Motion plain = motion_from_yaml(base + "timing: {fastest: {max_speed: 1, max_acceleration: 2}}\n");
    for (const std::string rotation : {"", "rotation: {fixed: [1, 0, 0, 0]}\n"}) {
        const Motion m = motion_from_yaml(base + "timing: {fastest: {max_speed: 1, max_acceleration: 2, max_angular_speed: 0.1, "
                                                 "max_angular_acceleration: 0.1}}\n" + rotation);
        CHECK(m.end_time() == plain.end_time());
        const std::optional<TimingReport> report = timing_report(m);
        REQUIRE(report);
        for (const LimitReport& x : report->limits) {
            if (x.key.find("angular") != std::string::npos) CHECK(x.value == 0);
        }
    }
}

TEST_CASE("fastest angular: a joint where Omega jumps (a path of degree 2) is passed at rest under max_angular_acceleration") {
    const std::string yaml = "scriptmotion: 1\npath: {bspline: {degree: 2, points: [[0,0,0], [1,2,0], [3,3,0.2], [4,1,0.1], [6,2,0]]}}\n"
                             "timing: {fastest: {max_speed: 1, max_angular_acceleration: 2}}\n" + std::string(kRotations[0]);
    const Motion m = motion_from_yaml(yaml);
    AngularLimits l;
    l.speed = 1, l.angular_acceleration = 2;
    const Ratios r = sampled(m, l, 40001);
    check_within_limits(r);
    CHECK(std::max(r.speed, r.angular_acceleration) >= 0.99);
    // info's extreme finder too, which evaluates at the joints' instants themselves (where the
    // runtime may pair the piece of the path before the joint with the timing's piece after it).
    const std::optional<TimingReport> report = timing_report(m);
    REQUIRE(report);
    for (const LimitReport& x : report->limits) CHECK(x.value <= x.limit * (1 + 1e-12));
    // At each interior joint the speed is zero: the time there found by bisection on s(t).
    for (std::size_t j = 1; j + 1 < m.arc_length().piece_starts().size(); ++j) {
        const double joint = m.arc_length().piece_starts()[j];
        double lo = m.start_time(), hi = m.end_time();
        for (int k = 0; k < 100; ++k) (m.at(lo + (hi - lo) / 2).distance < joint ? lo : hi) = lo + (hi - lo) / 2;
        CHECK(norm(m.at(hi).velocity) <= 1e-6);
    }
}

TEST_CASE("fastest angular: the same bits on every run, and plan's spec evaluates to the same bytes") {
    const std::string yaml = "scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [1,2,0], [3,3,0.5], [4,1,1], [6,2,1], [7,0,0]]}}\n"
                             "timing: {fastest: {max_speed: 2, max_acceleration: 4, max_angular_speed: 0.6, max_angular_acceleration: 1}}\n" +
                             std::string(kRotations[1]);
    const FastestPlan one = plan_fastest(parse_spec(yaml, "test.yaml")), two = plan_fastest(parse_spec(yaml, "test.yaml"));
    CHECK(one.timing.points == two.timing.points);
    CHECK(one.timing.knots == two.timing.knots);
    REQUIRE(one.maxima.size() == 4);
    CHECK(one.maxima[2].key == "max_angular_speed");
    CHECK(one.maxima[3].key == "max_angular_acceleration");
    // plan's explicit spline evaluates to the same bytes, omega and alpha included.
    const std::string dolly = std::string(SCRIPTMOTION_SOURCE_DIR) + "/specs/fastest/dolly_follow_path.yaml";
    ScratchDir dir("fastest-angular-plan");
    const CommandResult plan = run_cli("plan '" + dolly + "' -o '" + (dir / "planned.yaml").string() + "'");
    REQUIRE(plan.status == 0);
    const std::string planned = read_file(dir / "planned.yaml");
    CHECK(planned.find("max_angular_speed") != std::string::npos);  // the comments give each limit's maximum
    const CommandResult a = run_cli("eval '" + dolly + "' --samples 2001");
    const CommandResult b = run_cli("eval '" + (dir / "planned.yaml").string() + "' --samples 2001");
    REQUIRE(a.status == 0);
    REQUIRE(b.status == 0);
    CHECK(a.out.size() > 100000);
    CHECK(a.out == b.out);
}

TEST_CASE("fastest angular: the camera dolly example keeps its pan limits and its pan rate binds") {
    const Motion m = build_motion(load_spec(std::string(SCRIPTMOTION_SOURCE_DIR) + "/specs/fastest/dolly_follow_path.yaml"));
    CHECK(m.warnings().empty());
    AngularLimits l;
    l.speed = 1.2, l.acceleration = 1.5, l.angular_speed = 0.5, l.angular_acceleration = 1;
    const Ratios r = sampled(m, l, 100001);
    check_within_limits(r);
    const std::optional<TimingReport> report = timing_report(m);
    REQUIRE(report);
    REQUIRE(report->limits.size() == 4);
    CHECK(report->limits[2].key == "max_angular_speed");
    CHECK(report->limits[2].value >= 0.5 * (1 - 1e-6));
}

TEST_CASE("fastest angular: with max_jerk too, every limit holds sampled densely, and the duration never grows with max_jerk") {
    // Rest to rest (a curved path with max_jerk takes no end speeds); the jerk of the test's
    // own: central differences of the motion's exact acceleration, h = 1e-6 of the duration.
    std::mt19937_64 rng(2527);
    std::uniform_real_distribution<double> unit(0, 1);
    int solved = 0;
    double worst = 0;
    for (int k = 0; k < 8; ++k) {
        AngularLimits l;
        l.speed = 0.5 + 2.5 * unit(rng), l.acceleration = 1 + 5 * unit(rng);
        l.angular_speed = 0.3 + 2.7 * unit(rng), l.angular_acceleration = 0.5 + 9.5 * unit(rng);
        const std::string head = "scriptmotion: 1\n" + dolly_path(rng) + "timing:\n  fastest:\n    max_speed: " + number_text(l.speed) +
                                 "\n    max_acceleration: " + number_text(l.acceleration) + "\n    max_angular_speed: " +
                                 number_text(l.angular_speed) + "\n    max_angular_acceleration: " + number_text(l.angular_acceleration) + "\n";
        double previous = INFINITY;
        for (const double factor : {3.0, 100.0, 1e4}) {
            const double jerk = factor * l.acceleration * l.acceleration / l.speed;
            const std::string yaml = head + "    max_jerk: " + number_text(jerk) + "\n" + kRotations[k % 2];
            INFO(yaml);
            const Motion m = motion_from_yaml(yaml);
            ++solved;
            const Ratios r = sampled(m, l, 20001);
            check_within_limits(r);
            worst = std::max({worst, r.speed, r.acceleration, r.angular_speed, r.angular_acceleration});
            const double d = m.end_time() - m.start_time(), h = 1e-6 * d;
            double largest = 0;
            for (int q = 1; q < 2000; ++q) {
                const double t = m.start_time() + d * q / 2000;
                const Vec3 a0 = m.at(t - h).acceleration, a1 = m.at(t + h).acceleration;
                largest = std::max(largest, norm(Vec3{a1.x - a0.x, a1.y - a0.y, a1.z - a0.z}) / (2 * h));
            }
            CHECK(largest <= jerk * (1 + 1e-4));  // (the difference quotient's own error)
            CHECK(d <= previous);
            previous = d;
        }
    }
    MESSAGE("angular limits with max_jerk: " << solved << " solved, worst sampled ratio " << worst);
}
