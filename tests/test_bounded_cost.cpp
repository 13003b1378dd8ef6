// Bounded cost (issue 14, group 7): info on many cycles works from the first one, eval
// --tolerance and glTF refuse at once what would take minutes or gigabytes. The tests assert
// behaviour, never wall-clock times; one that regressed to the old cost would hang or run
// out of memory instead.

#include "test_support.hpp"

#include "output/gltf/key_planner.hpp"

#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/rotation/rotation.hpp>
#include <scriptmotion/summary/summary.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

// Out and back along an open 3D path, at rest at both ends of each 2 s cycle, with the frame
// following the path: every quantity of info varies, and the cycles join smoothly.
std::string shuttle(const std::string& repeat) {
    return "scriptmotion: 1\n"
           "path: {through: [[0, 0, 0], [0.5, 0.1, 0.08], [1, 0.5, 0.12], [1.4, 0.4, 0.05], [2, 0, 0]]}\n"
           "timing:\n"
           "  through: [[0, 0], [0.6, 0.45], [1, 1], [1.4, 0.45], [2, 0]]\n"
           "  distance: fraction\n"
           "  start_speed: 0\n"
           "  end_speed: 0\n"
           "  repeat: " + repeat + "\n"
           "rotation: {follow_path: {}}\n";
}

// A closed loop run `laps` laps per cycle at a speed that varies within the cycle.
std::string loop(const std::string& laps, const std::string& repeat) {
    return "scriptmotion: 1\n"
           "path:\n"
           "  through: [[1, 0, 0], [0.3, 0.8, 0.1], [-0.9, 0.4, 0], [-0.6, -0.7, -0.1], [0.4, -0.9, 0]]\n"
           "  closed: true\n"
           "timing:\n"
           "  bspline: {points: [[0, 0], [0.4, 0.1], [0.6, " + laps + "], [1, " + laps + "]]}\n"
           "  distance: fraction\n"
           "  repeat: " + repeat + "\n";
}

void check_same(const Extreme& a, const Extreme& b) {
    CHECK(a.value == b.value);
    CHECK(a.time == b.time);
    CHECK(a.position.x == b.position.x);
    CHECK(a.position.y == b.position.y);
    CHECK(a.position.z == b.position.z);
}

void check_same_extremes(const MotionSummary& a, const MotionSummary& b) {
    check_same(a.min_speed, b.min_speed);
    check_same(a.max_speed, b.max_speed);
    check_same(a.max_acceleration, b.max_acceleration);
    check_same(a.max_angular_speed, b.max_angular_speed);
    check_same(a.max_angular_acceleration, b.max_angular_acceleration);
    check_same(a.max_curvature, b.max_curvature);
}

// Every extreme's time lies in [t0, t0 + D] (with rotation.through, the linear ones only).
void check_in_first_cycle(const MotionSummary& s, double duration, bool angular = true) {
    std::vector<const Extreme*> extremes{&s.min_speed, &s.max_speed, &s.max_acceleration, &s.max_curvature};
    if (angular) extremes.insert(extremes.end(), {&s.max_angular_speed, &s.max_angular_acceleration});
    for (const Extreme* e : extremes) {
        CHECK(e->time >= s.start_time);
        CHECK(e->time <= s.start_time + duration);
    }
}

// The quantities info reports but curvature, with the sign of their extreme (+1 maximum).
struct Quantity {
    const Extreme MotionSummary::*extreme;
    double (*f)(const State&);
    double sign;
};
const Quantity kQuantities[] = {
    {&MotionSummary::max_speed, [](const State& x) { return norm(x.velocity); }, +1},
    {&MotionSummary::min_speed, [](const State& x) { return norm(x.velocity); }, -1},
    {&MotionSummary::max_acceleration, [](const State& x) { return norm(x.acceleration); }, +1},
    {&MotionSummary::max_angular_speed, [](const State& x) { return norm(x.angular_velocity); }, +1},
    {&MotionSummary::max_angular_acceleration, [](const State& x) { return norm(x.angular_acceleration); }, +1},
};

// summarize's extremes against n + 1 evenly spaced samples of the whole motion, taken here in
// order (independently of summarize's grid, cycle choice and refinement): each extreme is at
// least as extreme as every sample (summarize refines between its own), and it is attained:
// the quantity at its time, or within 1e-9 of a cycle on either side where the extreme is a
// one-sided limit at a jump (a knot).
void check_against_dense(const Motion& motion, const MotionSummary& s, int n, double cycle) {
    double dense[std::size(kQuantities)];
    std::fill(std::begin(dense), std::end(dense), -INFINITY);
    SampleHint hint;
    for (int i = 0; i <= n; ++i) {
        const State x = motion.at(motion.start_time() + (motion.end_time() - motion.start_time()) * i / n, hint);
        for (std::size_t q = 0; q < std::size(kQuantities); ++q) dense[q] = std::max(dense[q], kQuantities[q].sign * kQuantities[q].f(x));
    }
    for (std::size_t q = 0; q < std::size(kQuantities); ++q) {
        const Quantity& quantity = kQuantities[q];
        const Extreme& e = s.*quantity.extreme;
        double attained = -INFINITY;
        for (const double t : {e.time - 1e-9 * cycle, e.time, e.time + 1e-9 * cycle}) {
            attained = std::max(attained, quantity.sign * quantity.f(motion.at(t)));
        }
        const double signed_value = quantity.sign * e.value, scale = std::max(std::abs(dense[q]), 1e-300);
        INFO("quantity ", q, ": summary ", e.value, " at t = ", e.time, ", dense ", quantity.sign * dense[q], ", attained ",
             quantity.sign * attained);
        CHECK(signed_value - dense[q] >= -1e-9 * scale);
        CHECK(signed_value - attained <= 1e-6 * scale);
    }
}

}  // namespace

TEST_CASE("info: 1e9 alike cycles give exactly the extremes of one cycle, at times in the first cycle") {
    SUBCASE("out and back on an open path") {
        const MotionSummary many = summarize(motion_from_yaml(shuttle("1000000000")));
        const MotionSummary one = summarize(motion_from_yaml(shuttle("1")));
        CHECK(many.repeat == 1000000000);
        CHECK(many.end_time == 2e9);
        check_same_extremes(many, one);
        check_in_first_cycle(many, 2);
        CHECK(many.max_angular_speed.value > 0);
    }
    SUBCASE("two whole laps of a closed loop per cycle") {
        const MotionSummary many = summarize(motion_from_yaml(loop("2", "1000000000")));
        const MotionSummary one = summarize(motion_from_yaml(loop("2", "1")));
        check_same_extremes(many, one);
        check_in_first_cycle(many, 1);
    }
}

TEST_CASE("info: the extremes of 1e9 cycles agree with those of 3 cycles sampled one by one") {
    // 3 cycles are sampled across the whole range (info's way for few cycles), 1e9 from the first.
    const MotionSummary many = summarize(motion_from_yaml(shuttle("1000000000")));
    const MotionSummary three = summarize(motion_from_yaml(shuttle("3")));
    CHECK(many.max_speed.value == doctest::Approx(three.max_speed.value).epsilon(1e-12));
    CHECK(many.min_speed.value == doctest::Approx(three.min_speed.value).epsilon(1e-12));
    CHECK(many.max_acceleration.value == doctest::Approx(three.max_acceleration.value).epsilon(1e-12));
    CHECK(many.max_angular_speed.value == doctest::Approx(three.max_angular_speed.value).epsilon(1e-12));
    CHECK(many.max_angular_acceleration.value == doctest::Approx(three.max_angular_acceleration.value).epsilon(1e-9));
    CHECK(many.max_curvature.value == doctest::Approx(three.max_curvature.value).epsilon(1e-12));
    // The time of 3 cycles' maximum speed is that of the first cycle, give or take whole cycles.
    const double cycles = (three.max_speed.time - many.max_speed.time) / 2;
    CHECK(std::abs(cycles - std::round(cycles)) < 1e-6);
}

TEST_CASE("info: many cycles summarised from the first agree with dense sampling of every cycle") {
    // 600 cycles of 3 timing pieces are past the 65536 samples info spends on every cycle.
    const Motion motion = motion_from_yaml(shuttle("600"));
    const MotionSummary s = summarize(motion);
    check_in_first_cycle(s, 2);
    check_against_dense(motion, s, 600 * 2000, 2);
}

TEST_CASE("info: cycles that are not alike are all sampled while that is bounded, else refused at timing.repeat") {
    SUBCASE("1.5 laps a cycle, 2000 cycles: every cycle sampled") {
        const Motion motion = motion_from_yaml(loop("1.5", "2000"));
        const MotionSummary s = summarize(motion);
        check_against_dense(motion, s, 2000 * 1000, 1);
        CHECK(s.max_curvature.value > 0);
    }
    SUBCASE("1.5 laps a cycle, 1e9 cycles: refused at once, located") {
        const auto dir = temp_dir("bounded-cost-laps");
        write_file(dir / "spec.yaml", loop("1.5", "1000000000"));
        const CommandResult r = run_cli("info '" + (dir / "spec.yaml").string() + "'");
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.err.find("spec.yaml:8:11: error: timing.repeat: info would have to sample each of the 1000000000 cycles") !=
              std::string::npos);
        CHECK(r.err.find("not a whole number of laps") != std::string::npos);
        CHECK(r.err.find("fewer cycles") != std::string::npos);
        CHECK_THROWS_AS(summarize(motion_from_yaml(loop("1.5", "1000000000"))), SummaryTooLarge);
        std::filesystem::remove_all(dir);
    }
}

TEST_CASE("info: rotation.through, which does not repeat, is sampled over the whole range of many cycles") {
    const std::string spec = shuttle("1000").substr(0, shuttle("1000").find("rotation:")) +
                             "rotation:\n  through:\n"
                             "    - {t: 0, axis: [0, 0, 1], angle_deg: 0}\n"
                             "    - {t: 700, axis: [0, 0, 1], angle_deg: 90}\n"
                             "    - {t: 1300, axis: [1, 0, 0], angle_deg: 90}\n"
                             "    - {t: 2000, axis: [0, 1, 0], angle_deg: 30}\n";
    const Motion motion = motion_from_yaml(spec);
    const MotionSummary s = summarize(motion);
    check_in_first_cycle(s, 2, false);
    check_against_dense(motion, s, 1000000, 2);
    CHECK(s.max_angular_speed.value > 0);
}

TEST_CASE("info: a start far from zero with a tiny duration completes (golden-section search stops at rounding)") {
    // The bracket of 1e-12 of 1e-6 is below the spacing of doubles near 1e6: info looped forever.
    const MotionSummary s = summarize(motion_from_yaml(R"(scriptmotion: 1
path: {bspline: {points: [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]}}
timing: {ease_in_out: {start: 1000000, duration: 0.000001}}
)"));
    // Max speed 1.5 L / D at the middle, to the resolution of t near 1e6 (1.2e-10, 1e-4 of D).
    // (1e-4: the duration in effect, fl(1e6 + 1e-6) - 1e6, is 7.6e-6 longer than 1e-6)
    CHECK(s.max_speed.value == doctest::Approx(1.5 * 3 / 1e-6).epsilon(1e-4));
    CHECK(s.max_speed.time == doctest::Approx(1e6 + 5e-7).epsilon(1e-15));
}

TEST_CASE("eval --tolerance on 1e9 cycles exits 2 at once naming --max-samples, and writes nothing") {
    const auto dir = temp_dir("bounded-cost-tolerance");
    write_file(dir / "spec.yaml", shuttle("1000000000"));
    const CommandResult r =
        run_cli("eval '" + (dir / "spec.yaml").string() + "' --tolerance 1e-3 -o '" + (dir / "out.glb").string() + "'");
    CHECK(r.status == 2);
    CHECK(r.err.find("breakpoints in the window") != std::string::npos);
    CHECK(r.err.find("--max-samples") != std::string::npos);
    CHECK(r.out.empty());
    CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 1);
    std::filesystem::remove_all(dir);
}

TEST_CASE("glTF breakpoints: the up-front estimate refuses exactly when there are too many") {
    const Motion motion = motion_from_yaml(shuttle("50"));
    const double t0 = motion.start_time() + 0.3, t1 = motion.end_time() - 0.3;
    const std::size_t exact = gltf::breakpoints(motion, t0, t1, 1000000).size();
    CHECK(exact > 50 * 3);
    CHECK(gltf::breakpoints(motion, t0, t1, exact).size() == exact);
    CHECK_THROWS_AS(gltf::breakpoints(motion, t0, t1, exact - 1), std::invalid_argument);
    // 1e9 cycles: refused from the estimate (computing them would take hours).
    const Motion many = motion_from_yaml(shuttle("1000000000"));
    CHECK_THROWS_WITH_AS(gltf::breakpoints(many, many.start_time(), many.end_time(), kMaxGltfKeys),
                         doctest::Contains("more than 2097152 breakpoints"), std::invalid_argument);
}

TEST_CASE("glTF output takes at most kMaxGltfKeys keys, refused before sampling") {
    CHECK_NOTHROW(check_gltf_key_count(kMaxGltfKeys));
    CHECK_THROWS_WITH_AS(check_gltf_key_count(kMaxGltfKeys + 1), doctest::Contains("at most 2097152 keys"),
                         std::invalid_argument);
    const auto dir = temp_dir("bounded-cost-gltf");
    write_file(dir / "spec.yaml", shuttle("1"));
    for (const char* format : {"glb", "gltf"}) {
        const CommandResult r = run_cli("eval '" + (dir / "spec.yaml").string() + "' --format " + format +
                                        " --samples 2097153 -o '" + (dir / "out").string() + "'");
        CHECK(r.status == 2);
        CHECK(r.err.find("glTF output keeps every key in memory") != std::string::npos);
        CHECK(!std::filesystem::exists(dir / "out"));
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("rotation.through: the key solver stops at its work limit, and says so") {
    // 50 keys 20 degrees apart about a turning axis: plain Newton solves them in a few iterations.
    std::vector<double> times;
    std::vector<Quat> keys;
    for (int k = 0; k < 50; ++k) {
        times.push_back(0.5 * k + 0.2 * std::sin(k));
        const Vec3 turning{std::sin(0.3 * k), std::cos(0.2 * k), 1};
        const Vec3 axis = turning / norm(turning);
        const double half = 20.0 * k * std::numbers::pi / 360;
        keys.push_back(Quat{std::cos(half), axis.x * std::sin(half), axis.y * std::sin(half), axis.z * std::sin(half)});
    }
    const RotationFit fit = fit_rotation_keys(times, keys, {}, {});
    CHECK(fit.converged);
    CHECK(!fit.work_limit);
    CHECK(fit.iterations >= 2);
    // The same with room for one iteration on its 49 equations only: stopped, not converged.
    const RotationFit stopped = fit_rotation_keys(times, keys, {}, {}, 49);
    CHECK(!stopped.converged);
    CHECK(stopped.work_limit);
    CHECK(stopped.iterations == 1);
}
