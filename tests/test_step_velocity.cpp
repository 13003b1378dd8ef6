// Step velocities (scriptmotion(1) STEP VELOCITIES; issue 18 item 1): the mean velocity and the
// constant angular velocity of each step [t, t + h], against closed forms (a straight line at
// constant speed, a constant-rate rotation, a circle's chord) and a long-double reference, the
// end-of-range rule, their bits, and eval's --velocity step and --step.

#include "test_support.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/rotation/quaternion.hpp>
#include <scriptmotion/sampling/sampling.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
// The bound scriptmotion(1) states, per component: |error| <= 8 eps P / h + 2 eps |v|, P the
// larger of the path length and the largest coordinate magnitude of r(a) and r(b), the scale of
// the positions' own error (at most 4 eps P each); and for omega the same with P = 1, q being a
// unit quaternion.
constexpr double kPositionUlps = 8, kQuotientUlps = 2;

double position_scale(const Motion& motion, const Vec3& a, const Vec3& b) {
    return std::max({motion.path_length(), std::abs(a.x), std::abs(a.y), std::abs(a.z), std::abs(b.x), std::abs(b.y),
                     std::abs(b.z)});
}

double largest_difference(const Vec3& a, const Vec3& b) {
    return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

bool same_bits(const State& a, const State& b) { return std::memcmp(&a, &b, sizeof(State)) == 0; }

// A straight line far from the origin (so that r(t + h) - r(t) cancels most of r's digits),
// run at constant speed: r(t) = p0 + (p1 - p0) t / 2, v = (p1 - p0) / 2 = (2, -1.5, 6) exactly.
constexpr const char* kLineSpec = R"(scriptmotion: 1
path: {through: [[1000, 2000, 3000], [1004, 1997, 3012]]}
timing: {constant_speed: {start: 0, duration: 2}}
)";

// A constant-rate rotation: keys every quarter turn about z, a second apart. For keys on one
// axis the KKS curve is the cubic through the angles, clamped at both ends to the rate: linear,
// omega = (0, 0, pi/2).
constexpr const char* kTurningSpec = R"(scriptmotion: 1
path: {through: [[0, 0, 0], [1, 0, 0]]}
timing: {constant_speed: {start: 0, duration: 4}}
rotation:
  through:
    - {t: 0, q: [1, 0, 0, 0]}
    - {t: 1, axis: [0, 0, 1], angle_deg: 90}
    - {t: 2, axis: [0, 0, 1], angle_deg: 180}
    - {t: 3, axis: [0, 0, 1], angle_deg: 270}
    - {t: 4, axis: [0, 0, 1], angle_deg: 360}
  start_angular_velocity: [0, 0, 1.5707963267948966]
  end_angular_velocity: [0, 0, 1.5707963267948966]
)";

// A circle of radius 2 about (3, -1, 0.5), 96 points on it joined by the closed C2 cubic, one
// lap in 4 time units at constant speed.
std::string circle_spec(double radius) {
    std::string points;
    const double pi = std::acos(-1.0);
    for (int k = 0; k < 96; ++k) {
        const double angle = 2 * pi * k / 96;
        points += std::string(k == 0 ? "" : ", ") + "[" + number_text(3 + radius * std::cos(angle)) + ", " +
                  number_text(-1 + radius * std::sin(angle)) + ", 0.5]";
    }
    return "scriptmotion: 1\npath: {through: [" + points + "], closed: true}\n"
           "timing: {constant_speed: {start: 0, duration: 4}}\n";
}

// r(t) of a constant-speed motion in long double, by its own arc length (Gauss-Legendre) and
// its inverse by bisection: the positions' reference, 11 bits finer than a double.
struct ReferencePositions {
    const Motion& motion;
    ReferenceArcLength length{motion.arc_length().path()};

    std::array<long double, 3> at(long double t) const {
        const auto& pieces = motion.arc_length().path().pieces;
        const long double s = length.total() * (t - motion.start_time()) / (motion.end_time() - motion.start_time());
        std::size_t piece = 0;
        while (piece + 1 < pieces.size() && length(piece + 1, 0) <= s) ++piece;
        long double lo = 0, hi = 1;
        for (int i = 0; i < 70; ++i) {
            const long double mid = (lo + hi) / 2;
            (length(piece, mid) < s ? lo : hi) = mid;
        }
        const long double x = (lo + hi) / 2;
        std::array<long double, 3> r{};
        const auto& p = pieces[piece];
        for (int k = p.degree; k >= 0; --k)
            for (int i = 0; i < 3; ++i) r[i] = r[i] * x + static_cast<long double>(p.coefficients[k][i]);
        return r;
    }
};

}  // namespace

TEST_CASE("step velocity: a straight line at constant speed gives its velocity, within the stated bound") {
    const Motion motion = motion_from_yaml(kLineSpec);
    const Vec3 velocity{2, -1.5, 6};
    double worst = 0, worst_relative = 0;
    for (const double h : {1.0, 0.1, 1e-3, 1e-6, 1e-9}) {
        for (int k = 0; k <= 40; ++k) {
            const double t = 0.05 * k;
            const State state = motion.step_state(t, h);
            const Motion::Step step = motion.step(t, h);
            const State a = motion.at(step.begin), b = motion.at(step.end);
            const double span = step.end - step.begin;
            const double bound = kPositionUlps * kEpsilon * position_scale(motion, a.position, b.position) / span +
                                 kQuotientUlps * kEpsilon * norm(velocity);
            const double error = largest_difference(state.velocity, velocity);
            CHECK(error <= bound);
            worst = std::max(worst, error / bound);
            worst_relative = std::max(worst_relative, error / norm(velocity));
            CHECK(state.angular_velocity == Vec3{});  // rotation fixed: exactly no turn
        }
    }
    MESSAGE("line: largest error " << worst << " of the bound; " << worst_relative << " of |v| (h down to 1e-9)");
}

TEST_CASE("step velocity: a circle's chord velocity, |v| = 2R sin(w h/2)/h, and the bound against a long-double reference") {
    const double radius = 2;
    const Motion motion = motion_from_yaml(circle_spec(radius));
    const ReferencePositions reference{motion};
    const double pi = std::acos(-1.0);
    const double rate = 2 * pi / 4;  // w: a lap in 4 time units (the 96 points' cubic is a circle to 1e-7)
    double worst = 0;
    for (const double h : {0.5, 0.05, 1e-4, 1e-8}) {
        for (int k = 0; k < 16; ++k) {
            const double t = 0.2 * k + 0.013;
            const State state = motion.step_state(t, h);
            // The closed form: the chord of a circle at constant w, shorter than the exact speed R w.
            const double chord = 2 * radius * std::sin(rate * h / 2) / h;
            CHECK(std::abs(state.speed() - chord) <= 2e-6 * chord);
            if (h == 0.5) CHECK(radius * rate - state.speed() > 0.01 * chord);  // the chord, not |v(t)|
            // The bound against the reference positions.
            const auto ra = reference.at(t), rb = reference.at(t + h);
            const State a = motion.at(t), b = motion.at(t + h);
            const double bound = kPositionUlps * kEpsilon * position_scale(motion, a.position, b.position) / h +
                                 kQuotientUlps * kEpsilon * state.speed();
            const double v[3] = {state.velocity.x, state.velocity.y, state.velocity.z};
            for (int i = 0; i < 3; ++i) {
                const long double exact = (rb[i] - ra[i]) / static_cast<long double>(h);
                const double error = static_cast<double>(std::abs(static_cast<long double>(v[i]) - exact));
                CHECK(error <= bound);
                worst = std::max(worst, error / bound);
            }
        }
    }
    MESSAGE("circle: largest error " << worst << " of the bound (h down to 1e-8)");
    double worst_position = 0;
    for (int k = 0; k < 200; ++k) {
        const double t = 0.02 * k + 0.0013;
        const auto r = reference.at(t);
        const State a = motion.at(t);
        const double p[3] = {a.position.x, a.position.y, a.position.z};
        for (int i = 0; i < 3; ++i) worst_position = std::max(worst_position, double(std::abs(p[i] - r[i])) / (kEpsilon * position_scale(motion, a.position, a.position)));
    }
    MESSAGE("circle positions: " << worst_position << " eps P");
    CHECK(worst_position <= kPositionUlps / 2);  // the positions' own error, which the bound assumes
}

TEST_CASE("step velocity: the angular step on a constant-rate rotation is the rate; the shorter way round past a half turn") {
    const Motion motion = motion_from_yaml(kTurningSpec);
    const double rate = std::acos(-1.0) / 2;
    CHECK(std::abs(motion.at(1.3).angular_velocity.z - rate) <= 8 * kEpsilon * rate);  // the closed form holds
    double worst = 0;
    for (const double h : {1.0, 0.01, 1e-5, 1e-9}) {
        for (int k = 0; k < 20; ++k) {
            const double t = 0.17 * k;
            const State state = motion.step_state(t, h);
            const Motion::Step step = motion.step(t, h);
            const double bound = kPositionUlps * kEpsilon / (step.end - step.begin) + kQuotientUlps * kEpsilon * rate;
            const double error = largest_difference(state.angular_velocity, {0, 0, rate});
            CHECK(error <= bound);
            worst = std::max(worst, error / bound);
        }
    }
    MESSAGE("rotation: largest error " << worst << " of the bound");
    // A step of 2.5 s turns by 225 degrees: the constant omega is the shorter turn, -135 degrees.
    const State half = motion.step_state(0.5, 2.5);
    CHECK(std::abs(half.angular_velocity.z - (-0.75 * std::acos(-1.0) / 2.5)) <= 1e-14);
    CHECK(std::abs(half.angular_velocity.x) + std::abs(half.angular_velocity.y) <= 1e-14);
}

TEST_CASE("step velocity: the step is [t, t + h], shortened at the range's end; at the end the step before it") {
    const Motion motion = motion_from_yaml(kConstantSpeedSpec);  // t in [0, 2]
    CHECK(motion.step(0.5, 0.25).begin == 0.5);
    CHECK(motion.step(0.5, 0.25).end == 0.75);
    CHECK(motion.step(1.9, 0.25).begin == 1.9);
    CHECK(motion.step(1.9, 0.25).end == 2);  // shortened
    CHECK(motion.step(2, 0.25).begin == 1.75);  // the very end: the step before it
    CHECK(motion.step(2, 0.25).end == 2);
    CHECK(motion.step(2, 5).begin == 0);  // longer than the range: the whole range
    CHECK(motion.step(3, 0.25).begin == 1.75);  // clamped as at() clamps
    CHECK(motion.step(-1, 0.25).end == 0.25);
    for (const double t : {0.5, 1.9, 2.0}) {
        const Motion::Step step = motion.step(t, 0.25);
        const State a = motion.at(step.begin), b = motion.at(step.end), row = motion.step_state(t, 0.25);
        const Vec3 chord = (b.position - a.position) / (step.end - step.begin);
        CHECK(row.velocity == chord);
        // Everything but the velocities is at(t)'s, bit for bit.
        State exact = motion.at(t);
        exact.velocity = row.velocity;
        exact.angular_velocity = row.angular_velocity;
        CHECK(same_bits(exact, row));
    }
}

TEST_CASE("step velocity: the batch call and the sampler give step_state's bits") {
    for (const std::string& yaml : {std::string(kTurningSpec), std::string(kConstantSpeedSpec), circle_spec(2)}) {
        const Motion motion = motion_from_yaml(yaml);
        std::vector<double> times;
        for (int k = 0; k <= 300; ++k) times.push_back(motion.start_time() + (motion.end_time() - motion.start_time()) * k / 300);
        times.push_back(motion.end_time() + 1);  // clamped
        std::vector<State> batch(times.size());
        motion.sample_steps(times, 0.01, batch);
        Sampler sampler(motion, 0.01);
        for (std::size_t k = 0; k < times.size(); ++k) {
            const State one = motion.step_state(times[k], 0.01);
            CHECK(same_bits(batch[k], one));
            State next = sampler.next(times[k]);
            if (dot(next.orientation, one.orientation) < 0) next.orientation = -next.orientation;  // the sampler's sign
            CHECK(same_bits(next, one));
        }
    }
}

TEST_CASE("step velocity: the step must be finite and at least the spacing of doubles at the range's ends") {
    const Motion motion = motion_from_yaml(kConstantSpeedSpec);
    CHECK(motion.time_spacing() == std::nextafter(2.0, 3.0) - 2);
    CHECK_NOTHROW(motion.check_step(motion.time_spacing()));
    CHECK_THROWS_AS(motion.check_step(motion.time_spacing() / 2), ArgumentError);
    CHECK_THROWS_AS(motion.step_state(1, std::numeric_limits<double>::infinity()), ArgumentError);
    CHECK_THROWS_AS(Sampler(motion, 0.0), ArgumentError);
    std::vector<State> out(1);
    CHECK_THROWS_AS(motion.sample_steps(std::vector<double>{1}, -1, out), ArgumentError);
    // The smallest step still moves every time of the range: the velocity stays finite.
    const State tiny = motion.step_state(2, motion.time_spacing());
    CHECK(std::isfinite(tiny.velocity.x));
    CHECK(std::isfinite(tiny.speed()));
}

TEST_CASE("eval --velocity step: H from --dt, --rate or --step; only the velocity columns and speed change") {
    const CommandResult exact = run_cli("eval - --dt 0.25 --columns t,px,py,pz,ax,ay,az,qw,qx,qy,qz,alphax,alphay,alphaz,s,u",
                                        kTurningSpec);
    const CommandResult step = run_cli(
        "eval - --dt 0.25 --velocity step --columns t,px,py,pz,ax,ay,az,qw,qx,qy,qz,alphax,alphay,alphaz,s,u", kTurningSpec);
    REQUIRE(exact.status == 0);
    CHECK(step.status == 0);
    CHECK(step.out == exact.out);  // the exact columns, byte for byte
    const Motion motion = motion_from_yaml(kTurningSpec);
    const auto rows = csv_numbers(run_cli("eval - --dt 0.25 --velocity step --columns t,vx,vy,vz,wx,wy,wz,speed", kTurningSpec).out);
    REQUIRE(rows.size() == 17);
    for (const auto& row : rows) {
        const State state = motion.step_state(row[0], 0.25);
        CHECK(row[1] == state.velocity.x);
        CHECK(row[6] == state.angular_velocity.z);
        CHECK(row[7] == state.speed());
    }
    CHECK(run_cli("eval - --rate 4 --velocity step", kTurningSpec).out == run_cli("eval - --dt 0.25 --velocity step", kTurningSpec).out);
    CHECK(run_cli("eval - --samples 17 --velocity step --step 0.25", kTurningSpec).out ==
          run_cli("eval - --dt 0.25 --velocity step", kTurningSpec).out);
    // --step overrides the sampling step.
    const auto fine = csv_numbers(run_cli("eval - --dt 0.5 --velocity step --step 0.125 --columns t,wz", kTurningSpec).out);
    REQUIRE(fine.size() == 9);
    CHECK(fine[1][1] == motion.step_state(0.5, 0.125).angular_velocity.z);
    // --body-frame as usual: q* omega q of the row's q.
    const auto body = csv_numbers(run_cli("eval - --at 1.5 --velocity step --step 0.1 --body-frame --columns wx,wy,wz", kTurningSpec).out);
    REQUIRE(body.size() == 1);
    const State at = motion.step_state(1.5, 0.1);
    const Vec3 in_body = rotate(conjugate(at.orientation), at.angular_velocity);
    CHECK(body[0][0] == in_body.x);
    CHECK(body[0][2] == in_body.z);
}

TEST_CASE("eval --velocity step: the co-process answers each time with its step") {
    const Motion motion = motion_from_yaml(kConstantSpeedSpec);
    const CommandResult r = run_cli("eval - --times - --velocity step --step 0.1 --columns t,vx,vy,vz", "");
    CHECK(r.status == 2);  // SPEC and --times both stdin
    ScratchDir dir("step-coprocess");
    write_file(dir / "spec.yaml", kConstantSpeedSpec);
    const CommandResult answers =
        run_cli("eval '" + (dir / "spec.yaml").string() + "' --times - --velocity step --step 0.1 --columns t,vx,vy,vz",
                "0\n1.95\n2\n");
    REQUIRE(answers.status == 0);
    const auto rows = csv_numbers(answers.out);
    REQUIRE(rows.size() == 3);
    for (const auto& row : rows) CHECK(row[1] == motion.step_state(row[0], 0.1).velocity.x);
}

TEST_CASE("eval --velocity step: refusals exit 2 with nothing written") {
    const std::pair<const char*, const char*> cases[] = {
        {"--samples 5 --velocity step",
         "scriptmotion: error: --velocity step needs --step H with --samples, --at and --times (there is no sampling "
         "step to take H from)\n"},
        {"--at 1 --velocity step",
         "scriptmotion: error: --velocity step needs --step H with --samples, --at and --times (there is no sampling "
         "step to take H from)\n"},
        {"--dt 0.1 --step 0.1", "scriptmotion: error: --step applies to --velocity step only\n"},
        {"--dt 0.1 --velocity step --format gltf",
         "scriptmotion: error: --velocity step does not apply to --format gltf (its tangents are the exact derivatives)\n"},
        {"--tolerance 0.1 --velocity step --format glb",
         "scriptmotion: error: --velocity step does not apply to --format glb (its tangents are the exact derivatives)\n"},
        {"--at 1 --velocity step --step 1e-17",
         "scriptmotion: error: --step = 1e-17 is shorter than 4.440892098500626e-16, the spacing of doubles at the "
         "motion's time range [0, 2]\n"},
        {"--dt 1e-17 --velocity step",
         "scriptmotion: error: the step --dt = 1e-17 is shorter than 4.440892098500626e-16, the spacing of doubles at "
         "the motion's time range [0, 2]\n"},
        {"--dt 0.1 --velocity mean", "scriptmotion: error: --velocity: 'mean' is not one of exact, step\n"},
        {"--at 1 --velocity step --step 0", "scriptmotion: error: --step '0': expected a positive number of seconds\n"},
    };
    for (const auto& [args, message] : cases) {
        CAPTURE(args);
        const CommandResult r = run_cli(std::string("eval - ") + args, kConstantSpeedSpec);
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.err == message);
    }
}
