#include "builders.hpp"

#include <cmath>

namespace scriptmotion {
namespace {

std::string point_key(const std::string& key, std::size_t i) { return key + ".points[" + std::to_string(i) + "]"; }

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

PiecewisePolynomial<3> build_path(const PathSpec& spec, const SourceMap& source, Diagnostics& warnings) {
    if (spec.form == PathSpec::Form::through) source.fail("path.through", "'path.through' is not supported yet");
    const std::string key = "path.bspline";
    if (spec.closed) source.fail(key + ".closed", "closed B-spline paths are not supported yet");
    BSpline<3> spline;
    spline.degree = spec.degree;
    spline.knots = checked_knots(spec.degree, spec.points.size(), spec.knots, key, source, warnings);
    for (const Vec3& p : spec.points) spline.points.push_back({p.x, p.y, p.z});
    check_control_points(spec.points, key, source, warnings);
    auto path = to_piecewise(spline);
    check_path_speed(path, key, source, warnings);
    return path;
}

}  // namespace scriptmotion
