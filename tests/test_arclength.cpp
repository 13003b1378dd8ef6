// Arc length S(u) and its inverse U(s) against closed forms and an independent long-double
// Gauss-Legendre quadrature (test_support.hpp).

#include "curve/arclength_layout.hpp"
#include "curve/double_double.hpp"
#include "test_support.hpp"

#include <scriptmotion/curve/arclength.hpp>
#include <scriptmotion/curve/bspline.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cstring>
#include <random>
#include <thread>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

BSpline<3> clamped(std::vector<std::array<double, 3>> points) {
    BSpline<3> spline;
    spline.degree = 3;
    spline.knots = clamped_uniform_knots(points.size(), 3);
    spline.points = std::move(points);
    return spline;
}

// A random walk of control points: steps of length 0.5 to 1.5, turning by less than 90 degrees.
BSpline<3> random_path(std::size_t count, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1, 1), step(0.5, 1.5);
    std::vector<std::array<double, 3>> points{{0, 0, 0}};
    std::array<double, 3> direction{1, 0, 0};
    while (points.size() < count) {
        std::array<double, 3> turn{direction[0] + 0.8 * unit(rng), direction[1] + 0.8 * unit(rng), direction[2] + 0.8 * unit(rng)};
        const double n = std::sqrt(turn[0] * turn[0] + turn[1] * turn[1] + turn[2] * turn[2]);
        const double h = step(rng);
        for (int i = 0; i < 3; ++i) direction[static_cast<std::size_t>(i)] = turn[static_cast<std::size_t>(i)] / n;
        const auto& last = points.back();
        points.push_back({last[0] + h * direction[0], last[1] + h * direction[1], last[2] + h * direction[2]});
    }
    return clamped(points);
}

// max |S(U(s)) - s| / L over n arc lengths, S by the reference quadrature; in order or shuffled.
double inversion_error(const ArcLength& arc, int n, bool shuffled) {
    std::vector<double> targets;
    for (int i = 0; i <= n; ++i) targets.push_back(arc.length() * i / n);
    if (shuffled) std::shuffle(targets.begin(), targets.end(), std::mt19937_64(7));
    const ReferenceArcLength reference_arc_length(arc.path());
    ArcLengthHint hint;
    double worst = 0;
    for (double s : targets) {
        const PathLocation where = arc.locate(s, hint);
        const long double reference = reference_arc_length(where.piece, where.x);
        worst = std::max(worst, static_cast<double>(std::fabs(reference - s)) / arc.length());
    }
    return worst;
}

}  // namespace

TEST_CASE("arc length: a straight line has its exact length and uniform inverse") {
    // Unevenly spaced collinear control points: the parameterisation is not uniform in u,
    // but the arc length is |P3 - P0| and U(s) must place the point at distance s.
    const ArcLength arc(to_piecewise(clamped({{0, 0, 0}, {0.2, 0.4, 0.4}, {2.4, 4.8, 4.8}, {3, 6, 6}})));
    CHECK(arc.length() == doctest::Approx(9.0).epsilon(1e-15));
    ArcLengthHint hint;
    for (int i = 0; i <= 100; ++i) {
        const double s = 9.0 * i / 100;
        const auto where = arc.locate(s, hint);
        const auto p = arc.path().pieces[where.piece].jet(where.x).value;
        CHECK(std::abs(p[0] - s / 3) < 1e-14 * 9);
        CHECK(std::abs(p[1] - 2 * s / 3) < 1e-14 * 9);
    }
}

TEST_CASE("arc length: a parabola matches the closed form") {
    // Degree-elevated quadratic Bezier of y = x^2 on [0, 1]: length sqrt(5)/2 + asinh(2)/4.
    const ArcLength arc(to_piecewise(clamped({{0, 0, 0}, {1.0 / 3, 0, 0}, {2.0 / 3, 1.0 / 3, 0}, {1, 1, 0}})));
    const double exact = std::sqrt(5.0) / 2 + std::asinh(2.0) / 4;
    CHECK(std::abs(arc.length() - exact) <= 2e-16 * exact);
    // The point at half the length: x solves x sqrt(1+4x^2)/2 + asinh(2x)/4 = exact/2.
    ArcLengthHint hint;
    const auto where = arc.locate(exact / 2, hint);
    const double x = arc.path().pieces[where.piece].jet(where.x).value[0];
    const double s_of_x = x * std::sqrt(1 + 4 * x * x) / 2 + std::asinh(2 * x) / 4;
    CHECK(std::abs(s_of_x - exact / 2) <= 1e-15 * exact);
}

TEST_CASE("arc length: inversion is exact to 1e-14 of the length on a 200-point path") {
    const ArcLength arc(to_piecewise(random_path(200, 42)));
    const long double total = ReferenceArcLength(arc.path()).total();
    const double total_error = static_cast<double>(std::fabs(total - arc.length()) / total);
    const double in_order = inversion_error(arc, 20000, false);
    const double shuffled = inversion_error(arc, 5000, true);
    const ArcLengthCounts counts = arc_length_counts(arc);
    MESSAGE("200-point path: length " << arc.length() << ", " << counts.panels << " panels, " << counts.segments
                                      << " segments of U (" << counts.newton_segments << " with Newton); relative errors: length "
                                      << total_error << ", |S(U(s)) - s|/L in order " << in_order << ", shuffled "
                                      << shuffled);
    // A smooth path needs no root finding at run time: every segment's polynomial is within rounding.
    CHECK(counts.newton_segments == 0);
    CHECK(counts.segments <= 8 * counts.panels);
    CHECK(total_error <= 1e-14);
    CHECK(in_order <= 1e-14);
    CHECK(shuffled <= 1e-14);
}

TEST_CASE("arc length: the examples' paths invert to 1e-14 of their length") {
    for (unsigned seed : {1u, 2u, 3u}) {
        const ArcLength arc(to_piecewise(random_path(8, seed)));
        CHECK(inversion_error(arc, 2000, false) <= 1e-14);
        CHECK(arc_length_counts(arc).newton_segments == 0);
    }
}

TEST_CASE("arc length: U increases with s across the joins of its segments and stays exact") {
    // Dense sampling crosses every join of the segments of U: the located u never steps back.
    const ArcLength arc(to_piecewise(random_path(12, 9)));
    ArcLengthHint hint;
    const int n = 200000;
    double previous_u = 0, worst = 0;
    const ReferenceArcLength reference(arc.path());
    for (int i = 0; i <= n; ++i) {
        const double s = arc.length() * i / n;
        const auto where = arc.locate(s, hint);
        const double u = arc.path().pieces[where.piece].parameter(where.x);
        if (i > 0) CHECK(u >= previous_u);  // monotone: s increases, so does u
        previous_u = u;
        worst = std::max(worst, static_cast<double>(std::fabs(reference(where.piece, where.x) - s)) / arc.length());
    }
    MESSAGE(arc_length_counts(arc).segments << " segments, max |S(U(s)) - s|/L " << worst);
    CHECK(worst <= 1e-15);
}

TEST_CASE("arc length: locate at the ends gives the end points exactly") {
    const BSpline<3> spline = random_path(12, 5);
    const ArcLength arc(to_piecewise(spline));
    ArcLengthHint hint;
    const auto start = arc.locate(0, hint);
    const auto end = arc.locate(arc.length(), hint);
    CHECK(arc.path().pieces[start.piece].jet(start.x).value == spline.points.front());
    CHECK(arc.path().pieces[end.piece].jet(end.x).value == spline.points.back());
}

TEST_CASE("arc length: inversion is exact to 1e-14 of the length where |C'(u)| varies 1000-fold") {
    // Control points crowded at the start, then spread out: the speed along u varies 1000-fold.
    BSpline<3> spline = clamped({{0, 0, 0}, {0.001, 0.0005, 0}, {0.002, 0.001, 0.0005}, {0.003, 0, 0.001},
                                 {1, 1, 0}, {2, -1, 1}, {3, 1, 2}, {4, 0, 1}});
    const ArcLength arc(to_piecewise(spline));
    double lowest = 1e300, highest = 0;
    for (const auto& piece : arc.path().pieces) {
        for (int i = 0; i <= 1000; ++i) {
            const double v = static_cast<double>(piece_speed(piece, i / 1000.0L)) / (piece.end - piece.begin);
            lowest = std::min(lowest, v);
            highest = std::max(highest, v);
        }
    }
    const double in_order = inversion_error(arc, 20000, false), shuffled = inversion_error(arc, 5000, true);
    const ArcLengthCounts counts = arc_length_counts(arc);
    MESSAGE("path with |C'| from " << lowest << " to " << highest << " (ratio " << highest / lowest << "): "
                                   << counts.panels << " panels, " << counts.segments << " segments of U ("
                                   << counts.newton_segments << " with Newton); |S(U(s)) - s|/L in order " << in_order
                                   << ", shuffled " << shuffled);
    CHECK(counts.newton_segments == 0);
    CHECK(highest / lowest >= 1000);
    CHECK(in_order <= 1e-14);
    CHECK(shuffled <= 1e-14);
}

TEST_CASE("arc length: a 3000-point path inverts to rounding, S(U(s)) = s and U(s) the independent root") {
    // Long enough that s reaches thousands of length units, where a double's ulp of s is large
    // against a panel and some of the fits near the panels' ends fall back to Newton's method.
    const ArcLength arc(to_piecewise(random_path(3000, 11)));
    const ReferenceArcLength reference(arc.path());
    const auto& starts = arc.piece_starts();
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> fraction(0, 1);
    ArcLengthHint hint;
    double worst_s = 0, worst_u = 0;
    const int n = 3000;
    for (int i = 0; i < n; ++i) {
        const double s = arc.length() * fraction(rng);
        const PathLocation where = arc.locate(s, hint);
        // The residual of the reference S at U(s), in units of the rounding of s itself.
        const long double ulp = std::nextafter(s, INFINITY) - s;
        worst_s = std::max(worst_s, static_cast<double>(std::fabs(reference(where.piece, where.x) - s) / ulp));
        // The independent root of the reference S(u) = s: its piece from the reference's own
        // starts (within rounding of the library's), then Newton's method in long double.
        std::size_t piece = static_cast<std::size_t>(std::upper_bound(starts.begin(), starts.end(), s) - starts.begin()) - 1;
        piece = std::min(piece, arc.path().pieces.size() - 1);
        long double x = (s - starts[piece]) / (starts[piece + 1] - starts[piece]);
        for (int step = 0; step < 30; ++step) {
            const long double dx = (reference(piece, x) - s) / piece_speed(arc.path().pieces[piece], x);
            x -= dx;
            if (std::fabs(dx) < 1e-19L) break;
        }
        // |C(U(s)) - C(u)| in long double (near a piece's end U may answer on the other side of it).
        auto position = [&](std::size_t k, long double at) {
            const auto& c = arc.path().pieces[k].coefficients;
            std::array<long double, 3> p{};
            for (int d = 0; d < 3; ++d) {
                for (int j = arc.path().pieces[k].degree; j >= 0; --j) p[d] = p[d] * at + c[j][d];
            }
            return p;
        };
        const auto a = position(where.piece, where.x), b = position(piece, x);
        const long double error = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        worst_u = std::max(worst_u, static_cast<double>(error / ulp));
    }
    const ArcLengthCounts counts = arc_length_counts(arc);
    MESSAGE("3000-point path of length " << arc.length() << ": " << counts.panels << " panels, " << counts.segments
                                         << " segments (" << counts.newton_segments << " with Newton); worst |S(U(s)) - s| "
                                         << worst_s << " ulp of s, |C(U(s)) - C(u)| " << worst_u << " ulp of s");
    CHECK(worst_s <= 4);
    CHECK(worst_u <= 4);
}

TEST_CASE("arc length: fits built on first use, from several threads at once, are the bits prepare() builds") {
    const auto path = to_piecewise(random_path(400, 17));
    const ArcLength prepared(path);
    prepared.prepare();
    const ArcLength lazy(path);
    const ArcLength copy = lazy;  // shares the fits lazy builds
    std::vector<double> targets;
    std::mt19937_64 rng(5);
    for (int i = 0; i < 20000; ++i) targets.push_back(std::uniform_real_distribution<double>(0, lazy.length())(rng));
    targets.push_back(lazy.piece_starts()[7]);  // exactly at a piece boundary, from both sides
    auto same = [](const PathLocation& a, const PathLocation& b) {
        return a.piece == b.piece && std::memcmp(&a.x, &b.x, sizeof(double)) == 0;
    };
    std::vector<int> mismatches(4, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] {
            const ArcLength& arc = t % 2 == 0 ? lazy : copy;
            ArcLengthHint hint, reference_hint;
            for (std::size_t i = 0; i < targets.size(); ++i) {
                const double s = targets[t < 2 ? i : targets.size() - 1 - i];  // two threads from either end
                const bool left = i % 3 == 0;
                if (!same(arc.locate(s, hint, left), prepared.locate(s, reference_hint, left))) ++mismatches[static_cast<std::size_t>(t)];
            }
        });
    }
    for (auto& thread : threads) thread.join();
    for (int m : mismatches) CHECK(m == 0);
    // In order with a hint, the same bits as without one.
    ArcLengthHint hint;
    std::sort(targets.begin(), targets.end());
    int order_mismatches = 0;
    for (double s : targets) {
        ArcLengthHint cold;
        if (!same(lazy.locate(s, hint), prepared.locate(s, cold))) ++order_mismatches;
    }
    CHECK(order_mismatches == 0);
    // A hint from another path's ArcLength is ignored, not followed.
    const ArcLength other(to_piecewise(random_path(30, 2)));
    int foreign_mismatches = 0;
    for (double s : targets) {
        ArcLengthHint foreign, cold;
        (void)other.locate(s * other.length() / lazy.length(), foreign);
        if (!same(lazy.locate(s, foreign), prepared.locate(s, cold))) ++foreign_mismatches;
    }
    CHECK(foreign_mismatches == 0);
    const ArcLengthCounts a = arc_length_counts(prepared), b = arc_length_counts(lazy);
    CHECK(a.segments == b.segments);
    CHECK(a.newton_segments == b.newton_segments);
}

TEST_CASE("arc length: double-double arithmetic of the fits is exact where it must be") {
    // (1 + 2^-30)^2 = 1 + 2^-29 + 2^-60: the product's rounding error is kept in lo.
    const DoubleDouble p = DoubleDouble::two_product(1 + 0x1p-30, 1 + 0x1p-30);
    CHECK(p.hi == 1 + 0x1p-29);
    CHECK(p.lo == 0x1p-60);
    // 1/3 to about 106 bits: 3 * (1/3) - 1 is below 2^-100, where a double leaves 2^-54.
    const DoubleDouble third = DoubleDouble(1) / 3;
    const DoubleDouble residual = third * 3 - 1;
    CHECK(std::abs(residual.hi) <= 0x1p-100);
    CHECK(third.lo != 0);
    const DoubleDouble sum = DoubleDouble(1) + 0x1p-80;  // far below an ulp of 1, kept
    CHECK(sum.hi == 1);
    CHECK(sum.lo == 0x1p-80);
    CHECK(sum > DoubleDouble(1));
    CHECK(static_cast<double>(sum - 1) == 0x1p-80);
}
