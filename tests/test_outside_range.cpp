// Times outside the motion's time range (scriptmotion(1) --outside; issue 18 item 2): within
// 4 ulps of an end a time is that end in both modes, exactly at the boundary; farther out it is
// refused (error) or taken at the nearest end (clamp), for --at, --times (the co-process),
// --from and --to.

#include "test_support.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/sampling/sampling.hpp>

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

double ulps_after(double t, int n) {
    for (int i = 0; i < n; ++i) t = std::nextafter(t, std::numeric_limits<double>::infinity());
    return t;
}

// A motion over [0, 4], the issue's: 40 steps of 0.1 added up reach 4.000000000000002.
constexpr const char* kFourSeconds = R"(scriptmotion: 1
path: {bspline: {points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]}}
timing: {constant_speed: {start: 0, duration: 4}}
)";

}  // namespace

TEST_CASE("outside: within 4 ulps of max(|t0|, |t1|) a time is the end in both modes, exactly at the boundary") {
    const Motion motion = motion_from_yaml(kFourSeconds);
    const double spacing = std::nextafter(4.0, 5.0) - 4;
    CHECK(end_tolerance(motion.time_range()) == 4 * spacing);
    for (const OutsideRange mode : {OutsideRange::error, OutsideRange::clamp}) {
        CHECK(time_in_range(motion.time_range(), "the motion's", ulps_after(4, 1), mode, "t") == 4);
        CHECK(time_in_range(motion.time_range(), "the motion's", ulps_after(4, 4), mode, "t") == 4);   // the boundary itself
        CHECK(time_in_range(motion.time_range(), "the motion's", -4 * spacing, mode, "t") == 0);       // at 0: ulps of 4, not of 0
        CHECK(time_in_range(motion.time_range(), "the motion's", 2.5, mode, "t") == 2.5);              // inside: itself
        CHECK_THROWS_AS(time_in_range(motion.time_range(), "the motion's", std::nan(""), mode, "t"), ArgumentError);
    }
    CHECK_THROWS_AS(time_in_range(motion.time_range(), "the motion's", ulps_after(4, 5), OutsideRange::error, "t"), ArgumentError);
    CHECK_THROWS_AS(time_in_range(motion.time_range(), "the motion's", -5 * spacing, OutsideRange::error, "t"), ArgumentError);
    CHECK_NOTHROW(time_in_range(motion.time_range(), "the motion's", ulps_after(4, 4), OutsideRange::error, "t"));
    CHECK_THROWS_AS(time_in_range(motion.time_range(), "the motion's", ulps_after(4, 5), OutsideRange::error, "t"), ArgumentError);
    CHECK(time_in_range(motion.time_range(), "the motion's", ulps_after(4, 5), OutsideRange::clamp, "t") == 4);
    CHECK(time_in_range(motion.time_range(), "the motion's", 1e9, OutsideRange::clamp, "t") == 4);
    CHECK(time_in_range(motion.time_range(), "the motion's", -1e9, OutsideRange::clamp, "t") == 0);
    double clock = 0;
    for (int k = 0; k < 40; ++k) clock += 0.1;
    CHECK(clock == 4.000000000000002);  // the issue's clock, 2 ulps past the end
    CHECK(time_in_range(motion.time_range(), "the motion's", clock, OutsideRange::error, "t") == 4);
}

TEST_CASE("outside: the window, clamped into the range with clamp; from after to is refused as given") {
    const Motion motion = motion_from_yaml(kFourSeconds);
    const TimeWindow all = checked_window(motion.time_range(), "the motion's", -1.0, 5.0, OutsideRange::clamp);
    CHECK(all.t0 == 0);
    CHECK(all.t1 == 4);
    const TimeWindow past = checked_window(motion.time_range(), "the motion's", 5.0, 6.0, OutsideRange::clamp);
    CHECK(past.t0 == 4);
    CHECK(past.t1 == 4);
    CHECK_THROWS_AS(checked_window(motion.time_range(), "the motion's", 6.0, 5.0, OutsideRange::clamp), ArgumentError);
    CHECK_THROWS_AS(checked_window(motion.time_range(), "the motion's", -1.0, 5.0), ArgumentError);
    CHECK(checked_window(motion.time_range(), "the motion's", std::nullopt, ulps_after(4, 2)).t1 == 4);
}

TEST_CASE("outside: the co-process answers a time 1 ulp past the end in both modes; 1e-9 past, clamp answers and error stops") {
    ScratchDir dir("outside");
    write_file(dir / "spec.yaml", kFourSeconds);
    const std::string eval = "eval '" + (dir / "spec.yaml").string() + "' --times - ";
    const std::string at_end = run_cli(eval, "4\n").out;
    REQUIRE(at_end.find("\n4,") != std::string::npos);
    const std::string one_ulp = number_text(ulps_after(4, 1)) + "\n";
    CHECK(number_text(ulps_after(4, 1)) == "4.000000000000001");
    for (const std::string mode : {"", "--outside error", "--outside clamp"}) {
        CAPTURE(mode);
        const CommandResult r = run_cli(eval + mode, one_ulp);
        CHECK(r.status == 0);
        CHECK(r.out == at_end);  // the row of t = 4, its t column 4
        CHECK(r.err.empty());
    }
    const std::string past = "1\n4.000000001\n";
    const CommandResult error = run_cli(eval, past);
    CHECK(error.status == 2);
    CHECK(error.err == "scriptmotion: error: <stdin>:2:1: t = 4.000000001 is outside the motion's time range [0, 4]\n");
    CHECK(error.out == run_cli(eval, "1\n").out);  // the answer before it stays written
    const CommandResult clamp = run_cli(eval + "--outside clamp", past);
    CHECK(clamp.status == 0);
    CHECK(clamp.out == run_cli(eval, "1\n4\n").out);
    CHECK(run_cli(eval + "--outside clamp", "-0.5\n").out == run_cli(eval, "0\n").out);
    // The issue's accumulated clock, in the default mode.
    std::string clock_lines;
    double clock = 0;
    for (int k = 0; k <= 40; ++k, clock += 0.1) clock_lines += number_text(clock) + "\n";
    const CommandResult clocked = run_cli(eval + "--columns t,px", clock_lines);
    CHECK(clocked.status == 0);
    const std::string end_row = run_cli(eval + "--columns t,px", "4\n").out.substr(std::string("t,px\n").size());
    REQUIRE(clocked.out.size() > end_row.size());
    CHECK(clocked.out.substr(clocked.out.size() - end_row.size()) == end_row);  // the last row is t = 4
}

TEST_CASE("outside: --at, --from and --to with clamp; the default refuses; step velocities at a clamped time") {
    const std::string spec = kFourSeconds;
    CHECK(run_cli("eval - --at -1,1,9 --outside clamp", spec).out == run_cli("eval - --at 0,1,4", spec).out);
    CHECK(run_cli("eval - --from -1 --to 5 --dt 0.5 --outside clamp", spec).out == run_cli("eval - --dt 0.5", spec).out);
    CHECK(run_cli("eval - --from 5 --to 6 --samples 2 --outside clamp", spec).out == run_cli("eval - --at 4,4", spec).out);
    CHECK(run_cli("eval - --at 9 --outside clamp --velocity step --step 0.1", spec).out ==
          run_cli("eval - --at 4 --velocity step --step 0.1", spec).out);
    CHECK(run_cli("eval - --at 4.000000000000001", spec).out == run_cli("eval - --at 4", spec).out);
    const std::pair<const char*, const char*> refused[] = {
        {"--at 9", "scriptmotion: error: --at = 9 is outside the motion's time range [0, 4]\n"},
        {"--at 4.000000000000005", "scriptmotion: error: --at = 4.000000000000005 is outside the motion's time range [0, 4]\n"},
        {"--dt 1 --to 5", "scriptmotion: error: --to = 5 is outside the motion's time range [0, 4]\n"},
        {"--dt 1 --from 6 --to 5 --outside clamp", "scriptmotion: error: --from 6 is after --to 5\n"},
        {"--dt 1 --outside wrap", "scriptmotion: error: --outside: 'wrap' is not one of error, clamp\n"},
    };
    for (const auto& [args, message] : refused) {
        CAPTURE(args);
        const CommandResult r = run_cli(std::string("eval - ") + args, spec);
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.err == message);
    }
}
