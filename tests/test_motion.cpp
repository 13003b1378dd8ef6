// The linear motion state: closed forms (straight line, near-circular arc) and finite
// differences of the position against the analytic velocity and acceleration.

#include "test_support.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <random>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

double max_abs(const Vec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }

// A quarter circle of radius 2 as a cubic Bezier (k = 4/3 (sqrt 2 - 1)): its distance from the
// centre is within 2.7e-4 of the radius, its curvature within 2.2% of 1/r.
const char* const kArc = R"(scriptmotion: 1
path:
  bspline:
    points: [[2, 0, 0], [2, 1.1045694996615869, 0], [1.1045694996615869, 2, 0], [0, 2, 0]]
timing: {constant_speed: {duration: 2}}
)";

}  // namespace

TEST_CASE("motion: a straight line with ease in-out has v = T s' and a = T s''") {
    const Motion motion = motion_from_yaml(R"(scriptmotion: 1
path: {bspline: {points: [[1, 1, 1], [1.5, 2, 3], [2.5, 4, 7], [3, 5, 9]]}}
timing: {ease_in_out: {duration: 3}}
)");
    const Vec3 d{2, 4, 8};
    const double L = norm(d);
    CHECK(motion.path_length() == doctest::Approx(L).epsilon(1e-15));
    const Vec3 T = d * (1 / L);
    double worst = 0;
    for (int i = 0; i <= 60; ++i) {
        const double t = 3.0 * i / 60, x = t / 3;
        const State state = motion.at(t);
        const double s = L * (3 * x * x - 2 * x * x * x), ds = L * (6 * x - 6 * x * x) / 3, dds = L * (6 - 12 * x) / 9;
        worst = std::max({worst, max_abs(state.position - (Vec3{1, 1, 1} + T * s)) / L,
                          max_abs(state.velocity - T * ds) / (L / 3), max_abs(state.acceleration - T * dds) / (L / 9)});
        CHECK(state.speed() == doctest::Approx(std::abs(ds)).epsilon(1e-12));
    }
    MESSAGE("straight line, ease in-out: max relative error of p, v, a against the closed form " << worst);
    CHECK(worst <= 1e-13);
}

TEST_CASE("motion: on a near-circular arc |a| = v^2 kappa exactly and v^2 / r nearly") {
    const Motion motion = motion_from_yaml(kArc);
    const double speed = motion.path_length() / 2;
    double worst_kappa = 0, worst_radius = 0;
    for (int i = 0; i <= 50; ++i) {
        const State state = motion.at(2.0 * i / 50);
        // Curvature of the cubic at the body's parameter, from C' and C'' in long double.
        const auto& piece = motion.arc_length().path().pieces[0];
        const auto jet = piece.jet((state.path_parameter - piece.begin) / (piece.end - piece.begin));
        const Vec3 d1{jet.d1[0], jet.d1[1], jet.d1[2]}, d2{jet.d2[0], jet.d2[1], jet.d2[2]};
        const double kappa = norm(cross(d1, d2)) / std::pow(norm(d1), 3);
        worst_kappa = std::max(worst_kappa, std::abs(norm(state.acceleration) - speed * speed * kappa) / (speed * speed * kappa));
        worst_radius = std::max(worst_radius, std::abs(norm(state.acceleration) - speed * speed / 2) / (speed * speed / 2));
        CHECK(std::abs(state.speed() - speed) <= 1e-13 * speed);
        CHECK(std::abs(dot(state.velocity, state.acceleration)) <= 1e-12 * speed * norm(state.acceleration));
    }
    MESSAGE("quarter arc: |a| vs v^2 kappa " << worst_kappa << ", vs v^2/r " << worst_radius);
    CHECK(worst_kappa <= 1e-10);
    CHECK(worst_radius <= 0.025);  // the Bezier is within 2.7e-4 of the radius, its curvature within 2.2%
}

TEST_CASE("motion: finite differences of p and v converge to v and a at rate h^2") {
    const Motion motion = motion_from_yaml(R"(scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [2, 3, 0], [4, 4, 1], [6, 1, 2], [8, 0, 1], [9, 3, 0], [11, 5, 1], [13, 4, 2]]
    knots: [0, 0, 0, 0, 1, 2.5, 3, 4.5, 6, 6, 6, 6]
timing:
  bspline:
    points: [[0, 0], [1, 0], [2, 0.2], [3, 0.5], [4, 0.9], [5, 1]]
  distance: fraction
)");
    for (double t : {0.7, 1.9, 2.6, 3.3, 4.4}) {
        double previous[2] = {0, 0};
        double ratio[2] = {0, 0};
        for (double h : {2e-3, 1e-3}) {
            const State c = motion.at(t), p = motion.at(t + h), m = motion.at(t - h);
            const double errors[2] = {max_abs((p.position - m.position) * (1 / (2 * h)) - c.velocity),
                                      max_abs((p.velocity - m.velocity) * (1 / (2 * h)) - c.acceleration)};
            for (int k = 0; k < 2; ++k) {
                if (previous[k] > 0) ratio[k] = previous[k] / errors[k];
                previous[k] = errors[k];
            }
        }
        INFO("t = " << t << ": error ratios when h halves: v " << ratio[0] << ", a " << ratio[1]);
        // O(h^2): halving h divides the error by 4 (3.5 to 4.5 allows for the h^4 term).
        CHECK(ratio[0] == doctest::Approx(4).epsilon(0.15));
        CHECK(ratio[1] == doctest::Approx(4).epsilon(0.15));
        CHECK(previous[0] < 1e-4);
        CHECK(previous[1] < 1e-3);
    }
}

TEST_CASE("motion: times outside the range are clamped, and the ends are the path's end points") {
    const Motion motion = motion_from_yaml(kArc);
    CHECK(motion.start_time() == 0);
    CHECK(motion.end_time() == 2);
    CHECK(motion.at(-1).position == motion.at(0).position);
    CHECK(motion.at(3).position == motion.at(2).position);
    CHECK(motion.at(0).position == Vec3{2, 0, 0});
    CHECK(motion.at(2).position == Vec3{0, 2, 0});
    CHECK(motion.at(0).orientation == Quat{1, 0, 0, 0});
}

TEST_CASE("motion: an answer does not depend on what was asked before (warm start or not)") {
    const Motion motion = motion_from_yaml(R"(scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [2, 3, 0], [4, 4, 1], [6, 1, 2], [8, 0, 1], [9, 3, 0], [11, 5, 1], [13, 4, 2]]
timing:
  bspline:
    points: [[0, 0], [1, 0], [2, 0.2], [3, 0.5], [4, 0.9], [5, 1]]
  distance: fraction
)");
    SampleHint hint;
    std::mt19937_64 rng(5);
    for (int i = 0; i <= 400; ++i) {
        const double t = 5.0 * i / 400;
        motion.at(5.0 * static_cast<double>(rng() % 1000) / 1000, hint);  // visit somewhere else first
        const State warm = motion.at(t, hint), cold = motion.at(t);
        CHECK(warm.position == cold.position);  // bit for bit
        CHECK(warm.velocity == cold.velocity);
        CHECK(warm.acceleration == cold.acceleration);
    }
}

TEST_CASE("motion: breakpoints are the timing's knots of each cycle, the path joins and the rotation's knots") {
    const std::string dir = std::string(SCRIPTMOTION_SOURCE_DIR) + "/specs/examples/";
    for (const char* name : {"05_keyed_animation", "06_feeder_tray_loop", "08_closed_bspline_laps",
                             "09_out_and_back_repeat", "11_rotation_through_keys", "12_velocity_spline"}) {
        const std::string example = name;
        CAPTURE(example);
        const Motion motion = build_motion(load_spec(dir + name + ".yaml"));
        const double t0 = motion.start_time(), t1 = motion.end_time();
        const std::vector<double> all = motion.breakpoints(t0, t1);
        REQUIRE(!all.empty());
        CHECK(std::is_sorted(all.begin(), all.end()));
        CHECK(std::adjacent_find(all.begin(), all.end()) == all.end());  // each once
        CHECK(all.front() > t0);
        CHECK(all.back() < t1);
        const auto has = [&](double t) { return std::binary_search(all.begin(), all.end(), t); };
        // The timing's piece starts, each cycle.
        const Timing& timing = motion.timing();
        for (int k = 0; k < timing.repeat(); ++k) {
            for (const auto& piece : timing.curve().pieces) {
                const double t = piece.jet(0).value[0] + k * timing.cycle_duration();
                if (t > t0 && t < t1) CHECK(has(t));
            }
        }
        // The rotation spline's knots.
        if (const QuaternionSpline* spline = motion.rotation().get<QuaternionSpline>()) {
            for (double knot : spline->knots()) {
                if (knot > t0 && knot < t1) CHECK(has(knot));
            }
        }
        // The bounded form gives the same list, or nothing past its bound (its up-front estimate
        // from one inner cycle may refuse a little early when cycles share a time).
        const auto bounded = motion.breakpoints(t0, t1, 2 * all.size());
        REQUIRE(bounded.has_value());
        CHECK(*bounded == all);
        CHECK_FALSE(motion.breakpoints(t0, t1, all.size() - 1).has_value());
        // A window inside gives the part of the list inside it (a crossing is bisected on the part
        // of its piece inside the window, so it may move: in its last bits, or to about sqrt(eps)
        // where s turns at a join, as 09's does).
        const double a = t0 + (t1 - t0) / 3, b = t0 + 2 * (t1 - t0) / 3;
        std::vector<double> inside;
        for (double t : all) {
            if (t > a && t < b) inside.push_back(t);
        }
        const std::vector<double> window = motion.breakpoints(a, b);
        REQUIRE(window.size() == inside.size());
        for (std::size_t i = 0; i < window.size(); ++i) CHECK(std::abs(window[i] - inside[i]) <= 1e-7 * (t1 - t0));
    }
}
