// Rotation: fixed, follow_path and through (KKS C2 quaternion splines through keys).
//
// Independent checks: finite differences of q(t) against omega (omega = 2 q' q*) and of omega
// against alpha, with the error falling as h^2; one-sided closed forms at knots (C2); keys
// hit on SO(3); the follow-path frame's defining properties; the exact time at which the
// tangent comes near up, against bisection on the sampled tangent; and reference values from
// the math checks (tests/reference/rotation_reference.txt, written by rotation_reference.py).

#include <doctest/doctest.h>

#include "rotation/kks_interpolation.hpp"
#include "rotation/rotation_builder.hpp"
#include "test_support.hpp"

#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/rotation/rotation.hpp>
#include <scriptmotion/sampling/sampling.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace scriptmotion;
using scriptmotion::test::motion_from_yaml;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDegree = kPi / 180;

unsigned test_seed() {
    const char* text = std::getenv("SCRIPTMOTION_SEED");
    return text ? static_cast<unsigned>(std::strtoul(text, nullptr, 10)) : 20260314u;
}

double max_abs(const Vec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }
Vec3 unit(const Vec3& v) { return v / norm(v); }
Quat aligned(const Quat& q, const Quat& reference) { return dot(q, reference) < 0 ? -q : q; }

// omega = 2 q' q* with q' by central differences (signs aligned to q(t)): a test-only estimate.
Vec3 omega_by_differences(const std::function<Quat(double)>& q, double t, double h) {
    const Quat q0 = q(t);
    const Quat plus = aligned(q(t + h), q0), minus = aligned(q(t - h), q0);
    const Quat derivative = (plus + minus * -1.0) * (1 / (2 * h));
    return (derivative * conjugate(q0)).vec() * 2;
}

Vec3 central_difference(const std::function<Vec3(double)>& f, double t, double h) {
    return (f(t + h) - f(t - h)) / (2 * h);
}

// The finite-difference error at h and h/2 (relative to `scale`), for the h^2 check.
struct Convergence {
    double coarse = 0, fine = 0;
    double ratio() const { return coarse / fine; }
};

Convergence omega_convergence(const std::function<Quat(double)>& q, const std::function<Vec3(double)>& omega,
                              double t, double h) {
    const Vec3 exact = omega(t);
    const double scale = std::max(norm(exact), 1e-300);
    return {norm(omega_by_differences(q, t, h) - exact) / scale, norm(omega_by_differences(q, t, h / 2) - exact) / scale};
}

Convergence alpha_convergence(const std::function<Vec3(double)>& omega, const std::function<Vec3(double)>& alpha,
                              double t, double h) {
    const Vec3 exact = alpha(t);
    const double scale = std::max(norm(exact), 1e-300);
    return {norm(central_difference(omega, t, h) - exact) / scale,
            norm(central_difference(omega, t, h / 2) - exact) / scale};
}

// A test-only random KKS curve: non-uniform clamped knots, steps of up to ~150 degrees.
QuaternionSpline random_spline(std::mt19937_64& rng, std::size_t n) {
    std::uniform_real_distribution<double> unit_interval(0, 1), step(-1.3, 1.3);
    std::vector<double> interior;
    for (std::size_t i = 0; i + 3 < n; ++i) interior.push_back(0.1 + 2.8 * unit_interval(rng));
    std::sort(interior.begin(), interior.end());
    std::vector<double> knots(4, 0.0);
    knots.insert(knots.end(), interior.begin(), interior.end());
    knots.insert(knots.end(), 4, 3.0);
    std::vector<Vec3> steps;
    for (std::size_t i = 0; i < n; ++i) steps.push_back({step(rng), step(rng), step(rng)});
    return QuaternionSpline(knots, normalized({unit_interval(rng), step(rng), step(rng), step(rng)}), steps);
}

std::string yaml_vector(const Vec3& v) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << v.x << ", " << v.y << ", " << v.z << "]";
    return s.str();
}

std::string yaml_quat(const Quat& q) {
    std::ostringstream s;
    s.precision(17);
    s << "[" << q.w << ", " << q.x << ", " << q.y << ", " << q.z << "]";
    return s.str();
}

// A spec with a straight constant-speed path over [0, end] and `rotation:` lines appended.
std::string spec_with_rotation(double end, const std::string& rotation) {
    std::ostringstream s;
    s.precision(17);
    s << "scriptmotion: 1\n"
         "path: {bspline: {points: [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 1, 0]]}}\n"
         "timing: {constant_speed: {start: 0, duration: "
      << end << "}}\nrotation:\n"
      << rotation;
    return s.str();
}

struct Keys {
    std::vector<double> times;
    std::vector<Quat> orientations;
};

// Random keys: consecutive ones `lo`..`hi` degrees apart about random axes, gaps in [gap_lo, gap_hi].
Keys random_keys(std::mt19937_64& rng, std::size_t count, double lo, double hi, double gap_lo, double gap_hi) {
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> angle(lo * kDegree, hi * kDegree), gap(gap_lo, gap_hi);
    Keys keys;
    keys.times.push_back(0);
    keys.orientations.push_back(quat_exp({normal(rng), normal(rng), normal(rng)}));
    for (std::size_t k = 1; k < count; ++k) {
        const Vec3 axis = unit({normal(rng), normal(rng), normal(rng)});
        keys.orientations.push_back(normalized(keys.orientations.back() * quat_exp(axis * (angle(rng) / 2))));
        keys.times.push_back(keys.times.back() + gap(rng));
    }
    return keys;
}

std::string through_yaml(const Keys& keys) {
    std::ostringstream s;
    s.precision(17);
    s << "  through:\n";
    for (std::size_t k = 0; k < keys.times.size(); ++k) {
        s << "    - {t: " << keys.times[k] << ", q: " << yaml_quat(keys.orientations[k]) << "}\n";
    }
    return s.str();
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const SpecError& e) {
        return e.what();
    }
    return "";
}

std::string all_warnings(const Motion& motion) {
    std::string out;
    for (const auto& w : motion.warnings()) out += w.format() + "\n";
    return out;
}

// The number after "at t = " in a message.
double time_in_message(const std::string& message) {
    const auto at = message.find("at t = ");
    REQUIRE(at != std::string::npos);
    return std::stod(message.substr(at + 7));
}

// ---------------------------------------------------------------------------------------------
// The reference file.

struct ReferenceCase {
    std::string name;
    std::string yaml;
    std::vector<std::vector<double>> samples;  // t, q (4), omega (3), alpha (3)
};

std::vector<ReferenceCase> load_reference() {
    const std::string file = std::string(SCRIPTMOTION_SOURCE_DIR) + "/tests/reference/rotation_reference.txt";
    std::ifstream in(file);
    REQUIRE_MESSAGE(in.good(), "missing " << file << ": regenerate it with tests/reference/rotation_reference.py");
    std::vector<ReferenceCase> cases;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::string word;
        words >> word;
        REQUIRE_MESSAGE(word == "case", "unexpected line in the reference file: " << line);
        ReferenceCase c;
        words >> c.name;
        std::size_t count = 0;
        REQUIRE(std::getline(in, line));
        REQUIRE(std::sscanf(line.c_str(), "spec %zu", &count) == 1);
        for (std::size_t i = 0; i < count && std::getline(in, line); ++i) c.yaml += line + "\n";
        REQUIRE(std::getline(in, line));
        REQUIRE(std::sscanf(line.c_str(), "samples %zu", &count) == 1);
        for (std::size_t i = 0; i < count && std::getline(in, line); ++i) {
            std::istringstream fields(line);
            std::vector<double> row;
            std::string field;
            while (fields >> field) row.push_back(std::stod(field));
            REQUIRE(row.size() == 11);
            c.samples.push_back(row);
        }
        REQUIRE(std::getline(in, line));
        REQUIRE(line == "end");
        cases.push_back(std::move(c));
    }
    return cases;
}

// The follow-path test path: its tangent is parallel to +z exactly at x = 1/2 (t = 1.5 with the
// symmetric ease_in_out timing) and only touches that direction there: C'_x = 6 (1 - 2x)^2.
std::string vertical_touch_spec(const std::string& up, const std::string& timing = "ease_in_out: {duration: 3}") {
    return "scriptmotion: 1\n"
           "path: {bspline: {points: [[0, 0, 0], [2, 0, 1], [0, 0, 2], [2, 0, 3]]}}\n"
           "timing: {" + timing + "}\n"
           "rotation:\n  follow_path: {up: " + up + "}\n";
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Quaternion basics.

TEST_CASE("rotation: exp and log are inverse, and the angle on SO(3) ignores the sign") {
    for (const Vec3 v : {Vec3{0, 0, 0}, Vec3{1e-9, -2e-9, 3e-10}, Vec3{0.3, -0.2, 0.9}, Vec3{1.2, 0.8, -0.9},
                         Vec3{0, 0, 3.1}}) {
        const Quat q = quat_exp(v);
        CHECK(std::abs(norm(q) - 1) < 1e-15);
        CHECK(max_abs(quat_log(q) - v) <= 4e-16 * std::max(1.0, norm(v)));
        CHECK(std::abs(rotation_angle(Quat{}, q) - std::min(2 * norm(v), 2 * kPi - 2 * norm(v))) < 1e-14);
        CHECK(rotation_angle(q, -q) < 1e-15);
    }
    // The angle of a tiny rotation keeps its digits (atan2, not acos of a dot product).
    CHECK(rotation_angle(Quat{}, quat_exp({1e-13, 0, 0})) == doctest::Approx(2e-13).epsilon(1e-12));
}

// ---------------------------------------------------------------------------------------------
// The KKS curve on its own.

TEST_CASE("rotation: KKS curve omega and alpha agree with finite differences of q, falling as h^2") {
    std::mt19937_64 rng(test_seed());
    INFO("SCRIPTMOTION_SEED=" << test_seed());
    for (int trial = 0; trial < 4; ++trial) {
        const QuaternionSpline spline = random_spline(rng, 9);
        const auto& knots = spline.knots();
        for (std::size_t span = 3; span + 4 < knots.size(); ++span) {
            if (!(knots[span + 1] - knots[span] > 0.05)) continue;
            const double t = knots[span] + 0.37 * (knots[span + 1] - knots[span]);
            const double h = 0.004 * (knots[span + 1] - knots[span]);
            auto q = [&](double x) { return spline.at(x).orientation; };
            auto omega = [&](double x) { return spline.at(x).angular_velocity; };
            auto alpha = [&](double x) { return spline.at(x).angular_acceleration; };
            const Convergence w = omega_convergence(q, omega, t, h), a = alpha_convergence(omega, alpha, t, h);
            INFO("trial " << trial << " t = " << t << ": omega errors " << w.coarse << ", " << w.fine << "; alpha errors "
                          << a.coarse << ", " << a.fine);
            CHECK(w.coarse < 1e-3);  // h = 0.004 of the span: truncation only
            CHECK(w.ratio() == doctest::Approx(4).epsilon(0.05));
            CHECK(a.coarse < 1e-3);
            CHECK(a.ratio() == doctest::Approx(4).epsilon(0.05));
        }
    }
}

TEST_CASE("rotation: KKS curve is C2 at its knots (one-sided closed forms agree)") {
    std::mt19937_64 rng(test_seed() + 1);
    INFO("SCRIPTMOTION_SEED=" << test_seed());
    double worst = 0;
    for (int trial = 0; trial < 4; ++trial) {
        const QuaternionSpline spline = random_spline(rng, 10);
        const auto& knots = spline.knots();
        for (std::size_t j = 4; j + 4 < knots.size(); ++j) {
            const RotationState left = spline.at(knots[j], true), right = spline.at(knots[j], false);
            const double wscale = std::max(1.0, norm(left.angular_velocity));
            const double ascale = std::max(1.0, norm(left.angular_acceleration));
            worst = std::max({worst, rotation_angle(left.orientation, right.orientation),
                              norm(left.angular_velocity - right.angular_velocity) / wscale,
                              norm(left.angular_acceleration - right.angular_acceleration) / ascale});
        }
    }
    MESSAGE("KKS one-sided limits at knots agree to " << worst);
    CHECK(worst < 1e-10);
}

TEST_CASE("rotation: KKS clamped ends sit on the end controls with omega = 6/h q_0 omega_1 q_0*") {
    std::mt19937_64 rng(test_seed() + 2);
    const QuaternionSpline spline = random_spline(rng, 7);
    const auto& k = spline.knots();
    const auto& c = spline.controls();
    CHECK(rotation_angle(spline.at(spline.begin()).orientation, c.front()) < 1e-15);
    CHECK(rotation_angle(spline.at(spline.end()).orientation, c.back()) < 1e-14);
    const Vec3 w0 = rotate(c.front(), spline.steps().front()) * (6 / (k[4] - k[3]));
    const Vec3 w1 = rotate(c.back(), spline.steps().back()) * (6 / (k[k.size() - 4] - k[k.size() - 5]));
    CHECK(norm(spline.at(spline.begin()).angular_velocity - w0) < 1e-13 * norm(w0));
    CHECK(norm(spline.at(spline.end()).angular_velocity - w1) < 1e-13 * norm(w1));
}

// ---------------------------------------------------------------------------------------------
// The key solver.

TEST_CASE("rotation: the analytic Jacobian of the key equations agrees with finite differences") {
    std::mt19937_64 rng(test_seed() + 3);
    const Keys keys = random_keys(rng, 7, 30, 160, 0.3, 2.0);
    std::vector<Quat> unit_keys = keys.orientations;
    for (std::size_t k = 1; k < unit_keys.size(); ++k)
        if (dot(unit_keys[k - 1], unit_keys[k]) < 0) unit_keys[k] = -unit_keys[k];
    const KeyEquations equations(keys.times, unit_keys, {0.4, -0.3, 1.1}, {-0.2, 0.5, 0.3});
    std::vector<Vec3> x = equations.initial_guess();
    std::normal_distribution<double> normal(0, 0.3);
    for (Vec3& v : x) v += Vec3{normal(rng), normal(rng), normal(rng)};  // away from any special point
    std::vector<std::array<Mat3, 3>> blocks;
    equations.jacobian(x, blocks);
    const std::size_t m = equations.size();
    double worst = 0;
    const double h = 1e-6;
    for (std::size_t j = 0; j < m; ++j) {
        for (int c = 0; c < 3; ++c) {
            std::vector<Vec3> plus = x, minus = x;
            double* p = c == 0 ? &plus[j].x : c == 1 ? &plus[j].y : &plus[j].z;
            double* q = c == 0 ? &minus[j].x : c == 1 ? &minus[j].y : &minus[j].z;
            *p += h;
            *q -= h;
            std::vector<Vec3> fp, fm;
            equations.residual(plus, fp);
            equations.residual(minus, fm);
            for (std::size_t k = 0; k < m; ++k) {
                const Vec3 numeric = (fp[k] - fm[k]) / (2 * h);
                Vec3 analytic;
                if (j + 1 >= k && j <= k + 1) {
                    const Mat3& b = blocks[k][j + 1 - k];
                    analytic = {b.m[0][c], b.m[1][c], b.m[2][c]};
                }
                worst = std::max(worst, max_abs(numeric - analytic));
            }
        }
    }
    MESSAGE("key-equation Jacobian: analytic vs central differences (h = 1e-6) differ by at most " << worst);
    CHECK(worst < 1e-7);
}

TEST_CASE("rotation: the banded solver solves a block-tridiagonal system that needs pivoting") {
    std::mt19937_64 rng(test_seed() + 4);
    std::uniform_real_distribution<double> u(-1, 1);
    const std::size_t m = 9;
    std::vector<std::array<Mat3, 3>> blocks(m);
    for (std::size_t k = 0; k < m; ++k)
        for (std::size_t j = 0; j < 3; ++j)
            for (auto& row : blocks[k][j].m)
                for (double& v : row) v = (k == 0 && j == 0) || (k + 1 == m && j == 2) ? 0 : u(rng);
    for (std::size_t k = 0; k < m; ++k) blocks[k][1].m[0][0] = 0;  // a zero on the diagonal: pivoting needed
    std::vector<Vec3> truth(m), rhs(m), x;
    for (Vec3& v : truth) v = {u(rng), u(rng), u(rng)};
    for (std::size_t k = 0; k < m; ++k) {
        for (std::size_t j = 0; j < 3; ++j) {
            if (k + j < 1 || k + j > m) continue;
            const Vec3& y = truth[k + j - 1];
            const Mat3& b = blocks[k][j];
            rhs[k] += Vec3{b.m[0][0] * y.x + b.m[0][1] * y.y + b.m[0][2] * y.z, b.m[1][0] * y.x + b.m[1][1] * y.y + b.m[1][2] * y.z,
                           b.m[2][0] * y.x + b.m[2][1] * y.y + b.m[2][2] * y.z};
        }
    }
    REQUIRE(solve_block_tridiagonal(blocks, rhs, x));
    double worst = 0;
    for (std::size_t k = 0; k < m; ++k) worst = std::max(worst, max_abs(x[k] - truth[k]));
    CHECK(worst < 1e-10);
}

TEST_CASE("rotation: through hits every key at its time to 1e-12 rad, keys more than 90 degrees apart") {
    const std::string yaml = spec_with_rotation(4, "  through:\n"
                                                   "    - {t: 0, q: [1, 0, 0, 0]}\n"
                                                   "    - {t: 0.7, axis: [1, 0, 0], angle_deg: 120}\n"
                                                   "    - {t: 1.5, axis: [0, 1, 1], angle_deg: -150}\n"
                                                   "    - {t: 2.9, q: [0.1, -0.7, 0.2, 0.4]}\n"
                                                   "    - {t: 4, axis: [0, 0, 1], angle_deg: 100}\n");
    const Motion motion = motion_from_yaml(yaml);
    CHECK(all_warnings(motion).empty());
    const Quat keys[] = {{1, 0, 0, 0},
                         {std::cos(kPi / 3), std::sin(kPi / 3), 0, 0},
                         {std::cos(-75 * kDegree), 0, std::sin(-75 * kDegree) / std::sqrt(2.0), std::sin(-75 * kDegree) / std::sqrt(2.0)},
                         normalized({0.1, -0.7, 0.2, 0.4}),
                         {std::cos(50 * kDegree), 0, 0, std::sin(50 * kDegree)}};
    const double times[] = {0, 0.7, 1.5, 2.9, 4};
    double worst = 0;
    for (int k = 0; k < 5; ++k) worst = std::max(worst, rotation_angle(keys[k], motion.at(times[k]).orientation));
    MESSAGE("through: keys hit to " << worst << " rad");
    CHECK(worst < 1e-12);
    // Default end conditions: at rest at both ends.
    CHECK(norm(motion.at(0).angular_velocity) == 0);
    CHECK(norm(motion.at(4).angular_velocity) < 1e-14);
    REQUIRE(motion.rotation().get<QuaternionSpline>() != nullptr);
    CHECK(motion.rotation().get<QuaternionSpline>()->knots().size() == 5 + 6);  // [T_0 x4, T_1 .. T_3, T_4 x4]
}

TEST_CASE("rotation: through honours start_angular_velocity and end_angular_velocity") {
    const Vec3 w0{0.5, -1.5, 2}, w1{-3, 0.25, 1};
    const std::string yaml = spec_with_rotation(3, "  through:\n"
                                                   "    - {t: 0, q: [1, 0, 0, 0]}\n"
                                                   "    - {t: 1, axis: [1, 1, 0], angle_deg: 100}\n"
                                                   "    - {t: 3, axis: [0, 1, 0], angle_deg: -80}\n"
                                                   "  start_angular_velocity: " + yaml_vector(w0) + "\n"
                                                   "  end_angular_velocity: " + yaml_vector(w1) + "\n");
    const Motion motion = motion_from_yaml(yaml);
    CHECK(norm(motion.at(0).angular_velocity - w0) < 1e-14 * norm(w0));
    CHECK(norm(motion.at(3).angular_velocity - w1) < 1e-14 * norm(w1));
    // And the curve really turns at those rates: one-sided second-order differences of q.
    auto q = [&](double t) { return motion.at(t).orientation; };
    for (const auto& [t, w, sign] : {std::tuple{0.0, w0, 1.0}, std::tuple{3.0, w1, -1.0}}) {
        const double h = 1e-5 * sign;
        const Quat q0 = q(t), q1 = aligned(q(t + h), q0), q2 = aligned(q(t + 2 * h), q0);
        const Quat derivative = (q0 * -3.0 + q1 * 4.0 + q2 * -1.0) * (1 / (2 * h));
        const Vec3 by_differences = (derivative * conjugate(q0)).vec() * 2;
        INFO("t = " << t);
        CHECK(norm(by_differences - w) < 1e-8 * norm(w));
    }
}

TEST_CASE("rotation: through curves are unit, C2 at the keys and match finite differences in a motion") {
    std::mt19937_64 rng(test_seed() + 5);
    const Keys keys = random_keys(rng, 8, 60, 170, 0.2, 2.0);
    const Motion motion = motion_from_yaml(spec_with_rotation(keys.times.back(), through_yaml(keys)));
    double worst_norm = 0;
    const std::size_t count = 4000;
    for (std::size_t i = 0; i <= count; ++i) {
        const double t = keys.times.back() * static_cast<double>(i) / count;
        worst_norm = std::max(worst_norm, std::abs(norm(motion.at(t).orientation) - 1));
    }
    MESSAGE("through: | |q| - 1 | <= " << worst_norm);
    CHECK(worst_norm <= 1e-15);
    const QuaternionSpline& spline = *motion.rotation().get<QuaternionSpline>();
    double worst_jump = 0;
    for (std::size_t k = 1; k + 1 < keys.times.size(); ++k) {
        const RotationState l = spline.at(keys.times[k], true), r = spline.at(keys.times[k], false);
        worst_jump = std::max({worst_jump, rotation_angle(l.orientation, r.orientation),
                               norm(l.angular_velocity - r.angular_velocity) / std::max(1.0, norm(r.angular_velocity)),
                               norm(l.angular_acceleration - r.angular_acceleration) /
                                   std::max(1.0, norm(r.angular_acceleration))});
        // Evaluating just either side of the key and extrapolating linearly gives the same limits.
        const double e = 1e-9;
        const Vec3 al = spline.at(keys.times[k] - 2 * e).angular_acceleration * -1.0 +
                        spline.at(keys.times[k] - e).angular_acceleration * 2.0;
        const Vec3 ar = spline.at(keys.times[k] + 2 * e).angular_acceleration * -1.0 +
                        spline.at(keys.times[k] + e).angular_acceleration * 2.0;
        CHECK(norm(al - ar) < 1e-6 * std::max(1.0, norm(r.angular_acceleration)));
    }
    MESSAGE("through: one-sided limits of q, omega, alpha at interior keys agree to " << worst_jump);
    CHECK(worst_jump < 1e-10);
    auto q = [&](double t) { return motion.at(t).orientation; };
    auto omega = [&](double t) { return motion.at(t).angular_velocity; };
    auto alpha = [&](double t) { return motion.at(t).angular_acceleration; };
    for (std::size_t k = 0; k + 1 < keys.times.size(); ++k) {
        const double gap = keys.times[k + 1] - keys.times[k];
        const double t = keys.times[k] + 0.41 * gap, h = 0.004 * gap;
        const Convergence w = omega_convergence(q, omega, t, h), a = alpha_convergence(omega, alpha, t, h);
        INFO("t = " << t << ": omega errors " << w.coarse << ", " << w.fine << "; alpha " << a.coarse << ", " << a.fine);
        CHECK(w.ratio() == doctest::Approx(4).epsilon(0.05));
        CHECK(a.ratio() == doctest::Approx(4).epsilon(0.05));
    }
}

TEST_CASE("rotation: through takes consecutive keys the short way round (q and -q are the same key)") {
    const std::string a = spec_with_rotation(2, "  through:\n"
                                                "    - {t: 0, q: [1, 0, 0, 0]}\n"
                                                "    - {t: 1, axis: [0, 0, 1], angle_deg: 90}\n"
                                                "    - {t: 2, axis: [0, 0, 1], angle_deg: 160}\n");
    std::string b = a;
    b.replace(b.find("axis: [0, 0, 1], angle_deg: 90"), 30, "q: [-0.7071067811865476, 0, 0, -0.7071067811865476]");
    const Motion ma = motion_from_yaml(a), mb = motion_from_yaml(b);
    double worst = 0, travelled = 0;
    Quat previous = ma.at(0).orientation;
    for (int i = 0; i <= 200; ++i) {
        const double t = i / 100.0;
        const State sa = ma.at(t), sb = mb.at(t);
        worst = std::max({worst, rotation_angle(sa.orientation, sb.orientation),
                          norm(sa.angular_velocity - sb.angular_velocity)});
        travelled += rotation_angle(previous, sa.orientation);
        previous = sa.orientation;
    }
    CHECK(worst < 1e-12);
    CHECK(travelled < 200 * kDegree);  // about 160 degrees about z, not the long way round
}

TEST_CASE("rotation: seeded random key sets (10 to 175 degrees apart, spacing up to 20:1) converge or fail cleanly") {
    const unsigned seed = test_seed();
    INFO("SCRIPTMOTION_SEED=" << seed);
    std::mt19937_64 rng(seed + 6);
    std::uniform_int_distribution<std::size_t> count(2, 31);
    std::uniform_real_distribution<double> low(10, 175);
    int converged = 0, failed = 0, with_continuation = 0;
    double worst_key = 0;
    for (int set = 0; set < 60; ++set) {
        const double lo = low(rng), hi = std::min(175.0, lo + 60);
        const Keys keys = random_keys(rng, count(rng), lo, hi, 0.1, 2.0);
        const RotationFit fit = fit_rotation_keys(keys.times, keys.orientations, {}, {});
        INFO("set " << set << ": " << keys.times.size() << " keys, steps " << lo << " to " << hi << " degrees");
        if (fit.converged) {
            ++converged;
            with_continuation += fit.continuation ? 1 : 0;
            double key_error = 0;
            for (std::size_t k = 0; k < keys.times.size(); ++k)
                key_error = std::max(key_error, rotation_angle(keys.orientations[k],
                                                               fit.spline.at(keys.times[k], k + 1 == keys.times.size()).orientation));
            CHECK(key_error < 1e-12);
            CHECK(key_error == doctest::Approx(fit.key_error).epsilon(1e-6));
            worst_key = std::max(worst_key, key_error);
        } else {
            ++failed;
            // Never silently wrong: the spec is refused with the documented message.
            const std::string error =
                error_of([&] { motion_from_yaml(spec_with_rotation(keys.times.back(), through_yaml(keys))); });
            CHECK(error.find("found no C2 rotation through these keys") != std::string::npos);
            CHECK(error.find("space the keys more evenly") != std::string::npos);
        }
    }
    MESSAGE("random key sets: " << converged << " converged (" << with_continuation << " by continuation), " << failed
                                << " refused; keys hit to " << worst_key << " rad");
    CHECK(converged >= 55);
}

TEST_CASE("rotation: through matches the reference solver and 50-digit finite differences") {
    int cases = 0;
    for (const auto& c : load_reference()) {
        if (c.name.rfind("through", 0) != 0) continue;
        ++cases;
        INFO("case " << c.name);
        const Motion motion = motion_from_yaml(c.yaml, c.name + ".yaml");
        double worst_q = 0, worst_w = 0, worst_a = 0;
        for (const auto& row : c.samples) {
            const State s = motion.at(row[0]);
            const Quat q{row[1], row[2], row[3], row[4]};
            const Vec3 w{row[5], row[6], row[7]}, a{row[8], row[9], row[10]};
            worst_q = std::max(worst_q, rotation_angle(q, s.orientation));
            worst_w = std::max(worst_w, norm(s.angular_velocity - w) / std::max(1.0, norm(w)));
            worst_a = std::max(worst_a, norm(s.angular_acceleration - a) / std::max(1.0, norm(a)));
        }
        MESSAGE(c.name << ": q within " << worst_q << " rad, omega " << worst_w << ", alpha " << worst_a << " (relative)");
        CHECK(worst_q < 1e-12);
        CHECK(worst_w < 1e-11);
        CHECK(worst_a < 1e-10);
    }
    CHECK(cases == 3);
}

// ---------------------------------------------------------------------------------------------
// follow_path.

TEST_CASE("rotation: follow_path maps forward to the tangent and keeps the body's up closest to up") {
    // A helix-like path; body forward is its z axis, world up is y.
    const std::string yaml =
        "scriptmotion: 1\n"
        "path:\n  bspline:\n    points: [[2,0,0],[1,1.7,0.3],[-1,1.7,0.6],[-2,0,0.9],[-1,-1.7,1.2],[1,-1.7,1.5],[2,0,1.8]]\n"
        "timing: {ease_in_out: {duration: 6}}\n"
        "rotation:\n  follow_path: {forward: [0, 0, 2], up: [0, 3, 0.5]}\n";
    const Motion motion = motion_from_yaml(yaml);
    const Vec3 forward{0, 0, 1}, up = unit({0, 3, 0.5});
    const Vec3 body_up = unit(up - forward * dot(up, forward));
    double worst = 0, worst_norm = 0;
    for (int i = 1; i < 300; ++i) {
        const State s = motion.at(6.0 * i / 300);
        const Vec3 tangent = unit(s.velocity);
        const Quat& q = s.orientation;
        worst_norm = std::max(worst_norm, std::abs(norm(q) - 1));
        worst = std::max(worst, norm(rotate(q, forward) - tangent));
        const Vec3 world_up = rotate(q, body_up);
        worst = std::max(worst, norm(world_up - unit(up - tangent * dot(up, tangent))));
        // Turning about the tangent either way lowers the body's up: it is the closest to up.
        for (const double e : {-1e-3, 1e-3}) {
            const Vec3 turned = rotate(quat_exp(tangent * (e / 2)) * q, body_up);
            CHECK(dot(turned, up) < dot(world_up, up));
        }
    }
    MESSAGE("follow_path: frame properties hold to " << worst << ", | |q| - 1 | <= " << worst_norm);
    CHECK(worst < 1e-14);
    CHECK(worst_norm <= 1e-15);
}

TEST_CASE("rotation: follow_path omega and alpha agree with finite differences, falling as h^2") {
    const std::string yaml =
        "scriptmotion: 1\n"
        "path:\n  bspline:\n    points: [[0,0,0],[1,2,0.5],[3,3,1],[4,1,2],[6,0,1],[7,2,0]]\n"
        "timing:\n  bspline:\n    points: [[0,0],[1,1],[2,4],[3.5,6],[5,9.5]]\n"
        "rotation:\n  follow_path:\n";
    const Motion motion = motion_from_yaml(yaml);
    auto q = [&](double t) { return motion.at(t).orientation; };
    auto omega = [&](double t) { return motion.at(t).angular_velocity; };
    auto alpha = [&](double t) { return motion.at(t).angular_acceleration; };
    double worst_w = 0, worst_a = 0;
    for (const double t : {0.4, 1.3, 2.2, 3.1, 4.4}) {
        const Convergence w = omega_convergence(q, omega, t, 2e-3), a = alpha_convergence(omega, alpha, t, 2e-3);
        INFO("t = " << t << ": omega errors " << w.coarse << ", " << w.fine << "; alpha " << a.coarse << ", " << a.fine);
        CHECK(w.ratio() == doctest::Approx(4).epsilon(0.05));
        CHECK(a.ratio() == doctest::Approx(4).epsilon(0.05));
        worst_w = std::max(worst_w, w.fine);
        worst_a = std::max(worst_a, a.fine);
    }
    MESSAGE("follow_path: FD errors at h = 1e-3: omega " << worst_w << ", alpha " << worst_a << " (relative)");
    // The same while the body runs backwards along the path (s(t) decreases after t = 2.5).
    std::string backwards = yaml;
    const std::string forward_points = "[[0,0],[1,1],[2,4],[3.5,6],[5,9.5]]";
    backwards.replace(backwards.find(forward_points), forward_points.size(), "[[0,0],[1,4],[2,9],[3,9],[4,3],[5,1]]");
    const Motion reverse = motion_from_yaml(backwards);
    auto rq = [&](double t) { return reverse.at(t).orientation; };
    auto rw = [&](double t) { return reverse.at(t).angular_velocity; };
    auto ra = [&](double t) { return reverse.at(t).angular_acceleration; };
    for (const double t : {3.4, 4.1, 4.6}) {
        // The forward axis stays on the path's own direction: against the velocity now.
        CHECK(dot(rotate(rq(t), {1, 0, 0}), reverse.at(t).velocity) < 0);
        const Convergence w = omega_convergence(rq, rw, t, 2e-3), a = alpha_convergence(rw, ra, t, 2e-3);
        INFO("backwards, t = " << t << ": omega errors " << w.coarse << ", " << w.fine << "; alpha " << a.coarse << ", " << a.fine);
        CHECK(w.ratio() == doctest::Approx(4).epsilon(0.05));
        CHECK(a.ratio() == doctest::Approx(4).epsilon(0.05));
    }
}

TEST_CASE("rotation: follow_path matches the math-check reference (check_follow.py's random motion)") {
    int cases = 0;
    for (const auto& c : load_reference()) {
        if (c.name.rfind("follow", 0) != 0) continue;
        ++cases;
        const Motion motion = motion_from_yaml(c.yaml, c.name + ".yaml");
        double worst_q = 0, worst_w = 0, worst_a = 0;
        for (const auto& row : c.samples) {
            const State s = motion.at(row[0]);
            const Quat q{row[1], row[2], row[3], row[4]};
            const Vec3 w{row[5], row[6], row[7]}, a{row[8], row[9], row[10]};
            worst_q = std::max(worst_q, rotation_angle(q, s.orientation));
            worst_w = std::max(worst_w, norm(s.angular_velocity - w) / norm(w));
            worst_a = std::max(worst_a, norm(s.angular_acceleration - a) / norm(a));
        }
        MESSAGE(c.name << ": q within " << worst_q << " rad, omega " << worst_w << ", alpha " << worst_a << " (relative)");
        CHECK(worst_q < 1e-12);
        CHECK(worst_w < 1e-11);
        CHECK(worst_a < 1e-10);
    }
    CHECK(cases == 1);
}

TEST_CASE("rotation: follow_path alpha jumps where a cubic path crosses a knot, omega does not") {
    const std::string yaml =
        "scriptmotion: 1\n"
        "path:\n  bspline:\n    points: [[0,0,0],[1,2,0.5],[3,3,1],[4,1,2],[6,0,1]]\n"
        "timing: {constant_speed: {duration: 4}}\n"
        "rotation:\n  follow_path:\n";
    const Motion motion = motion_from_yaml(yaml);
    // The path's only interior knot is at the start of its second piece.
    const double s_knot = motion.arc_length().piece_starts()[1];
    const double t_knot = 4 * s_knot / motion.path_length();
    const State before = motion.at(t_knot - 1e-9), after = motion.at(t_knot + 1e-9);
    const double alpha_jump = norm(after.angular_acceleration - before.angular_acceleration);
    MESSAGE("follow_path at a cubic knot: |omega jump| = " << norm(after.angular_velocity - before.angular_velocity)
                                                             << ", |alpha jump| = " << alpha_jump << " (|alpha| = "
                                                             << norm(after.angular_acceleration) << ")");
    CHECK(norm(after.angular_velocity - before.angular_velocity) < 1e-6);
    CHECK(alpha_jump > 1e-3 * norm(after.angular_acceleration));
}

TEST_CASE("rotation: follow_path reports the first time the tangent comes within 1e-6 rad of up, exactly") {
    // Reference: with a fixed rotation the same motion builds, and the angle between the
    // velocity and up is bisected to where it first equals 1e-6 rad.
    std::string fixed = vertical_touch_spec("[0, 0, 1]");
    fixed.replace(fixed.find("follow_path: {up: [0, 0, 1]}"), 28, "fixed: [1, 0, 0, 0]");
    const Motion reference = motion_from_yaml(fixed);
    auto angle = [&](double t) {
        const Vec3 v = reference.at(t).velocity;
        return std::atan2(norm(cross(v, {0, 0, 1})), std::abs(v.z));
    };
    double lo = 1.0, hi = 1.5;  // angle(lo) > 1e-6 >= angle(hi) = 0
    REQUIRE(angle(lo) > 1e-6);
    REQUIRE(angle(hi) < 1e-12);
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        const double mid = (lo + hi) / 2;
        (angle(mid) > 1e-6 ? lo : hi) = mid;
    }
    for (const std::string up : {"[0, 0, 1]", "[0, 0, -4]"}) {
        const std::string error = error_of([&] { motion_from_yaml(vertical_touch_spec(up), "touch.yaml"); });
        INFO(error);
        REQUIRE(error.find("touch.yaml:") == 0);
        CHECK(error.find("error: rotation.follow_path: the path's tangent comes within 1e-6 rad of the up direction") !=
              std::string::npos);
        const double t = time_in_message(error);
        MESSAGE("tangent within 1e-6 rad of up: reported t = " << t << ", bisection " << lo << " (difference " << t - lo << ")");
        CHECK(std::abs(t - lo) < 1e-9);
    }
}

TEST_CASE("rotation: follow_path checks only the travelled part of the path, and warns within 5 degrees") {
    // s stops at 0.2 of the path: the tangent stays over 5 degrees from up, no diagnostics.
    const Motion short_trip = motion_from_yaml(
        vertical_touch_spec("[0, 0, 1]", "bspline: {points: [[0, 0], [1, 0.06], [2, 0.13], [3, 0.2]]}, distance: fraction"));
    CHECK(all_warnings(short_trip).empty());
    // s stops at 0.45: within 5 degrees (a warning naming the time) but never within 1e-6 rad.
    const Motion near = motion_from_yaml(
        vertical_touch_spec("[0, 0, 1]", "bspline: {points: [[0, 0], [1, 0.15], [2, 0.3], [3, 0.45]]}, distance: fraction"),
        "near.yaml");
    const std::string warnings = all_warnings(near);
    INFO(warnings);
    CHECK(warnings.find("warning: rotation.follow_path: the path's tangent comes within 5 degrees of the up direction") !=
          std::string::npos);
    const double t = time_in_message(warnings);
    const Vec3 v = near.at(t).velocity;
    CHECK(std::atan2(norm(cross(v, {0, 0, 1})), std::abs(v.z)) == doctest::Approx(5 * kDegree).epsilon(1e-9));
    const Vec3 earlier = near.at(t - 1e-6).velocity;
    CHECK(std::atan2(norm(cross(earlier, {0, 0, 1})), std::abs(earlier.z)) > 5 * kDegree);
}

// ---------------------------------------------------------------------------------------------
// Spec rules.

TEST_CASE("rotation: spec errors name the key and the rule") {
    auto error = [](const std::string& rotation, double end = 2) {
        return error_of([&] { motion_from_yaml(spec_with_rotation(end, rotation), "r.yaml"); });
    };
    CHECK(error("  fixed: [0, 0, 0, 0]\n").find("rotation.fixed: the zero quaternion is not a rotation") != std::string::npos);
    CHECK(error("  through:\n    - {t: 0, q: [1, 0, 0, 0]}\n    - {t: 2, q: [0, 0, 0, 0]}\n")
              .find("error: rotation.through[1].q: the zero quaternion is not a rotation") != std::string::npos);
    CHECK(error("  through:\n    - {t: 0, q: [1, 0, 0, 0]}\n    - {t: 2, axis: [0, 0, 0], angle_deg: 5}\n")
              .find("error: rotation.through[1].axis: the axis [0, 0, 0] has no direction") != std::string::npos);
    CHECK(error("  through:\n    - {t: 0, q: [1, 0, 0, 0]}\n").find("rotation.through: expected at least 2 keys, found 1") !=
          std::string::npos);
    CHECK(error("  through:\n    - {t: 0, q: [1, 0, 0, 0]}\n    - {t: 1, q: [0, 1, 0, 0]}\n    - {t: 1, q: [1, 0, 0, 0]}\n")
              .find("rotation.through[2].t: t = 1 must be greater than the previous key's t = 1") != std::string::npos);
    CHECK(error("  through:\n    - {t: 0.5, q: [1, 0, 0, 0]}\n    - {t: 2, q: [0, 1, 0, 0]}\n")
              .find("rotation.through[0].t: the first key is at t = 0.5, after the motion starts at t = 0") !=
          std::string::npos);
    CHECK(error("  through:\n    - {t: 0, q: [1, 0, 0, 0]}\n    - {t: 1.5, q: [0, 1, 0, 0]}\n")
              .find("rotation.through[1].t: the last key is at t = 1.5, before the motion ends at t = 2") !=
          std::string::npos);
    CHECK(error("  follow_path: {forward: [0, 0, 1]}\n")
              .find("rotation.follow_path.forward: the forward axis [0, 0, 1] is parallel to up [0, 0, 1]") !=
          std::string::npos);
    CHECK(error("  follow_path: {up: [0, 0, 0]}\n").find("rotation.follow_path.up: the up direction [0, 0, 0] has no direction") !=
          std::string::npos);
    // Keys may extend beyond the motion's time range.
    CHECK(error("  through:\n    - {t: -1, q: [1, 0, 0, 0]}\n    - {t: 3, q: [0, 1, 0, 0]}\n").empty());
}

TEST_CASE("rotation: a step of more than 170 degrees between keys is warned about") {
    const Motion motion = motion_from_yaml(spec_with_rotation(2, "  through:\n"
                                                                 "    - {t: 0, q: [1, 0, 0, 0]}\n"
                                                                 "    - {t: 1, axis: [0, 1, 0], angle_deg: 175}\n"
                                                                 "    - {t: 2, axis: [0, 1, 0], angle_deg: 185}\n"),
                                           "w.yaml");
    const std::string warnings = all_warnings(motion);
    CHECK(warnings.find("w.yaml:") == 0);
    CHECK(warnings.find("warning: rotation.through[1]: this key is 175 degrees from the one before") != std::string::npos);
    CHECK(warnings.find("rotation.through[2]") == std::string::npos);  // 10 degrees
}

TEST_CASE("rotation: eval --body-frame writes q* omega q and q* alpha q") {
    const std::string spec = std::string(SCRIPTMOTION_SOURCE_DIR) + "/specs/examples/11_rotation_through_keys.yaml";
    const auto world = scriptmotion::test::csv_numbers(scriptmotion::test::run_cli("eval '" + spec + "' --samples 13").out);
    const auto body = scriptmotion::test::csv_numbers(scriptmotion::test::run_cli("eval '" + spec + "' --samples 13 --body-frame").out);
    REQUIRE(world.size() == 13);
    REQUIRE(body.size() == 13);
    for (std::size_t i = 0; i < 13; ++i) {
        const Quat q{world[i][10], world[i][11], world[i][12], world[i][13]};
        const Vec3 w{world[i][14], world[i][15], world[i][16]}, a{world[i][17], world[i][18], world[i][19]};
        const Vec3 wb{body[i][14], body[i][15], body[i][16]}, ab{body[i][17], body[i][18], body[i][19]};
        CHECK(norm(rotate(q, wb) - w) < 1e-14 * std::max(1.0, norm(w)));
        CHECK(norm(rotate(q, ab) - a) < 1e-14 * std::max(1.0, norm(a)));
    }
}

TEST_CASE("rotation: the sampler keeps the quaternion's sign continuous, starting with qw >= 0") {
    const Motion motion = motion_from_yaml(spec_with_rotation(2, "  through:\n"
                                                                 "    - {t: 0, q: [-1, 0, 0, 0]}\n"
                                                                 "    - {t: 1, axis: [1, 0, 0], angle_deg: 170}\n"
                                                                 "    - {t: 2, axis: [1, 0, 0], angle_deg: -20}\n"));
    Sampler sampler(motion);
    Quat previous = sampler.next(0).orientation;
    CHECK(previous.w >= 0);
    for (int i = 1; i <= 400; ++i) {
        const Quat q = sampler.next(i / 200.0).orientation;
        CHECK(dot(q, previous) > 0);
        previous = q;
    }
}

TEST_CASE("rotation: orientations on every key of the keys form define rotation.through at the key times") {
    // build_rotation on its own (the keys part of build_motion refuses key orientations until
    // it hands them over): the linear motion comes from the same keys without orientations.
    const std::string linear = "scriptmotion: 1\n"
                               "keys:\n"
                               "  - {t: 0, p: [0, 0, 0]}\n"
                               "  - {t: 1, p: [1, 2, 0]}\n"
                               "  - {t: 2.5, p: [3, 3, 1]}\n"
                               "  - {t: 4, p: [4, 1, 2]}\n";
    const Motion motion = motion_from_yaml(linear);
    Spec spec = parse_spec(linear, "k.yaml");
    const Quat keys[] = {normalized({1, 0.2, 0, 0}), quat_exp({0, 0, 1}), quat_exp({0.9, 0.2, 0.4}), quat_exp({0, 1.4, 0})};
    for (std::size_t k = 0; k < 4; ++k) spec.keys[k].orientation = OrientationSpec{keys[k], std::nullopt, std::nullopt};
    std::vector<Diagnostic> warnings;
    const Rotation rotation = build_rotation(spec, motion.arc_length(), motion.timing(), false, warnings);
    REQUIRE(rotation.get<QuaternionSpline>() != nullptr);
    CHECK(warnings.empty());
    double worst = 0;
    for (std::size_t k = 0; k < 4; ++k) {
        worst = std::max(worst, rotation_angle(keys[k], rotation.get<QuaternionSpline>()->at(spec.keys[k].t, k == 3).orientation));
    }
    CHECK(worst < 1e-12);
    CHECK(norm(rotation.get<QuaternionSpline>()->at(0).angular_velocity) == 0);  // keys give no end velocities: at rest
    // A zero quaternion on a key is reported at that key.
    spec.keys[2].orientation->q = Quat{0, 0, 0, 0};
    CHECK(error_of([&] { build_rotation(spec, motion.arc_length(), motion.timing(), false, warnings); })
              .find("keys[2].q: the zero quaternion is not a rotation") != std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// The rotation examples' golden files, checked independently of the rotation code.

TEST_CASE("rotation: golden file of example 10 (follow_path) agrees with the frame's definition and the (v, a) form of omega") {
    const std::string root = SCRIPTMOTION_SOURCE_DIR;
    const auto rows = scriptmotion::test::csv_numbers(scriptmotion::test::read_file(root + "/tests/golden/10_follow_path_helix.csv"));
    REQUIRE(rows.size() == 41);
    const Vec3 up{0, 0, 1}, forward{1, 0, 0}, body_up{0, 0, 1};
    double worst_frame = 0, worst_omega = 0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& r = rows[i];
        const Vec3 v{r[4], r[5], r[6]}, a{r[7], r[8], r[9]}, w{r[14], r[15], r[16]};
        const Quat q{r[10], r[11], r[12], r[13]};
        CHECK(std::abs(norm(q) - 1) <= 1e-15);
        if (i > 0) CHECK(dot(q, Quat{rows[i - 1][10], rows[i - 1][11], rows[i - 1][12], rows[i - 1][13]}) > 0);
        if (norm(v) == 0) continue;  // at rest at both ends
        const Vec3 tangent = unit(v);
        worst_frame = std::max({worst_frame, norm(rotate(q, forward) - tangent),
                                norm(rotate(q, body_up) - unit(up - tangent * dot(up, tangent)))});
        // The follow_path rates: omega = [v x a + (u.v)(u.(v x a)) v / |u x v|^2] / |v|^2, from the linear columns only.
        const Vec3 va = cross(v, a), uv = cross(up, v);
        const Vec3 expected = (va + v * (dot(up, v) * dot(up, va) / dot(uv, uv))) / dot(v, v);
        worst_omega = std::max(worst_omega, norm(w - expected) / std::max(1.0, norm(expected)));
    }
    MESSAGE("example 10 golden: frame to " << worst_frame << ", omega against the (v, a) form to " << worst_omega);
    CHECK(worst_frame < 1e-14);
    CHECK(worst_omega < 1e-13);
}

TEST_CASE("rotation: golden file of example 11 (through) hits its keys and its rates match finite differences") {
    const std::string root = SCRIPTMOTION_SOURCE_DIR;
    const auto rows = scriptmotion::test::csv_numbers(scriptmotion::test::read_file(root + "/tests/golden/11_rotation_through_keys.csv"));
    REQUIRE(rows.size() == 41);
    const Motion motion = build_motion(load_spec(root + "/specs/examples/11_rotation_through_keys.yaml"));
    // The golden orientations are the motion's (so finite differences of the motion check the golden rates).
    auto q = [&](double t) { return motion.at(t).orientation; };
    auto omega = [&](double t) { return motion.at(t).angular_velocity; };
    double worst_q = 0, worst_w = 0, worst_a = 0;
    for (std::size_t i = 1; i + 1 < rows.size(); ++i) {
        const auto& r = rows[i];
        const double t = r[0];
        const Quat golden_q{r[10], r[11], r[12], r[13]};
        const Vec3 golden_w{r[14], r[15], r[16]}, golden_a{r[17], r[18], r[19]};
        CHECK(dot(golden_q, Quat{rows[i - 1][10], rows[i - 1][11], rows[i - 1][12], rows[i - 1][13]}) > 0);
        worst_q = std::max(worst_q, rotation_angle(golden_q, q(t)));
        // Fourth-order central differences, h = 1e-3: truncation about 1e-12 here.
        const double h = 1e-3;
        auto d = [&](const std::function<Vec3(double)>& f) {
            return (f(t - 2 * h) - f(t - h) * 8.0 + f(t + h) * 8.0 - f(t + 2 * h)) / (12 * h);
        };
        const Quat q0 = q(t);  // omega = 2 q' q*, q' by the same stencil on sign-aligned samples
        auto c = [&](double y) { return aligned(q(y), q0); };
        const Quat dq = (c(t - 2 * h) + c(t - h) * -8.0 + c(t + h) * 8.0 + c(t + 2 * h) * -1.0) * (1 / (12 * h));
        worst_w = std::max(worst_w, norm((dq * conjugate(q0)).vec() * 2 - golden_w) / std::max(1.0, norm(golden_w)));
        // alpha is only C0 at the keys (its derivative jumps): the stencil must not straddle one there.
        const bool near_key = std::abs(t - 1.5) < 2 * h || std::abs(t - 3) < 2 * h || std::abs(t - 4) < 2 * h;
        if (!near_key) worst_a = std::max(worst_a, norm(d(omega) - golden_a) / std::max(1.0, norm(golden_a)));
    }
    const double key_times[] = {0, 1.5, 3, 4, 6};
    const Quat keys[] = {{1, 0, 0, 0},
                         {0.5, std::sqrt(0.75), 0, 0},
                         {std::cos(75 * kDegree), 0, std::sin(75 * kDegree) / std::sqrt(2.0), std::sin(75 * kDegree) / std::sqrt(2.0)},
                         {0, 0, 0.6, 0.8},
                         {std::cos(45 * kDegree), 0, 0, -std::sin(45 * kDegree)}};
    double worst_key = 0;
    for (int k = 0; k < 5; ++k) worst_key = std::max(worst_key, rotation_angle(keys[k], q(key_times[k])));
    CHECK(norm(motion.at(0).angular_velocity - Vec3{0, 0, 1.5}) < 1e-14);
    MESSAGE("example 11 golden: q to " << worst_q << ", omega vs FD " << worst_w << ", alpha vs FD " << worst_a
                                       << "; keys hit to " << worst_key);
    CHECK(worst_q < 1e-15);
    CHECK(worst_w < 1e-9);
    CHECK(worst_a < 1e-9);
    CHECK(worst_key < 1e-12);
}
