#include "curve/path_builder.hpp"
#include "curve/cubic_interpolation.hpp"
#include "curve/knots.hpp"
#include "spec/numeric_range.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/curve/bspline.hpp>

#include <algorithm>
#include <cmath>

namespace scriptmotion {
namespace {

std::string point_key(const std::string& key, std::size_t i) { return key + ".points[" + std::to_string(i) + "]"; }

std::string vec_text(const Vec3& p) {
    return "[" + number_text(p.x) + ", " + number_text(p.y) + ", " + number_text(p.z) + "]";
}

// The article's prevention rules for control points: coincident neighbours and collinear runs.
void check_control_points(const std::vector<Vec3>& points, const std::string& key, const SourceMap& source,
                          Diagnostics& warnings) {
    for (std::size_t i = 1; i < points.size(); ++i) {
        if (points[i] == points[i - 1]) {
            warnings.push_back(source.diagnose(Severity::warning, point_key(key, i),
                                               "control point " + std::to_string(i) + " coincides with control point " +
                                                   std::to_string(i - 1) + ": the path's derivative may vanish there"));
        }
    }
    auto collinear = [&](std::size_t i) {  // points i-1, i, i+1 on one line
        const Vec3 a = points[i] - points[i - 1], b = points[i + 1] - points[i];
        const double scale = norm(a) * norm(b);
        return scale > 0 && norm(cross(a, b)) <= 1e-12 * scale;
    };
    for (std::size_t i = 1; i + 1 < points.size();) {
        if (!collinear(i)) { ++i; continue; }
        std::size_t j = i;
        while (j + 1 < points.size() - 1 && collinear(j + 1)) ++j;
        warnings.push_back(source.diagnose(Severity::warning, point_key(key, i - 1),
                                           "control points " + std::to_string(i - 1) + " to " + std::to_string(j + 1) +
                                               " are collinear: the path's derivative may vanish near them"));
        i = j + 1;
    }
}

}  // namespace

std::vector<double> through_parameters(const std::vector<Vec3>& points, Parameterization parameterization, bool closed) {
    std::vector<double> u{0.0};
    const std::size_t segments = closed ? points.size() : points.size() - 1;
    for (std::size_t i = 0; i < segments; ++i) {
        const double chord = norm(points[(i + 1) % points.size()] - points[i]);
        double step = 1;
        if (parameterization == Parameterization::chord) step = chord;
        if (parameterization == Parameterization::centripetal) step = std::sqrt(chord);
        u.push_back(u.back() + step);
    }
    return u;
}

CheckedPath build_through_path(const std::vector<Vec3>& points, Parameterization parameterization, bool closed,
                               const std::string& key, const std::function<std::string(std::size_t)>& point_key,
                               const SourceMap& source, Diagnostics& warnings) {
    const std::size_t needed = closed ? 3 : 2;
    if (points.size() < needed) {
        source.fail(key, std::string(closed ? "a closed path" : "a path") + " through points needs at least " +
                             std::to_string(needed) + " points, found " + std::to_string(points.size()));
    }
    for (std::size_t i = 0; i < points.size(); ++i) check_point_range(points[i], point_key(i), source);
    for (std::size_t i = 1; i < points.size(); ++i) {
        if (points[i] == points[i - 1]) {
            source.fail(point_key(i), "point " + std::to_string(i) + " equals point " + std::to_string(i - 1) + " " +
                                          vec_text(points[i]) + ": consecutive points must differ");
        }
        // The breakpoints come from |p_i - p_(i-1)|, a square root of a sum of squares.
        const Vec3 d = points[i] - points[i - 1];
        const double apart = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
        if (apart < kSmallestPathSpeed) {
            source.fail(point_key(i), "point " + std::to_string(i) + " is only " + magnitude_text(apart) +
                                          " length units from point " + std::to_string(i - 1) +
                                          ", below the 1e-150 that the path's computations hold in a double (they "
                                          "square the distances between points and the path's derivatives); choose "
                                          "smaller units or move the points apart");
        }
    }
    if (closed && points.back() == points.front()) {
        source.fail(point_key(points.size() - 1),
                    "the last point equals the first " + vec_text(points.front()) +
                        ": a closed path returns to its first point by itself, so do not repeat it at the end");
    }
    const std::vector<double> u = through_parameters(points, parameterization, closed);
    for (std::size_t i = 1; i < u.size(); ++i) {
        if (!(u[i] > u[i - 1])) {  // a step lost against the sum before it: the cubic would divide by 0
            const std::size_t k = i % points.size();
            source.fail(point_key(k), "point " + std::to_string(k) + " is too close to point " + std::to_string(i - 1) +
                                          " for the path's breakpoints: u_" + std::to_string(i) + " = u_" +
                                          std::to_string(i - 1) + " + |p_" + std::to_string(k) + " - p_" +
                                          std::to_string(i - 1) + "|^alpha rounds to u_" + std::to_string(i - 1) + " = " +
                                          number_text(u[i - 1]) +
                                          " in double precision; move the points apart or use parameterization: uniform");
        }
    }
    std::vector<std::array<double, 3>> values;
    for (const Vec3& p : points) values.push_back({p.x, p.y, p.z});
    if (closed) values.push_back(values.front());
    CubicEnds ends;  // natural
    ends.periodic = closed;
    auto path = cubic_through<3>(u, values, {ends, ends, ends});
    std::vector<PieceSpeeds> speeds = check_path_speed(path, key, source, warnings);
    return {std::move(path), std::move(speeds)};
}

CheckedPath build_path(const PathSpec& spec, const SourceMap& source, Diagnostics& warnings) {
    if (spec.form == PathSpec::Form::through) {
        return build_through_path(spec.points, spec.parameterization, spec.closed, "path.through",
                                  [](std::size_t i) { return "path.through[" + std::to_string(i) + "]"; }, source,
                                  warnings);
    }
    const std::string key = "path.bspline";
    BSpline<3> spline;
    spline.degree = spec.degree;
    for (const Vec3& p : spec.points) spline.points.push_back({p.x, p.y, p.z});
    if (spec.closed) {
        // A periodic B-spline: the first `degree` control points wrapped around to the end, uniform
        // knots, and the domain [knots[degree], knots[n + degree]] covering n spans.
        if (!spec.knots.empty()) {
            source.fail(key + ".knots", "'knots' is not allowed on a closed B-spline: its knots are uniform");
        }
        if (spec.points.size() < 3) {
            source.fail(key + ".points", "a closed B-spline needs at least 3 control points, found " +
                                             std::to_string(spec.points.size()));
        }
        const std::size_t n = spec.points.size();
        checked_knots(spec.degree, n + static_cast<std::size_t>(std::max(spec.degree, 0)), {}, key, source, warnings);
        for (int i = 0; i < spec.degree; ++i) spline.points.push_back(spline.points[static_cast<std::size_t>(i) % n]);
        for (std::size_t i = 0; i < spline.points.size() + static_cast<std::size_t>(spec.degree) + 1; ++i) {
            spline.knots.push_back(static_cast<double>(i));
        }
        check_control_points(spec.points, key, source, warnings);
        if (spec.points.back() == spec.points.front()) {
            warnings.push_back(source.diagnose(Severity::warning, point_key(key, n - 1),
                                               "control point " + std::to_string(n - 1) +
                                                   " coincides with control point 0, which follows it round the loop: "
                                                   "the path's derivative may vanish there"));
        }
    } else {
        spline.knots = checked_knots(spec.degree, spec.points.size(), spec.knots, key, source, warnings);
        check_control_points(spec.points, key, source, warnings);
    }
    for (std::size_t i = 0; i < spec.points.size(); ++i) check_point_range(spec.points[i], point_key(key, i), source);
    if (std::all_of(spec.points.begin(), spec.points.end(), [&](const Vec3& p) { return p == spec.points.front(); })) {
        source.fail(key + ".points", "the path has zero length: all control points coincide");
    }
    auto path = to_piecewise(spline);
    if (spec.closed) path.pieces.back().end_value = path.pieces.front().coefficients[0];  // the loop closes exactly
    std::vector<PieceSpeeds> speeds = check_path_speed(path, key + ".points", source, warnings);
    return {std::move(path), std::move(speeds)};
}

}  // namespace scriptmotion
