#include "rotation/look_at_checks.hpp"

#include <scriptmotion/base/number_format.hpp>

#include <algorithm>
#include <cmath>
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

// The first time in the grid's order where f(t) <= threshold: at a sample, or at a sampled
// local minimum refined by golden-section search; the time returned is then the first below
// the threshold between the previous sample and the minimum, by bisection.
std::optional<double> first_below(const std::vector<double>& grid, const std::vector<double>& values,
                                  const std::function<double(double)>& f, double threshold) {
    auto entry = [&](double a, double b) {  // f(a) > threshold >= f(b)
        for (int i = 0; i < 100 && b - a > 0; ++i) {
            const double m = a + (b - a) / 2;
            if (m <= a || m >= b) break;
            (f(m) <= threshold ? b : a) = m;
        }
        return b;
    };
    // The 8 smallest sampled local minima are refined (a dip between samples that is not among
    // them is shallower than 8 sampled ones).
    std::vector<std::size_t> minima;
    for (std::size_t i = 1; i + 1 < grid.size(); ++i) {
        if (values[i] <= values[i - 1] && values[i] <= values[i + 1]) minima.push_back(i);
    }
    if (minima.size() > 8) {
        std::nth_element(minima.begin(), minima.begin() + 8, minima.end(),
                         [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
        minima.resize(8);
    }
    std::sort(minima.begin(), minima.end());
    for (std::size_t i = 0; i < grid.size(); ++i) {
        if (values[i] <= threshold) return i == 0 ? grid[0] : entry(grid[i - 1], grid[i]);
        if (!std::binary_search(minima.begin(), minima.end(), i)) continue;
        // Golden-section search for the minimum on [grid[i-1], grid[i+1]].
        const double g = (std::sqrt(5.0) - 1) / 2;
        double a = grid[i - 1], b = grid[i + 1];
        double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
        for (int k = 0; k < 80 && b - a > 0; ++k) {
            if (fc <= threshold) return entry(grid[i - 1], c);
            if (fd <= threshold) return entry(grid[i - 1], d);
            if (fc < fd) {
                b = d, d = c, fd = fc;
                c = b - g * (b - a), fc = f(c);
            } else {
                a = c, c = d, fc = fd;
                d = a + g * (b - a), fd = f(d);
            }
        }
    }
    return std::nullopt;
}

}  // namespace

void check_look_at(const LookAtFrame& frame, const std::function<AimGeometry(double)>& geometry, double t0, double t1,
                   std::span<const double> breakpoints, std::size_t samples, const SourceMap& source, const std::string& key,
                   std::vector<Diagnostic>& warnings) {
    const std::vector<double> grid = sample_grid(t0, t1, breakpoints, samples);
    std::vector<double> distance(grid.size()), sine(grid.size());
    double size = 0;
    const Vec3& up = frame.up();
    auto sine_at = [&](const AimGeometry& g) {
        const Vec3 d = g.target - g.position;
        const double n = norm(d);
        return n > 0 ? norm(cross(up, d / n)) : 0.0;
    };
    for (std::size_t i = 0; i < grid.size(); ++i) {
        const AimGeometry g = geometry(grid[i]);
        distance[i] = norm(g.target - g.position);
        sine[i] = sine_at(g);
        size = std::max({size, norm(g.position), norm(g.target)});
    }
    auto where = [&](double t) {
        const AimGeometry g = geometry(t);
        return "t = " + number_text(t) + " (body at " + vector_text(g.position) + ", target at " + vector_text(g.target) + ")";
    };
    const double near = 1e-9 * size;
    const auto distance_at = [&](double t) {
        const AimGeometry g = geometry(t);
        return norm(g.target - g.position);
    };
    const auto sine_of = [&](double t) { return sine_at(geometry(t)); };
    const auto coincide = first_below(grid, distance, distance_at, near);
    const auto parallel = first_below(grid, sine, sine_of, std::sin(1e-6));
    if (coincide && (!parallel || *coincide <= *parallel)) {
        source.fail(key, "the target comes within " + number_text(near) + " of the body (1e-9 of the largest distance from the origin in the range) at " +
                             where(*coincide) + ": there is no direction to aim at; keep the target away from the body");
    }
    if (parallel) {
        source.fail(key, "the direction to the target comes within 1e-6 rad of the up direction " + vector_text(up) +
                             " (or its opposite) at " + where(*parallel) +
                             ": the look_at frame is undefined where the aim is parallel to up; choose another 'up' "
                             "or keep the target off that direction");
    }
    if (const auto t = first_below(grid, sine, sine_of, std::sin(5 * std::numbers::pi / 180))) {
        warnings.push_back(source.diagnose(Severity::warning, key,
                                           "the direction to the target comes within 5 degrees of the up direction " +
                                               vector_text(up) + " (or its opposite) at " + where(*t) +
                                               ": the body rolls fast about its aim near there"));
    }
}

}  // namespace scriptmotion
