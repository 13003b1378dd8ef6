// `scriptmotion info`: extremes against closed forms, --json, and --max-* limits.

#include "test_support.hpp"

#include <scriptmotion/summary/summary.hpp>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

const char* const kLine = R"(scriptmotion: 1
name: line
path: {bspline: {points: [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]}}
timing: {ease_in_out: {start: 1, duration: 2}}
)";

}  // namespace

TEST_CASE("info: extremes of an ease in-out on a line match the closed forms to 1e-9") {
    const MotionSummary s = summarize(motion_from_yaml(kLine));
    // s = L (3x^2 - 2x^3): max speed 1.5 L / D at x = 1/2, max |a| = 6 L / D^2 at both ends.
    CHECK(s.max_speed.value == doctest::Approx(1.5 * 3 / 2).epsilon(1e-12));
    CHECK(s.max_speed.time == doctest::Approx(2).epsilon(1e-6));
    CHECK(s.max_acceleration.value == doctest::Approx(6.0 * 3 / 4).epsilon(1e-12));
    CHECK(s.min_speed.value == 0);
    CHECK(s.max_curvature.value == 0);
    CHECK(s.start_time == 1);
    CHECK(s.end_time == 3);
    CHECK(s.path_length == doctest::Approx(3).epsilon(1e-15));
}

TEST_CASE("info: the maximum between samples is found, not read off the samples") {
    // A velocity spline with a sharp speed peak inside one piece.
    const Motion motion = motion_from_yaml(R"(scriptmotion: 1
path: {bspline: {points: [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]}}
timing:
  bspline:
    points: [[0, 0], [1, 0.1], [1.001, 2.9], [2, 3]]
)");
    const MotionSummary s = summarize(motion);
    // Reference: the maximum of |v| over a very fine sampling, refined by the same motion.
    double best = 0;
    SampleHint hint;
    for (int i = 0; i <= 2000000; ++i) best = std::max(best, motion.at(2.0 * i / 2000000, hint).speed());
    CHECK(s.max_speed.value >= best * (1 - 1e-9));
    CHECK(s.max_speed.value <= best * (1 + 1e-6));
}

TEST_CASE("info: --json parses and --max-* limits exit 1 naming time and position") {
    const CommandResult r = run_cli("info - --json", kLine);
    CHECK(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["name"] == "line");
    CHECK(j["t1"] == 3);
    CHECK(j["max_speed"]["value"].get<double>() == doctest::Approx(2.25).epsilon(1e-12));
    const CommandResult within = run_cli("info - --max-speed 2.26 --max-accel 4.6", kLine);
    CHECK(within.status == 0);
    CHECK(within.out.find("max speed: 2.25") != std::string::npos);
    const CommandResult beyond = run_cli("info - --max-speed 2", kLine);
    CHECK(beyond.status == 1);
    CHECK(beyond.err.rfind("scriptmotion: limit exceeded: speed 2.25", 0) == 0);
    CHECK(beyond.err.find("at t = 2") != std::string::npos);
    CHECK(run_cli("info -", "scriptmotion: 2\n").status == 2);
}
