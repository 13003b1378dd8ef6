// Interpolating forms: path.through (open and closed), closed B-splines, timing.through,
// keys and timing.repeat. Curves are compared with scipy reference values
// (tests/reference/interpolation_reference.txt, written by interpolation_reference.py beside
// it); continuity, key hits and the repeat rule are checked directly; every error rule of
// these forms is pinned with its message.

#include "test_support.hpp"

#include "curve/cubic_interpolation.hpp"
#include "curve/path_builder.hpp"
#include "timing/timing_builder.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

// ---------------------------------------------------------------------------------------------
// The reference file.

struct ReferenceCase {
    std::string name;
    std::string yaml;
    std::vector<std::vector<double>> path;    // u, C, C', C''
    std::vector<std::vector<double>> timing;  // t, s, s', s''
    std::vector<std::vector<double>> motion;  // t, r, v, s
};

std::vector<ReferenceCase> load_reference() {
    const std::string file = std::string(SCRIPTMOTION_SOURCE_DIR) + "/tests/reference/interpolation_reference.txt";
    std::ifstream in(file);
    REQUIRE_MESSAGE(in.good(), "missing " << file << ": regenerate it with tests/reference/interpolation_reference.py");
    std::vector<ReferenceCase> cases;
    std::string line;
    auto rows = [&](std::size_t count, std::size_t width) {
        std::vector<std::vector<double>> out;
        for (std::size_t i = 0; i < count && std::getline(in, line); ++i) {
            std::istringstream fields(line);
            std::vector<double> row;
            std::string field;
            while (fields >> field) row.push_back(std::stod(field));
            REQUIRE(row.size() == width);
            out.push_back(row);
        }
        return out;
    };
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream words(line);
        std::string word;
        std::size_t count = 0;
        words >> word >> count;
        if (word == "case") {
            cases.push_back({});
            cases.back().name = line.substr(5);
        } else if (word == "spec") {
            for (std::size_t i = 0; i < count && std::getline(in, line); ++i) cases.back().yaml += line + "\n";
        } else if (word == "path_samples") {
            cases.back().path = rows(count, 10);
        } else if (word == "timing_samples") {
            cases.back().timing = rows(count, 4);
        } else if (word == "motion_samples") {
            cases.back().motion = rows(count, 8);
        } else {
            REQUIRE_MESSAGE(word == "end", "unexpected line in the reference file: " << line);
        }
    }
    REQUIRE(cases.size() > 20);
    return cases;
}

const std::vector<ReferenceCase>& reference() {
    static const std::vector<ReferenceCase> cases = load_reference();
    return cases;
}

// ---------------------------------------------------------------------------------------------
// Helpers.

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}
double magnitude(const std::array<double, 3>& a) { return std::hypot(a[0], a[1], a[2]); }
std::array<double, 3> arr(const Vec3& v) { return {v.x, v.y, v.z}; }
std::array<double, 3> scaled(const std::array<double, 3>& a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }

// C, dC/du, d2C/du2 of a piecewise path at its own parameter u (the piece on the right at a
// breakpoint, the last piece at the end).
std::array<std::array<double, 3>, 3> path_at(const PiecewisePolynomial<3>& path, double u) {
    std::size_t j = 0;
    while (j + 1 < path.pieces.size() && u >= path.pieces[j].end) ++j;
    const auto& piece = path.pieces[j];
    const double h = piece.end - piece.begin;
    const auto jet = piece.jet((u - piece.begin) / h);
    return {jet.value, scaled(jet.d1, 1 / h), scaled(jet.d2, 1 / (h * h))};
}

// The largest |row[first..first+2]| over rows: the scale of one 3-vector column.
double column_scale(const std::vector<std::vector<double>>& rows, std::size_t first) {
    double largest = 0;
    for (const auto& r : rows) largest = std::max(largest, std::hypot(r[first], r[first + 1], r[first + 2]));
    return largest;
}

// Scales of C, C' and C'' over the samples (a straight line has C'' = 0: then that of C').
std::array<double, 3> path_scales(const std::vector<std::vector<double>>& rows) {
    std::array<double, 3> scale{column_scale(rows, 1), column_scale(rows, 4), column_scale(rows, 7)};
    if (scale[2] == 0) scale[2] = scale[1];
    return scale;
}

std::string spec_text(const std::vector<std::string>& lines) {
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    return out;
}

bool has_warning(const Motion& motion, const std::string& text) {
    for (const auto& w : motion.warnings()) {
        if (w.format().find(text) != std::string::npos) return true;
    }
    return false;
}

std::string all_warnings(const Motion& motion) {
    std::string out;
    for (const auto& w : motion.warnings()) out += w.format() + "\n";
    return out;
}

unsigned test_seed() {
    const char* text = std::getenv("SCRIPTMOTION_SEED");
    return text ? static_cast<unsigned>(std::strtoul(text, nullptr, 10)) : 20260314u;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The interpolation kernel on its own.

TEST_CASE("cubic interpolation: reproduces a cubic exactly with clamped ends, a line with natural ends") {
    // y = x^3 - 2x with its exact end slopes: the clamped spline is y itself.
    const std::vector<double> x{-1, -0.2, 0.5, 1.7, 3};
    std::vector<double> y;
    for (double v : x) y.push_back(v * v * v - 2 * v);
    CubicEnds ends;
    ends.start = {true, 3 * 1 - 2.0};
    ends.end = {true, 3 * 9 - 2.0};
    const auto m = cubic_slopes(x, y, ends);
    for (std::size_t i = 0; i < x.size(); ++i) CHECK(m[i] == doctest::Approx(3 * x[i] * x[i] - 2).epsilon(1e-14));
    // Collinear data: the natural spline is the line (slope 2 everywhere).
    const auto line = cubic_slopes(x, {-2, -0.4, 1, 3.4, 6}, CubicEnds{});
    for (double slope : line) CHECK(slope == doctest::Approx(2).epsilon(1e-14));
    // Periodic data sampled from sin on a full period: slopes near cos, and m_0 = m_n.
    std::vector<double> px, py;
    for (int i = 0; i <= 12; ++i) {
        px.push_back(2 * std::numbers::pi * i / 12 + (i % 3 == 1 ? 0.1 : 0));
        py.push_back(std::sin(px.back()));
    }
    py.back() = py.front();
    CubicEnds periodic;
    periodic.periodic = true;
    const auto pm = cubic_slopes(px, py, periodic);
    CHECK(pm.front() == pm.back());
    for (std::size_t i = 0; i < px.size(); ++i) CHECK(std::abs(pm[i] - std::cos(px[i])) < 2e-3);
}

// ---------------------------------------------------------------------------------------------
// Against scipy.

TEST_CASE("interpolation: path.through and closed B-splines match scipy to 1e-12 relative") {
    double worst = 0;
    int cases = 0;
    for (const auto& c : reference()) {
        if (c.path.empty()) continue;
        INFO(c.name);
        const Motion motion = motion_from_yaml(c.yaml, c.name + ".yaml");
        const auto& path = motion.arc_length().path();
        const auto scale = path_scales(c.path);
        for (const auto& row : c.path) {
            const auto got = path_at(path, row[0]);
            for (int k = 0; k < 3; ++k) {
                const std::array<double, 3> want{row[1 + 3 * k], row[2 + 3 * k], row[3 + 3 * k]};
                const double error = distance(got[k], want) / scale[k];
                worst = std::max(worst, error);
                CHECK_MESSAGE(error <= 1e-12, "u = " << row[0] << ", derivative " << k << ": error " << error);
            }
        }
        ++cases;
    }
    MESSAGE(cases << " paths against scipy: worst relative error of C, C', C'' " << worst);
    CHECK(cases >= 14);
}

TEST_CASE("interpolation: timing.through matches scipy's CubicSpline to 1e-12 relative") {
    double worst = 0;
    int cases = 0;
    for (const auto& c : reference()) {
        if (c.timing.empty()) continue;
        INFO(c.name);
        const Motion motion = motion_from_yaml(c.yaml, c.name + ".yaml");
        double scale[3] = {0, 0, 0};
        for (const auto& row : c.timing) {
            for (int k = 0; k < 3; ++k) scale[k] = std::max(scale[k], std::abs(row[1 + k]));
        }
        TimingHint hint;
        for (const auto& row : c.timing) {
            const TimingJet jet = motion.timing().at(row[0], hint);
            const double got[3] = {jet.distance, jet.speed, jet.acceleration};
            for (int k = 0; k < 3; ++k) {
                const double error = std::abs(got[k] - row[1 + k]) / std::max(scale[k], 1e-300);
                worst = std::max(worst, error);
                CHECK_MESSAGE(error <= 1e-12, "t = " << row[0] << ", derivative " << k << ": " << got[k] << " against "
                                                     << row[1 + k]);
            }
        }
        ++cases;
    }
    MESSAGE(cases << " timings against scipy: worst relative error of s, s', s'' " << worst);
    CHECK(cases >= 9);
}

TEST_CASE("interpolation: keys match an independent scipy + quad computation of the whole motion") {
    double worst_position = 0, worst_velocity = 0, worst_distance = 0;
    int cases = 0;
    for (const auto& c : reference()) {
        if (c.motion.empty()) continue;
        INFO(c.name);
        const Motion motion = motion_from_yaml(c.yaml, c.name + ".yaml");
        const double length = motion.path_length();
        CHECK(std::abs(length - c.motion.back()[7]) <= 1e-13 * length);
        const double speed_scale = column_scale(c.motion, 4);
        for (const auto& row : c.motion) {
            const State state = motion.at(row[0]);
            const double dp = distance(arr(state.position), {row[1], row[2], row[3]}) / length;
            const double dv = distance(arr(state.velocity), {row[4], row[5], row[6]}) / speed_scale;
            const double ds = std::abs(state.distance - row[7]) / length;
            worst_position = std::max(worst_position, dp);
            worst_velocity = std::max(worst_velocity, dv);
            worst_distance = std::max(worst_distance, ds);
            CHECK_MESSAGE(dp <= 1e-12, "t = " << row[0]);
            CHECK_MESSAGE(dv <= 1e-12, "t = " << row[0]);
            CHECK_MESSAGE(ds <= 1e-12, "t = " << row[0]);
        }
        ++cases;
    }
    MESSAGE(cases << " keyed motions against scipy: worst relative errors: position " << worst_position
                  << ", velocity " << worst_velocity << ", s " << worst_distance);
    CHECK(cases >= 4);
}

// ---------------------------------------------------------------------------------------------
// Continuity and closure.

TEST_CASE("interpolation: through paths are C2 at every breakpoint and closed ones at their seam") {
    double worst = 0;
    for (const auto& c : reference()) {
        if (c.path.empty()) continue;
        INFO(c.name);
        const Motion motion = motion_from_yaml(c.yaml, c.name + ".yaml");
        const auto& pieces = motion.arc_length().path().pieces;
        const bool closed = c.yaml.find("closed: true") != std::string::npos;
        const int continuity = c.yaml.find("degree: 2") != std::string::npos ? 1 : 2;  // a quadratic is C1
        const auto scale = path_scales(c.path);
        for (std::size_t j = closed ? 0 : 1; j < pieces.size(); ++j) {
            const auto& left = pieces[(j + pieces.size() - 1) % pieces.size()];
            const auto& right = pieces[j];
            const double hl = left.end - left.begin, hr = right.end - right.begin;
            const auto a = left.jet(1), b = right.jet(0);
            const double errors[3] = {distance(a.value, b.value) / scale[0],
                                      distance(scaled(a.d1, 1 / hl), scaled(b.d1, 1 / hr)) / scale[1],
                                      distance(scaled(a.d2, 1 / (hl * hl)), scaled(b.d2, 1 / (hr * hr))) / scale[2]};
            for (int k = 0; k <= continuity; ++k) {
                worst = std::max(worst, errors[k]);
                CHECK_MESSAGE(errors[k] <= 1e-12, "join before piece " << j << ", derivative " << k);
            }
            if (closed && j == 0) CHECK(a.value == b.value);  // the loop closes exactly
        }
    }
    MESSAGE("worst relative jump of C, C', C'' at breakpoints and seams: " << worst);
}

TEST_CASE("interpolation: timing.through is C2 at its keys (left and right limits agree)") {
    for (const auto& c : reference()) {
        if (c.timing.empty()) continue;
        INFO(c.name);
        const Motion motion = motion_from_yaml(c.yaml, c.name + ".yaml");
        const auto& curve = motion.timing().curve();
        double scale[2] = {0, 0};
        for (const auto& row : c.timing) {
            scale[0] = std::max(scale[0], std::abs(row[2]));
            scale[1] = std::max(scale[1], std::abs(row[3]));
        }
        for (std::size_t j = 1; j < curve.pieces.size(); ++j) {
            const double t = curve.pieces[j].jet(0).value[0];
            TimingHint hint;
            const TimingJet left = motion.timing().at(t, hint, true);
            const TimingJet right = motion.timing().at(t, hint, false);
            CHECK(left.distance == right.distance);
            CHECK(std::abs(left.speed - right.speed) <= 1e-12 * scale[0]);
            CHECK(std::abs(left.acceleration - right.acceleration) <= 1e-12 * std::max(scale[1], 1e-300));
        }
    }
}

TEST_CASE("interpolation: a closed path's velocity and acceleration are continuous round the seam") {
    const Motion motion = motion_from_yaml(spec_text({
        "scriptmotion: 1",
        "path:",
        "  through: [[0, 0, 0], [2, 0, 0.5], [2.5, 1.5, 0], [0.5, 2, -0.3]]",
        "  closed: true",
        "timing:",
        "  through: [[0, 0], [1, 3], [2.5, 9], [4, 14]]",  // well past one lap (length ~7.8)
        "  start_speed: 2",
    }));
    const double length = motion.path_length();
    const auto& timing = motion.timing();
    // The time at which s crosses the seam (s = length), by bisection on the monotone s(t).
    double lo = 0, hi = 4;
    TimingHint th;
    for (int i = 0; i < 200; ++i) {
        const double mid = (lo + hi) / 2;
        (timing.at(mid, th).distance < length ? lo : hi) = mid;
    }
    const double seam = (lo + hi) / 2;
    const State before = motion.at(seam - 1e-7), after = motion.at(seam + 1e-7);
    const State at = motion.at(seam);
    CHECK(distance(arr(before.position), arr(after.position)) < 1e-5);
    CHECK(distance(arr(before.velocity), arr(after.velocity)) < 1e-5 * norm(at.velocity));
    CHECK(distance(arr(before.acceleration), arr(after.acceleration)) < 1e-4 * norm(at.acceleration));
    // Past the seam the body is back on the loop: s modulo the length.
    const State late = motion.at(4);
    CHECK(late.distance == doctest::Approx(14));
    ArcLengthHint ah;
    const auto where = motion.arc_length().locate(14 - length, ah);
    const auto p = motion.arc_length().path().pieces[where.piece].jet(where.x).value;
    CHECK(distance(arr(late.position), p) < 1e-12 * length);
}

// ---------------------------------------------------------------------------------------------
// Keys.

TEST_CASE("interpolation: keys are hit at their times to 1e-12 of the path length (seeded random key sets)") {
    const unsigned seed = test_seed();
    INFO("SCRIPTMOTION_SEED=" << seed);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1, 1), angle(0.2, 2.6), exponent(-1.5, 1.0), gap(-1, 0.5);
    double worst = 0;
    int sets = 0, skipped = 0, refused = 0;
    const char* parameterizations[] = {"centripetal", "chord", "uniform"};
    for (int trial = 0; trial < 120; ++trial) {
        const std::size_t n = 2 + static_cast<std::size_t>(trial % 12);
        std::vector<std::array<double, 3>> points{{0, 0, 0}};
        std::array<double, 3> dir{1, 0, 0};
        std::vector<double> times{unit(rng)};
        while (points.size() < n) {
            // A turn of 0.2 to 2.6 rad (sharp) and a step of 0.03 to 10 (uneven).
            std::array<double, 3> turn{unit(rng), unit(rng), unit(rng)};
            const double along = turn[0] * dir[0] + turn[1] * dir[1] + turn[2] * dir[2];
            for (int i = 0; i < 3; ++i) turn[i] -= along * dir[i];
            const double tn = magnitude(turn);
            const double a = angle(rng), step = std::pow(10.0, exponent(rng));
            for (int i = 0; i < 3; ++i) dir[i] = std::cos(a) * dir[i] + std::sin(a) * turn[i] / tn;
            const auto& last = points.back();
            points.push_back({last[0] + step * dir[0], last[1] + step * dir[1], last[2] + step * dir[2]});
            // Times unrelated to the distances (every fifth set) make s(t) overshoot often: a
            // refusal, counted apart. Otherwise the speed varies 4:1 from key to key.
            times.push_back(times.back() + (trial % 5 == 4 ? std::pow(10.0, gap(rng)) : step / std::pow(2.0, unit(rng))));
        }
        std::vector<std::string> lines{"scriptmotion: 1", "keys:"};
        for (std::size_t i = 0; i < n; ++i) {
            lines.push_back("  - {t: " + number_text(times[i]) + ", p: [" + number_text(points[i][0]) + ", " +
                            number_text(points[i][1]) + ", " + number_text(points[i][2]) + "]}");
        }
        lines.push_back(std::string("parameterization: ") + parameterizations[trial % 3]);
        if (trial % 2 == 0) lines.push_back("start_speed: 0");
        if (trial % 4 < 2) lines.push_back("end_speed: 0");
        Motion motion;
        try {
            motion = motion_from_yaml(spec_text(lines));
        } catch (const SpecError& e) {
            // A natural spline through very uneven keys may overshoot an end of the path or form
            // a cusp: a correct refusal, not a miss. Such sets do not count.
            const std::string why = e.what();
            CHECK_MESSAGE((why.find("leaves the path") != std::string::npos || why.find("cusp") != std::string::npos),
                          why);
            ++refused;
            continue;
        }
        ++sets;
        SampleHint hint;
        for (std::size_t i = 0; i < n; ++i) {
            const State state = motion.at(times[i], hint);
            const double error = distance(arr(state.position), points[i]) / motion.path_length();
            worst = std::max(worst, error);
            CHECK_MESSAGE(error <= 1e-12, "trial " << trial << ", key " << i);
        }
        // Out of order too (no warm start).
        for (std::size_t i = n; i-- > 0;) {
            CHECK(distance(arr(motion.at(times[i]).position), points[i]) <= 1e-12 * motion.path_length());
        }
        CHECK(motion.start_time() == times.front());
        CHECK(motion.end_time() == times.back());
        if (trial % 2 == 0) CHECK(std::abs(motion.at(times.front()).speed()) <= 1e-12 * motion.path_length());
    }
    MESSAGE(sets << " random key sets (" << refused << " refused, " << skipped
                 << " skipped): worst |r(t_i) - p_i| / path length = " << worst);
    CHECK(sets >= 45);
}

TEST_CASE("interpolation: keys with start and end speed 0 start and stop at rest") {
    const Motion motion = motion_from_yaml(spec_text({
        "scriptmotion: 1",
        "keys:",
        "  - {t: 0.0, p: [0, 0, 0]}",
        "  - {t: 1.0, p: [1, 2, 0]}",
        "  - {t: 2.5, p: [3, 3, 1]}",
        "  - {t: 4.0, p: [4, 1, 2]}",
        "start_speed: 0",
        "end_speed: 0",
    }));
    CHECK(motion.warnings().empty());
    const double scale = motion.path_length() / 4;
    CHECK(motion.at(0).speed() <= 1e-15 * scale);
    CHECK(motion.at(4).speed() <= 1e-15 * scale);
    CHECK(motion.at(0).position == Vec3{0, 0, 0});
    CHECK(motion.at(4).position == Vec3{4, 1, 2});
    CHECK(motion.at(2.5).position == Vec3{3, 3, 1});
}

// ---------------------------------------------------------------------------------------------
// Repeat.

TEST_CASE("interpolation: repeat follows the cycle rule s(t + kD) = s(t) + k (s_end - s_start)") {
    struct Case {
        const char* name;
        std::vector<std::string> lines;
    };
    const std::vector<Case> cases{
        {"constant speed round a closed loop",
         {"scriptmotion: 1", "path:", "  through: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]", "  closed: true",
          "timing:", "  constant_speed: {start: 0.5, duration: 0.02}", "  repeat: 500"}},
        {"through keys out and back on an open path",
         {"scriptmotion: 1", "path:", "  through: [[0, 0, 0], [1, 1, 0], [2, 0, 1]]", "timing:",
          "  through: [[0, 0], [1, 1], [2, 0]]", "  distance: fraction", "  start_speed: 0",
          "  end_speed: 0", "  repeat: 7"}},
        {"a velocity B-spline a lap and a half round a closed B-spline",
         {"scriptmotion: 1", "path:", "  bspline:", "    closed: true",
          "    points: [[0, 0, 0], [2, 0, 0], [3, 1, 0.5], [2, 2, 0], [0, 2, 0.2]]", "timing:", "  bspline:",
          "    points: [[-1, 0], [0, 0.2], [1, 1.1], [2, 1.5]]", "  distance: fraction", "  repeat: 12"}},
    };
    for (const auto& c : cases) {
        INFO(c.name);
        const Motion motion = motion_from_yaml(spec_text(c.lines));
        const int repeat = motion.timing().repeat();
        const auto& curve = motion.timing().curve();
        const auto first = curve.pieces.front().jet(0).value, last = curve.pieces.back().jet(1).value;
        const double duration = last[0] - first[0], advance = last[1] - first[1];
        CHECK(motion.start_time() == first[0]);
        CHECK(motion.end_time() == doctest::Approx(first[0] + repeat * duration).epsilon(1e-15));
        std::mt19937_64 rng(7);
        std::uniform_real_distribution<double> within(0, 1);
        const double L = motion.path_length();
        for (int trial = 0; trial < 50; ++trial) {
            const double t = first[0] + duration * within(rng);
            const int k = static_cast<int>(within(rng) * repeat);
            TimingHint h0, h1;
            const TimingJet once = motion.timing().at(t, h0);
            const TimingJet later = motion.timing().at(t + k * duration, h1);
            CHECK(std::abs(later.distance - (once.distance + k * advance)) <= 1e-12 * L * (1 + k));
            CHECK(std::abs(later.speed - once.speed) <= 1e-9 * (L / duration));
            const State a = motion.at(t), b = motion.at(t + k * duration);
            if (std::abs(std::fmod(k * advance / L, 1.0)) < 1e-12 || advance == 0) {
                CHECK(distance(arr(a.position), arr(b.position)) <= 1e-12 * L * (1 + k));
            }
        }
    }
}

TEST_CASE("interpolation: a repeated constant-speed lap has continuous velocity and acceleration at every joint") {
    // Sampled output, as a user sees it: across each joint the change of v and a over a step
    // is no larger than anywhere inside a lap. Then the same test must catch the jump of an
    // ease-in-out lap, whose acceleration flips sign at the joint.
    auto joint_jumps = [](const std::string& timing) {
        const Motion motion = motion_from_yaml(spec_text({"scriptmotion: 1", "path:",
                                                          "  through: [[0, 0, 0], [1, 0, 0.2], [1.2, 1, 0], [0, 0.8, 0]]",
                                                          "  closed: true", "timing:", timing, "  repeat: 300"}));
        const double duration = 0.02, dt = duration / 2000;
        Sampler sampler(motion);
        double inside_v = 0, inside_a = 0, joint_v = 0, joint_a = 0;
        State previous = sampler.next(0);
        const std::size_t n = static_cast<std::size_t>(std::llround(motion.end_time() / dt));
        for (std::size_t k = 1; k <= n; ++k) {
            const double t = std::min(motion.end_time(), static_cast<double>(k) * dt);
            const State state = sampler.next(t);
            const double dv = distance(arr(state.velocity), arr(previous.velocity));
            const double da = distance(arr(state.acceleration), arr(previous.acceleration));
            const bool across = k % 2000 == 0 || k % 2000 == 1;  // the steps ending and starting at a joint
            (across ? joint_v : inside_v) = std::max(across ? joint_v : inside_v, dv);
            (across ? joint_a : inside_a) = std::max(across ? joint_a : inside_a, da);
            previous = state;
        }
        return std::array<double, 4>{joint_v, inside_v, joint_a, inside_a};
    };
    const auto smooth = joint_jumps("  constant_speed: {duration: 0.02}");
    MESSAGE("constant speed, 300 laps: largest step change of v at joints " << smooth[0] << " (inside " << smooth[1]
                                                                             << "), of a " << smooth[2] << " (inside "
                                                                             << smooth[3] << ")");
    CHECK(smooth[0] <= 1.01 * smooth[1]);
    CHECK(smooth[2] <= 1.01 * smooth[3]);
    const auto jumpy = joint_jumps("  ease_in_out: {duration: 0.02}");
    CHECK(jumpy[2] > 10 * jumpy[3]);
}

TEST_CASE("interpolation: repeat warns where the velocity or acceleration jumps at the joint") {
    const std::string loop = "  through: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]\n  closed: true\n";
    const Motion smooth = motion_from_yaml("scriptmotion: 1\npath:\n" + loop +
                                           "timing:\n  constant_speed: {duration: 2}\n  repeat: 3\n");
    CHECK(smooth.warnings().empty());
    const Motion ease = motion_from_yaml("scriptmotion: 1\npath:\n" + loop +
                                         "timing:\n  ease_in_out: {duration: 2}\n  repeat: 3\n");
    REQUIRE(ease.warnings().size() == 1);
    const double L = ease.path_length();
    CHECK(ease.warnings()[0].format() ==
          "test.yaml:7:11: warning: timing.repeat: the cycles do not join smoothly: where one ends and the next "
          "starts, the acceleration d2s/dt2 jumps from " +
              number_text(-6 * L / 4) + " to " + number_text(6 * L / 4) +
              " (give the timing the same speed and acceleration at both ends)");
    const Motion through = motion_from_yaml("scriptmotion: 1\npath:\n" + loop +
                                            "timing:\n  through: [[0, 0], [1, 2], [2, 4]]\n  start_speed: 1\n"
                                            "  end_speed: 2.5\n  repeat: 2\n");
    INFO(all_warnings(through));
    CHECK(has_warning(through, "test.yaml:9:11: warning: timing.repeat: the cycles do not join smoothly: where one ends "
                               "and the next starts, the speed ds/dt jumps from 2.5 to 1 and the acceleration d2s/dt2 "
                               "jumps from "));
}

// ---------------------------------------------------------------------------------------------
// Errors and warnings, verbatim.

TEST_CASE("interpolation: path.through errors") {
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec_text({"scriptmotion: 1", "path:", "  through: [[0, 0, 0], [1, 2, 0], [1, 2, 0], [3, 3, 3]]",
                                                     "timing:", "  constant_speed: {duration: 1}"})),
                         "test.yaml:3:35: error: path.through[2]: point 2 equals point 1 [1, 2, 0]: consecutive points must differ",
                         SpecError);
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec_text({"scriptmotion: 1", "path:", "  through: [[0, 0, 0]]", "timing:",
                                                     "  constant_speed: {duration: 1}"})),
                         "test.yaml:3:12: error: path.through: a path through points needs at least 2 points, found 1",
                         SpecError);
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec_text({"scriptmotion: 1", "path:", "  through: [[0, 0, 0], [1, 0, 0]]",
                                                     "  closed: true", "timing:", "  constant_speed: {duration: 1}"})),
                         "test.yaml:3:12: error: path.through: a closed path through points needs at least 3 points, found 2",
                         SpecError);
    CHECK_THROWS_WITH_AS(
        motion_from_yaml(spec_text({"scriptmotion: 1", "path:", "  through: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 0, 0]]",
                                    "  closed: true", "timing:", "  constant_speed: {duration: 1}"})),
        "test.yaml:3:46: error: path.through[3]: the last point equals the first [0, 0, 0]: a closed path returns to its "
        "first point by itself, so do not repeat it at the end",
        SpecError);
}

TEST_CASE("interpolation: closed B-spline errors") {
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec_text({"scriptmotion: 1", "path:", "  bspline:", "    closed: true",
                                                     "    points: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]",
                                                     "    knots: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10]", "timing:",
                                                     "  constant_speed: {duration: 1}"})),
                         "test.yaml:6:12: error: path.bspline.knots: 'knots' is not allowed on a closed B-spline: its knots are uniform",
                         SpecError);
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec_text({"scriptmotion: 1", "path:", "  bspline:", "    closed: true",
                                                     "    points: [[0, 0, 0], [1, 0, 0]]", "timing:",
                                                     "  constant_speed: {duration: 1}"})),
                         "test.yaml:5:13: error: path.bspline.points: a closed B-spline needs at least 3 control points, found 2",
                         SpecError);
}

TEST_CASE("interpolation: timing.through errors and warnings") {
    const std::string path = "path:\n  through: [[0, 0, 0], [4, 0, 0]]\n";  // length 4
    auto spec = [&](const std::string& timing) { return "scriptmotion: 1\n" + path + "timing:\n" + timing; };
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec("  through: [[0, 0]]\n")),
                         "test.yaml:5:12: error: timing.through: expected at least 2 (t, s) keys, found 1", SpecError);
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec("  through: [[0, 0], [1, 1], [1, 2]]\n")),
                         "test.yaml:5:29: error: timing.through[2]: t = 1 must be greater than the previous key's t = 1 "
                         "(key times must increase strictly)",
                         SpecError);
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec("  through: [[0, 0], [1, 1], [0.5, 2]]\n")),
                         "test.yaml:5:29: error: timing.through[2]: t = 0.5 must be greater than the previous key's t = 1 "
                         "(key times must increase strictly)",
                         SpecError);
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec("  through: [[0, 0], [1, 5]]\n")),
                         "test.yaml:5:21: error: timing.through[1]: s = 5 is outside the path: expected s within [0, 4] "
                         "(the path's length)",
                         SpecError);
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec("  through: [[0, 0], [1, 1.2]]\n  distance: fraction\n")),
                         "test.yaml:5:21: error: timing.through[1]: s = 1.2 is outside the path: expected s within [0, 1] "
                         "(distance: fraction)",
                         SpecError);
    // Between keys: s overshoots the end of the path. Exactly where, by the extremum of the cubic.
    try {
        motion_from_yaml(spec("  through: [[0, 0], [1, 1], [2, 2], [10, 4]]\n"));
        FAIL("an overshoot past the path's end must be refused");
    } catch (const SpecError& e) {
        const std::string text = e.what();
        CHECK(text.rfind("test.yaml:5:29: error: timing.through[2]: s = 4.", 0) == 0);
        CHECK(text.find(", between keys 2 and 3, leaves the path, whose length is 4 (s must stay within [0, length])") !=
              std::string::npos);
        // The reported s is the cubic's maximum: s'(t*) = 0 there, and s(t*) > 4.
        const double s_max = std::stod(text.substr(text.find("s = ") + 4));
        CHECK(s_max > 4);
    }
    // The same overshoot on a closed path is fine: s goes round.
    CHECK_NOTHROW(motion_from_yaml("scriptmotion: 1\npath:\n  through: [[0, 0, 0], [4, 0, 0], [2, 3, 0]]\n"
                                   "  closed: true\ntiming:\n  through: [[0, 0], [1, 1], [2, 2], [10, 30]]\n"));
    // s(t) that runs backwards: a warning, at the piece where it starts (the cubic peaks
    // just before the key at t = 1, s = 3).
    const Motion back = motion_from_yaml(spec("  through: [[0, 0], [1, 3], [2, 1], [3, 4]]\n"));
    REQUIRE(back.warnings().size() == 1);
    const std::string warning = back.warnings()[0].format();
    CHECK(warning.rfind("test.yaml:5:13: warning: timing.through[0]: s(t) decreases from t = ", 0) == 0);
    CHECK(warning.find(" (between keys 0 and 1): the body reverses along the path") != std::string::npos);
    // The reported time is where s turns back: ds/dt = 0 there, negative just after.
    const double from = std::stod(warning.substr(warning.find("from t = ") + 9));
    CHECK(from > 0.5);
    CHECK(from < 1);
    TimingHint hint;
    CHECK(std::abs(back.timing().at(from, hint).speed) < 1e-9);
    CHECK(back.timing().at(from + 1e-6, hint).speed < 0);
    CHECK(back.timing().at(from - 1e-6, hint).speed > 0);
}

TEST_CASE("interpolation: repeat on an open path must return to its start") {
    CHECK_THROWS_WITH_AS(
        motion_from_yaml(spec_text({"scriptmotion: 1", "path:", "  through: [[0, 0, 0], [4, 0, 0]]", "timing:",
                                    "  constant_speed: {duration: 1}", "  repeat: 3"})),
        "test.yaml:6:11: error: timing.repeat: repeat on an open path needs a cycle that ends where it starts "
        "(s_end = s_start), but s goes from 0 to 4: make the timing go out and back, or close the path",
        SpecError);
    // Out and back is fine (and reverses: a warning).
    const Motion ok = motion_from_yaml(spec_text({"scriptmotion: 1", "path:", "  through: [[0, 0, 0], [4, 0, 0]]",
                                                  "timing:", "  through: [[0, 0], [1, 4], [2, 0]]", "  start_speed: 0",
                                                  "  end_speed: 0", "  repeat: 3"}));
    CHECK(ok.end_time() == 6);
    CHECK(has_warning(ok, "the body reverses along the path"));
    CHECK_FALSE(has_warning(ok, "the speed ds/dt jumps"));
}

TEST_CASE("interpolation: keys errors") {
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec_text({"scriptmotion: 1", "keys:", "  - {t: 0, p: [0, 0, 0]}"})),
                         "test.yaml:3:3: error: keys: expected at least 2 keys, found 1", SpecError);
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec_text({"scriptmotion: 1", "keys: []"})),
                         "test.yaml:2:7: error: keys: expected at least 2 keys, found 0", SpecError);
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec_text({"scriptmotion: 1", "keys:", "  - {t: 0, p: [0, 0, 0]}",
                                                     "  - {t: 1, p: [1, 0, 0]}", "  - {t: 1, p: [2, 1, 0]}"})),
                         "test.yaml:5:9: error: keys[2].t: t = 1 must be greater than the previous key's t = 1 "
                         "(key times must increase strictly)",
                         SpecError);
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec_text({"scriptmotion: 1", "keys:", "  - {t: 0, p: [0, 0, 0]}",
                                                     "  - {t: 1, p: [0, 0, 0]}", "  - {t: 2, p: [2, 1, 0]}"})),
                         "test.yaml:4:15: error: keys[1].p: p = [0, 0, 0] is also the previous key's position: a body "
                         "cannot stop in place on a C2 arc-length path without a zero-speed timing; remove one of the "
                         "two keys, or use path + timing with a timing whose speed is zero there",
                         SpecError);
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec_text({"scriptmotion: 1", "keys:", "  - {t: 0, p: [0, 0, 0], q: [1, 0, 0, 0]}",
                                                     "  - {t: 1, p: [1, 0, 0]}", "  - {t: 2, p: [2, 1, 0], q: [1, 0, 0, 0]}"})),
                         "test.yaml:4:5: error: keys[1]: key 1 has no orientation but key 0 has one: give 'q' (or "
                         "'axis' + 'angle_deg') on every key or on none",
                         SpecError);
    CHECK_THROWS_WITH_AS(motion_from_yaml(spec_text({"scriptmotion: 1", "keys:",
                                                     "  - {t: 0, p: [0, 0, 0], axis: [0, 0, 1], angle_deg: 0}",
                                                     "  - {t: 1, p: [1, 0, 0], q: [1, 0, 0, 0]}", "rotation:",
                                                     "  fixed: [1, 0, 0, 0]"})),
                         "test.yaml:6:3: error: rotation: the keys already give the orientations: remove the "
                         "'rotation' section or the keys' orientations",
                         SpecError);
    // s(t) through (t_i, S(u_i)) overshoots the path's end between the last two keys.
    try {
        motion_from_yaml(spec_text({"scriptmotion: 1", "keys:", "  - {t: 0, p: [0, 0, 0]}", "  - {t: 1, p: [1, 0, 0]}",
                                    "  - {t: 2, p: [2, 0, 0]}", "  - {t: 10, p: [3, 0, 0]}"}));
        FAIL("an overshoot past the last key must be refused");
    } catch (const SpecError& e) {
        const std::string text = e.what();
        CHECK(text.rfind("test.yaml:5:5: error: keys[2]: s = 3.", 0) == 0);
        CHECK(text.find(", between keys 2 and 3, leaves the path, whose length is 3 (s must stay within [0, length])") !=
              std::string::npos);
    }
}

TEST_CASE("interpolation: keys that reverse along the path are a warning naming the keys") {
    // Fast, then 0.1 in 3 time units, then fast again: the natural cubic s(t) overshoots
    // key 2 and comes back (staying on the path).
    const Motion motion = motion_from_yaml(spec_text({"scriptmotion: 1", "keys:", "  - {t: 0, p: [0, 0, 0]}",
                                                      "  - {t: 1, p: [5, 0, 0]}", "  - {t: 4, p: [5.1, 0.1, 0]}",
                                                      "  - {t: 5, p: [10, 0, 0]}"}));
    INFO(all_warnings(motion));
    CHECK(has_warning(motion, "test.yaml:4:5: warning: keys[1]: s(t) decreases from t = "));
    CHECK(has_warning(motion, " (between keys 1 and 2): the body reverses along the path"));
}
