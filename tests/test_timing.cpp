// The time reparameterisation S(t): inversion of t(v) and the derivatives S', S'', S'''.

#include "test_support.hpp"

#include <scriptmotion/timing/timing.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <random>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

// t(x), s(x) and derivatives of a timing piece in long double.
struct LongJet {
    long double t, s, t1, s1, t2, s2;
};
LongJet long_jet(const PolynomialPiece<2>& piece, long double x) {
    LongJet j{0, 0, 0, 0, 0, 0};
    for (int k = piece.degree; k >= 0; --k) {
        const long double ct = piece.coefficients[k][0], cs = piece.coefficients[k][1];
        j.t2 = j.t2 * x + (k >= 2 ? k * (k - 1) * ct : 0);
        j.s2 = j.s2 * x + (k >= 2 ? k * (k - 1) * cs : 0);
        j.t1 = j.t1 * x + (k >= 1 ? k * ct : 0);
        j.s1 = j.s1 * x + (k >= 1 ? k * cs : 0);
        j.t = j.t * x + ct;
        j.s = j.s * x + cs;
    }
    return j;
}

// A velocity spline whose control points' t spacing varies 1000-fold: fast then slow then fast.
const char* const kVariedTiming = R"(scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]
timing:
  bspline:
    points: [[0, 0], [0.001, 0.1], [0.002, 0.2], [1.002, 0.3], [2.002, 0.4], [2.003, 0.5], [2.004, 0.6], [2.005, 1]]
  distance: fraction
)";

}  // namespace

TEST_CASE("timing: t(v(t)) = t to 1e-14 of the duration with a 1000-fold speed variation") {
    const Motion motion = motion_from_yaml(kVariedTiming);
    const Timing& timing = motion.timing();
    const double duration = timing.end() - timing.begin();
    double worst_time = 0, worst_speed = 0, min_speed = 1e300, max_speed = 0;
    for (bool shuffled : {false, true}) {
        std::vector<double> times;
        for (int i = 0; i <= 20000; ++i) times.push_back(timing.begin() + duration * i / 20000);
        if (shuffled) std::shuffle(times.begin(), times.end(), std::mt19937_64(3));
        TimingHint hint;
        for (double t : times) {
            const TimingJet jet = timing.at(t, hint);
            const LongJet ref = long_jet(timing.curve().pieces[hint.piece], hint.x);
            worst_time = std::max(worst_time, static_cast<double>(std::fabs(ref.t - t)) / duration);
            const long double speed = ref.s1 / ref.t1;  // S' = s'/t' (article 1.4.37)
            worst_speed = std::max(worst_speed, static_cast<double>(std::fabs(speed - jet.speed) / std::fabs(speed) ));
            min_speed = std::min(min_speed, jet.speed);
            max_speed = std::max(max_speed, jet.speed);
        }
    }
    MESSAGE("1000-fold timing: max |t(v(t)) - t| / duration " << worst_time << ", speed relative error "
                                                             << worst_speed << ", speed range " << min_speed << " .. "
                                                             << max_speed);
    CHECK(max_speed / min_speed > 1000);
    CHECK(worst_time <= 1e-14);
    CHECK(worst_speed <= 1e-12);
}

TEST_CASE("timing: S'' and S''' agree with finite differences of S' and S''") {
    const Motion motion = motion_from_yaml(kVariedTiming);
    const Timing& timing = motion.timing();
    // Inside the slow middle stretch, where the polynomial pieces are smooth.
    for (double t : {0.3, 0.9, 1.5}) {
        double previous_error[2] = {0, 0};
        for (double h : {1e-3, 5e-4, 2.5e-4}) {
            TimingHint hint;
            const TimingJet centre = timing.at(t, hint);
            const TimingJet plus = timing.at(t + h, hint), minus = timing.at(t - h, hint);
            const double errors[2] = {std::abs((plus.speed - minus.speed) / (2 * h) - centre.acceleration),
                                      std::abs((plus.acceleration - minus.acceleration) / (2 * h) - centre.jerk)};
            for (int k = 0; k < 2; ++k) {
                // A central difference errs by O(h^2): halving h quarters the error.
                if (previous_error[k] > 1e-9) CHECK(errors[k] < previous_error[k] / 3);
                previous_error[k] = errors[k];
            }
        }
    }
}

TEST_CASE("timing: constant speed and ease in-out follow their closed forms") {
    const Motion motion = motion_from_yaml(R"(scriptmotion: 1
path: {bspline: {points: [[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0]]}}
timing: {ease_in_out: {start: 2, duration: 4}}
)");
    const double length = motion.path_length();
    TimingHint hint;
    for (int i = 0; i <= 40; ++i) {
        const double t = 2 + 4.0 * i / 40, x = (t - 2) / 4;
        const TimingJet jet = motion.timing().at(t, hint);
        CHECK(jet.distance == doctest::Approx(length * (3 * x * x - 2 * x * x * x)).epsilon(1e-14));
        CHECK(std::abs(jet.speed - length * (6 * x - 6 * x * x) / 4) <= 1e-14 * length);
        CHECK(std::abs(jet.acceleration - length * (6 - 12 * x) / 16) <= 1e-14 * length);
        CHECK(std::abs(jet.jerk - length * -12 / 64) <= 1e-13 * length);
    }
    CHECK(motion.timing().at(2, hint).speed == 0);
    CHECK(motion.timing().at(6, hint).speed == 0);
    CHECK(motion.timing().at(6, hint).distance == length);
}

TEST_CASE("timing: with start >> duration the speed is the derivative of the distance the tool gives") {
    // start 3600, duration 0.01: start + duration rounds to 3600.0100000000002, so the cycle
    // really lasts 0.010000000000218 (2.2e-11 more). Before, the speed used 0.01 and the
    // distance the rounded end. The derivative of the tool's own s(t) is taken by the
    // 5-point central difference, exact for polynomials of degree 4 (s is linear or cubic in
    // t here, so only the rounding of s is left: about 1e-15 of the speed with h = D / 10).
    // The times are dyadic, so that t +- h and t +- 2h are exact doubles.
    for (const char* form : {"constant_speed", "ease_in_out"}) {
        const Motion motion = motion_from_yaml(std::string(R"(scriptmotion: 1
path: {bspline: {points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]}}
timing: {)") + form + ": {start: 3600, duration: 0.01}}\n");
        const double length = motion.path_length(), effective = motion.end_time() - motion.start_time();
        REQUIRE(effective != 0.01);  // the case in point
        // scriptmotion-spec(5) TIMING: end = fl(start + duration), D = end - start, and the
        // constant speed is L / D (not L / duration: they differ by 2.2e-11 of L / D here).
        CHECK(motion.end_time() == 3600.0 + 0.01);
        if (std::string(form) == "constant_speed") {
            TimingHint at_middle;
            const double speed = motion.timing().at(3600.005, at_middle).speed;
            CHECK(std::abs(speed - length / effective) <= 1e-15 * length / effective);
            CHECK(std::abs(speed - length / 0.01) > 1e-11 * length / effective);
        }
        const double h = 0x1p-10;    // about D / 10
        double worst = 0;
        TimingHint hint;
        for (int i = 3; i <= 7; ++i) {
            const double t = 3600 + i * 0x1p-10;  // 3600.0029 .. 3600.0068: inside the cycle
            auto s = [&](double at) { return motion.timing().at(at, hint).distance; };
            const double derivative = (s(t - 2 * h) - 8 * s(t - h) + 8 * s(t + h) - s(t + 2 * h)) / (12 * h);
            const double speed = motion.timing().at(t, hint).speed;
            worst = std::max(worst, std::abs(speed - derivative) / (length / effective));
            // The motion's velocity is T times the same speed.
            CHECK(std::abs(motion.at(t).speed() - std::abs(speed)) <= 1e-15 * length / effective);
        }
        MESSAGE(std::string(form) << ", start 3600, duration 0.01: |S' - ds/dt| <= " << worst << " of L / D");
        CHECK(worst <= 1e-13);
    }
}

TEST_CASE("timing: after many laps t = k D is exactly the seam, and the lap index follows the exact remainder") {
    // A closed loop at constant speed, 2 time units a lap, 10^5 laps. Before, the lap time
    // t - k D and the distance k L were each rounded at ulp(t) and ulp(k L): at t = 1e5 the
    // body was 2e-12 L off the seam point.
    const Motion motion = motion_from_yaml(R"(scriptmotion: 1
path:
  through: [[0.940, 0, 0.342], [0.559, 0, -0.073], [-0.381, 0, -0.415], [-0.940, 0, -0.342], [-0.559, 0, 0.073], [0.381, 0, 0.415]]
  closed: true
timing: {constant_speed: {start: 0, duration: 2}, repeat: 100000}
)");
    const State seam = motion.at(0);
    REQUIRE(seam.position == Vec3{0.94, 0, 0.342});
    for (const double k : {1.0, 3.0, 1000.0, 12345.0, 50000.0, 99999.0, 100000.0}) {
        const State s = motion.at(2 * k);
        INFO("lap " << k);
        CHECK(s.position == seam.position);  // bit for bit
        // (at the motion's end, t = 1e5, the end of the loop: the same point)
        CHECK((s.path_parameter == 0 || s.path_parameter == motion.arc_length().path().end()));
        CHECK(s.velocity.x == doctest::Approx(seam.velocity.x).epsilon(1e-15));
        CHECK(s.distance == 2 * k / 2 * motion.path_length());  // s itself is k L, rounded once
    }
    // Elsewhere the error is that of t itself: half an ulp of t, at the speed L / 2.
    const double length = motion.path_length();
    for (const double t : {1e5 - 0.5, 12345.25, 99999.75}) {
        const State far = motion.at(t), near = motion.at(std::fmod(t, 2.0));
        const double ulp = std::nextafter(t, INFINITY) - t;
        INFO("t = " << t);
        CHECK(norm(far.position - near.position) <= ulp * length / 2);
    }
    // The lap index is corrected by the remainder when the rounded quotient gives the next
    // lap: just below a seam the body is at the end of the lap, not at its start.
    const double below = std::nextafter(2 * 50000.0, 0.0);
    const State before_seam = motion.at(below);
    CHECK(before_seam.path_parameter > 0);
    CHECK(norm(before_seam.position - seam.position) <= 4 * (2 * 50000.0 - below) * length / 2);
}

TEST_CASE("timing: on an open path the cycles of a repeat add nothing to s, however many there are") {
    // The cycle misses its start by 5e-10 of the length, which the repeat rule (1e-9 L) accepts;
    // before, each cycle added that miss, and after 1e9 cycles s was 3.7 on a path of length 5.8.
    const Motion motion = motion_from_yaml(R"(scriptmotion: 1
path: {bspline: {points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]}}
timing:
  through: [[0, 0], [1, 1], [2, 5e-10]]
  distance: fraction
  repeat: 1000000000
)");
    CHECK(motion.timing().cycle_advance() == 0);
    for (const double k : {1.0, 1000.0, 999999999.0}) {
        INFO("cycle " << k);
        const State first = motion.at(0.5), later = motion.at(2 * k + 0.5);
        CHECK(later.distance == doctest::Approx(first.distance).epsilon(1e-6));
        CHECK(norm(later.position - first.position) <= 1e-6 * motion.path_length());
        const State turn = motion.at(2 * k + 1);
        CHECK(norm(turn.position - Vec3{4, 1, 2}) <= 1e-12);
    }
}
