#include "rotation/look_at_checks.hpp"

#include <scriptmotion/base/number_format.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace scriptmotion {
namespace {

std::string vector_text(const Vec3& v) {
    std::string out = "[";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "[" + std::string
    out += number_text(v.x) + ", ";
    out += number_text(v.y) + ", ";
    out += number_text(v.z) + "]";
    return out;
}

// |v| without overflow or underflow in the squares (a target 1e200 away is 1e200 away, not inf).
double length(const Vec3& v) {
    const double s = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(s > 0) || !std::isfinite(s)) return s;
    return s * norm(v / s);
}

// The smallest |p + v tau| for tau in [0, span].
double segment_min(const Vec3& p, const Vec3& v, double span) {
    const double vv = dot(v, v);
    const double tau = vv > 0 ? std::clamp(-dot(p, v) / vv, 0.0, span) : 0.0;
    return length(p + v * tau);
}

// The sample times: each interval between consecutive breakpoints cut into equal pieces.
std::vector<double> sample_grid(double t0, double t1, std::span<const double> breakpoints, std::size_t samples) {
    std::vector<double> knots{t0};
    if (breakpoints.size() < 4 * samples) {
        for (double t : breakpoints) {
            if (t > knots.back() && t < t1) knots.push_back(t);
        }
    }
    knots.push_back(t1);
    const std::size_t intervals = knots.size() - 1;
    const std::size_t pieces = std::clamp<std::size_t>((samples + intervals - 1) / intervals, 4, std::max<std::size_t>(4, 16 * samples / intervals));
    std::vector<double> grid;
    grid.reserve(intervals * pieces + 1);
    for (std::size_t i = 0; i < intervals; ++i) {
        const double a = knots[i], b = knots[i + 1];
        for (std::size_t k = 0; k < pieces; ++k) grid.push_back(a + (b - a) * (double(k) / double(pieces)));
    }
    grid.push_back(t1);
    return grid;
}

struct Sample {
    double t;
    AimGeometry g;
};

// One quantity the check keeps above a threshold: its value at a sample, and a lower bound of
// it over the half of [a, b] next to `from` (the other end is `to`), given a bound A on |d''|.
struct Quantity {
    std::function<double(const AimGeometry&)> value;
    std::function<double(const AimGeometry& from, double span, double A, bool backward)> lower;
};

// d itself: |d(t)| >= |d + d' tau| - A tau^2 / 2.
Quantity distance_quantity() {
    return {[](const AimGeometry& g) { return length(g.target - g.position); },
            [](const AimGeometry& g, double span, double A, bool backward) {
                const Vec3 v = backward ? g.velocity * -1.0 : g.velocity;
                return segment_min(g.target - g.position, v, span) - A * span * span / 2;
            }};
}

// sin(angle(d, up)) = |d across up| / |d|: the part across up is bounded below as d is (the
// projection takes nothing from the bound A), |d| above by |d| + |d'| tau + A tau^2 / 2.
Quantity sine_quantity(const Vec3& up) {
    const auto across = [up](const Vec3& v) { return v - up * dot(v, up); };
    return {[across](const AimGeometry& g) {
                const Vec3 d = g.target - g.position;
                const double n = length(d);
                return n > 0 ? length(across(d)) / n : 0.0;
            },
            [across](const AimGeometry& g, double span, double A, bool backward) {
                const Vec3 d = g.target - g.position;
                const Vec3 v = backward ? g.velocity * -1.0 : g.velocity;
                const double low = segment_min(across(d), across(v), span) - A * span * span / 2;
                const double high = length(d) + length(v) * span + A * span * span / 2;
                return low > 0 ? low / high : 0.0;
            }};
}

// What the search found: the first time found at or below the threshold, or the start of an
// interval it could decide neither way.
struct Found {
    double t;
    bool undecided;
};

// The first time found in [t0, t1] where q <= threshold, or none when every interval between
// the samples is proven clear.
// `proven`, when given, is lowered to the least lower bound of q over the intervals proven clear.
std::optional<Found> first_below(const std::vector<Sample>& grid, const std::function<AimGeometry(double)>& geometry,
                                 const Quantity& q, double threshold, std::optional<double> bound, double* proven = nullptr) {
    auto entry = [&](double a, double b) {  // q(a) > threshold >= q(b)
        for (int i = 0; i < 100 && b - a > 0; ++i) {
            const double m = a + (b - a) / 2;
            if (m <= a || m >= b) break;
            (q.value(geometry(m)) <= threshold ? b : a) = m;
        }
        return b;
    };
    auto clear = [&](const Sample& a, const Sample& b) {
        const double A = bound ? *bound : 4 * std::max(length(a.g.acceleration), length(b.g.acceleration));
        const double half = (b.t - a.t) / 2;
        const double low = std::min(q.lower(a.g, half, A, false), q.lower(b.g, half, A, true));
        if (low > threshold && proven) *proven = std::min(*proven, low);
        return low > threshold;
    };
    struct Interval {
        Sample a, b;
        int depth;
    };
    std::size_t splits = 0;
    std::vector<Interval> stack;
    for (std::size_t i = 0; i < grid.size(); ++i) {
        if (q.value(grid[i].g) <= threshold) return Found{i == 0 ? grid[0].t : entry(grid[i - 1].t, grid[i].t), false};
        if (i + 1 == grid.size()) break;
        stack.push_back({grid[i], grid[i + 1], 0});
        while (!stack.empty()) {  // depth first, earlier half first
            const Interval in = stack.back();
            stack.pop_back();
            if (clear(in.a, in.b)) continue;
            const double m = in.a.t + (in.b.t - in.a.t) / 2;
            if (in.depth >= 60 || m <= in.a.t || m >= in.b.t || ++splits > kLookAtCheckBudget) return Found{in.a.t, true};
            const Sample mid{m, geometry(m)};
            if (q.value(mid.g) <= threshold) return Found{entry(in.a.t, m), false};
            stack.push_back({mid, in.b, in.depth + 1});
            stack.push_back({in.a, mid, in.depth + 1});
        }
    }
    return std::nullopt;
}

}  // namespace

std::optional<LookAtClearance> check_look_at(const LookAtFrame& frame, const std::function<AimGeometry(double)>& geometry, double t0, double t1,
                   std::span<const double> breakpoints, std::size_t samples, std::optional<double> acceleration_bound,
                   const SourceMap& source, const std::string& key, std::vector<Diagnostic>& warnings) {
    std::vector<Sample> grid;
    double size = 0;
    for (const double t : sample_grid(t0, t1, breakpoints, samples)) {
        grid.push_back({t, geometry(t)});
        const AimGeometry& g = grid.back().g;
        size = std::max({size, length(g.position), length(g.target)});
        if (!std::isfinite(length(g.target - g.position))) {
            source.fail(key, "the target is farther than " + number_text(std::numeric_limits<double>::max()) +
                                 " from the body at t = " + number_text(t) +
                                 ", more than a double holds; keep the target within the numeric range");
        }
    }
    if (acceleration_bound && !std::isfinite(*acceleration_bound)) acceleration_bound.reset();
    const std::string undecided = " (it halved the interval to its limit without deciding): the approach is within "
                                  "rounding of the limit; keep the target farther away there";
    auto where = [&](double t) {
        const AimGeometry g = geometry(t);
        return "t = " + number_text(t) + " (body at " + vector_text(g.position) + ", target at " + vector_text(g.target) + ")";
    };
    const Vec3& up = frame.up();
    const double near = 1e-9 * size;
    LookAtClearance proven{INFINITY, INFINITY};
    const auto coincide = first_below(grid, geometry, distance_quantity(), near, acceleration_bound, &proven.distance);
    const auto parallel = first_below(grid, geometry, sine_quantity(up), std::sin(1e-6), acceleration_bound, &proven.sine);
    // The earlier of the two is refused (near a coincidence the angle to up is undecidable).
    if (coincide && (!parallel || coincide->t <= parallel->t)) {
        if (coincide->undecided) {
            source.fail(key, "the check could not prove that the target stays farther than " + number_text(near) +
                                 " from the body between samples near " + where(coincide->t) + undecided);
        }
        source.fail(key, "the target comes within " + number_text(near) + " of the body (1e-9 of the largest distance from the origin in the range) at " +
                             where(coincide->t) + ": there is no direction to aim at; keep the target away from the body");
    }
    if (parallel) {
        if (parallel->undecided) {
            source.fail(key, "the check could not prove that the direction to the target stays more than 1e-6 rad from "
                             "the up direction " + vector_text(up) + " between samples near " + where(parallel->t) + undecided);
        }
        source.fail(key, "the direction to the target comes within 1e-6 rad of the up direction " + vector_text(up) +
                             " (or its opposite) at " + where(parallel->t) +
                             ": the look_at frame is undefined where the aim is parallel to up; choose another 'up' "
                             "or keep the target off that direction");
    }
    if (const auto f = first_below(grid, geometry, sine_quantity(up), std::sin(5 * std::numbers::pi / 180), acceleration_bound)) {
        warnings.push_back(source.diagnose(Severity::warning, key,
                                           "the direction to the target comes within 5 degrees of the up direction " +
                                               vector_text(up) + " (or its opposite) at " + where(f->t) +
                                               (f->undecided ? " (or too nearly to tell)" : "") +
                                               ": the body rolls fast about its aim near there"));
    }
    if (!acceleration_bound) return std::nullopt;
    return proven;
}

}  // namespace scriptmotion
