// What binds a fastest timing (summary/timing_report.hpp, scriptmotion(1) INFO): each maximum
// against an independent dense sampling of the built motion (and the jerk against differences
// of its acceleration), the active fractions against counted samples, nothing for other timing
// forms, and the JSON's layout.

#include "test_support.hpp"

#include <scriptmotion/summary/summary.hpp>
#include <scriptmotion/summary/summary_json.hpp>
#include <scriptmotion/summary/timing_report.hpp>

#include <doctest/doctest.h>

#include <cmath>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

constexpr const char* kCurved = R"(scriptmotion: 1
path:
  through: [[0, 0, 0], [1, 0.2, 0], [1.6, 0.9, 0.3], [2.4, 1.0, 0.1]]
timing:
  fastest: {max_speed: 1, max_acceleration: 2, axis_speed: [0.9, 5, 5], axis_acceleration: [5, 1.5, 5]}
)";

constexpr const char* kLine = R"(scriptmotion: 1
path:
  bspline: {points: [[0, 0, 0], [0.06, 0.08, 0], [0.3, 0.4, 0], [0.6, 0.8, 0]]}  # a straight line, unevenly parametrised
timing:
  fastest: {max_speed: 1, max_acceleration: 2, max_jerk: 10}
)";

double quantity(const std::string& key, int axis, const State& s) {
    const Vec3& v = key.find("speed") != std::string::npos ? s.velocity : s.acceleration;
    if (axis < 0) return norm(v);
    return std::abs(axis == 0 ? v.x : axis == 1 ? v.y : v.z);
}

}  // namespace

TEST_CASE("timing_report: maxima and active fractions agree with a dense sampling of the motion") {
    const Motion motion = motion_from_yaml(kCurved);
    const auto report = timing_report(motion);
    REQUIRE(report);
    CHECK(report->duration == motion.end_time() - motion.start_time());
    REQUIRE(report->limits.size() == 8);  // max_speed, max_acceleration, axis_speed x3, axis_acceleration x3
    const int n = 200000;
    std::vector<State> states(n + 1);
    SampleHint hint;
    for (int i = 0; i <= n; ++i) states[i] = motion.at(motion.start_time() + report->duration * i / n, hint);
    for (const LimitReport& l : report->limits) {
        CAPTURE(l.key);
        CAPTURE(l.axis);
        double most = 0, active = 0;
        for (const State& s : states) {
            const double q = quantity(l.key, l.axis, s);
            most = std::max(most, q);
            active += q >= l.limit * (1 - kActiveTolerance) ? 1 : 0;
        }
        // The refined maximum is at least every sample's, and is the quantity at its own time.
        CHECK(l.value >= most * (1 - 1e-15));
        CHECK(l.value <= l.limit * (1 + 1e-12));
        const State at = motion.at(l.time);
        CHECK(quantity(l.key, l.axis, at) == doctest::Approx(l.value).epsilon(1e-12));
        CHECK(at.distance == l.distance);
        CHECK(at.path_parameter == l.path_parameter);
        CHECK(norm(at.position - l.position) == 0);
        CHECK(l.active_fraction == doctest::Approx(active / (n + 1)).epsilon(2e-3));
    }
    // The binding limits are active for a good part of the time; axis_speed[1], far off, never.
    CHECK(report->limits[0].key == "max_speed");
    CHECK(report->limits[0].active_fraction + report->limits[2].active_fraction > 0.2);
    CHECK(report->limits[3].key == "axis_speed");
    CHECK(report->limits[3].axis == 1);
    CHECK(report->limits[3].active_fraction == 0);
}

TEST_CASE("timing_report: the jerk is da/dt, checked by central differences of the acceleration") {
    const Motion motion = motion_from_yaml(kLine);
    const auto report = timing_report(motion);
    REQUIRE(report);
    REQUIRE(report->limits.size() == 3);
    const LimitReport& jerk = report->limits[2];
    CHECK(jerk.key == "max_jerk");
    CHECK(jerk.value <= 10 * (1 + 1e-8));
    CHECK(jerk.value >= 10 * (1 - 1e-6));
    // The differences away from the timing's knots (where the jerk jumps).
    const auto knots = motion.breakpoints(motion.start_time(), motion.end_time());
    double most = 0;
    const double h = 1e-5;
    for (int i = 1; i < 2000; ++i) {
        const double t = motion.start_time() + (motion.end_time() - motion.start_time()) * i / 2000;
        bool near_knot = false;
        for (const double k : knots) near_knot = near_knot || std::abs(t - k) < 2 * h;
        if (near_knot) continue;
        const Vec3 d = (motion.at(t + h).acceleration - motion.at(t - h).acceleration) * (1 / (2 * h));
        most = std::max(most, norm(d));
    }
    CHECK(most == doctest::Approx(jerk.value).epsilon(1e-4));
    CHECK(jerk.active_fraction > 0.1);
}

TEST_CASE("timing_report: other timing forms have none, and their summary JSON no limits") {
    const Motion motion = motion_from_yaml(kConstantSpeedSpec);
    CHECK(!timing_report(motion));
    CHECK(!summarize(motion).timing);
    CHECK(summary_json("x", summarize(motion)).find("limits") == std::string::npos);
}

TEST_CASE("timing_report_json: each limit under its key, axis limits as arrays by axis") {
    const Motion motion = motion_from_yaml(kCurved);
    const std::string json = timing_report_json(*timing_report(motion));
    CHECK(json.rfind("{\"duration\":", 0) == 0);
    CHECK(json.find(",\"tolerance\":1e-06,\"max_speed\":{\"limit\":1,\"value\":") != std::string::npos);
    CHECK(json.find(",\"axis_speed\":[{\"limit\":0.9,") != std::string::npos);
    CHECK(json.find("},{\"limit\":5,") != std::string::npos);
    CHECK(json.find(",\"axis_acceleration\":[{\"limit\":5,") != std::string::npos);
    CHECK(json.back() == '}');
    CHECK(summary_json("x", summarize(motion)).find(",\"limits\":" + json + "}") != std::string::npos);
}
