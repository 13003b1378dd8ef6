#include "curve/piecewise_eval.hpp"
#include "curve/polynomial.hpp"
#include "rotation/rotation_builder.hpp"

#include <scriptmotion/base/number_format.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace scriptmotion {
namespace {

Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

struct Range {
    double lo = 0, hi = 0;
};

template <int Dim>
Polynomial coordinate(const PolynomialPiece<Dim>& piece, int i) {
    Polynomial p;
    p.degree = piece.degree;
    for (int k = 0; k <= piece.degree; ++k) p.c[k] = piece.coefficients[k][i];
    return p;
}

Polynomial scaled(Polynomial p, double k) {
    for (double& c : p.c) c *= k;
    return p;
}

// The x in [0, 1] where the tangent of the piece is within theta of +-up: where
// P(x) = |up x C'(x)|^2 - sin^2(theta) |C'(x)|^2 <= 0 (roots isolated exactly: curve/polynomial.hpp).
std::vector<Range> near_up(const PolynomialPiece<3>& piece, const Vec3& up, double sin2) {
    Polynomial d[3];
    for (int i = 0; i < 3; ++i) d[i] = coordinate(piece, i).derivative();
    const Polynomial cx = scaled(d[2], up.y) + scaled(d[1], -up.z);
    const Polynomial cy = scaled(d[0], up.z) + scaled(d[2], -up.x);
    const Polynomial cz = scaled(d[1], up.x) + scaled(d[0], -up.y);
    const Polynomial p = cx * cx + cy * cy + cz * cz + scaled(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], -sin2);
    const auto f = [&](double x) {
        const Vec3 d1 = vec(piece.jet(x).d1), c = cross(up, d1);
        return dot(c, c) - sin2 * dot(d1, d1);  // the accurate form, never the expanded polynomial
    };
    std::vector<double> breaks{0.0};
    for (double x : real_roots(p, 0, 1, f)) breaks.push_back(x);
    breaks.push_back(1.0);
    std::vector<Range> out;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
        const double a = breaks[i], b = breaks[i + 1];
        if (!(b > a) || !(f(a + (b - a) / 2) <= 0)) continue;
        if (!out.empty() && out.back().hi == a) out.back().hi = b;
        else out.push_back({a, b});
    }
    return out;
}

// The s-ranges of the whole path where the tangent is within theta of +-up.
std::vector<Range> near_up(const ArcLength& arc_length, const Vec3& up, double theta) {
    const double sin2 = std::sin(theta) * std::sin(theta);
    std::vector<Range> out;
    const auto& pieces = arc_length.path().pieces;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        for (const Range& r : near_up(pieces[i], up, sin2)) {
            out.push_back({arc_length.at({i, r.lo}), arc_length.at({i, r.hi})});
        }
    }
    return out;
}

// The first time at which S(t) (modulo the length on a closed path) is in one of `ranges`:
// at the start, or at the first root of s(x) = boundary on the timing's pieces, in time order.
std::optional<double> first_entry(const std::vector<Range>& ranges, const Timing& timing, double length,
                                  bool closed_path) {
    if (ranges.empty()) return std::nullopt;
    const auto& pieces = timing.curve().pieces;
    const auto start = pieces.front().jet(0).value, finish = pieces.back().jet(1).value;
    const double duration = finish[0] - start[0], advance = finish[1] - start[1];
    auto wrap = [&](double s) {
        if (!closed_path) return s;
        const double r = std::fmod(s, length);
        return r < 0 ? r + length : r;
    };
    for (const Range& r : ranges) {
        const double s = wrap(start[1]);
        if (r.lo <= s && s <= r.hi) return start[0];
    }
    int cycles = 1;  // an open path repeats only out-and-back cycles, over the same s each time
    if (closed_path && advance != 0) {
        cycles = static_cast<int>(std::min<double>(timing.repeat(), std::ceil(length / std::abs(advance)) + 1));
    }
    for (int cycle = 0; cycle < cycles; ++cycle) {
        const double shift = cycle * advance;
        for (const auto& piece : pieces) {
            const Polynomial s = coordinate(piece, 1);
            std::vector<double> extremes = real_roots(s.derivative(), 0, 1);
            extremes.push_back(0);
            extremes.push_back(1);
            double lo = INFINITY, hi = -INFINITY;
            for (double x : extremes) {
                lo = std::min(lo, piece.jet(x).value[1] + shift);
                hi = std::max(hi, piece.jet(x).value[1] + shift);
            }
            double first = INFINITY;
            for (const Range& r : ranges) {
                for (const double boundary : {r.lo, r.hi}) {
                    double j0 = 0, j1 = 0;  // boundary + j length, for j in [j0, j1]
                    if (closed_path) {
                        j0 = std::ceil((lo - boundary) / length);
                        j1 = std::floor((hi - boundary) / length);
                    } else if (!(boundary >= lo && boundary <= hi)) {
                        continue;
                    }
                    for (double j = j0; j <= j1; ++j) {
                        const double value = boundary + j * length;
                        Polynomial shifted = s;
                        shifted.c[0] += shift - value;
                        const auto roots = real_roots(shifted, 0, 1, [&](double x) {
                            return piece.jet(x).value[1] + shift - value;
                        });
                        if (!roots.empty()) first = std::min(first, roots.front());
                    }
                }
            }
            if (first < INFINITY) return piece.jet(first).value[0] + cycle * duration;
        }
    }
    return std::nullopt;
}

}  // namespace

void check_follow_path(const FollowPathFrame& frame, const ArcLength& arc_length, const Timing& timing,
                       bool closed_path, const SourceMap& source, std::vector<Diagnostic>& warnings) {
    const double length = arc_length.length();
    auto where = [&](double t) {
        TimingHint timing_hint;
        ArcLengthHint arc_hint;
        double s = timing.at(t, timing_hint).distance;
        if (closed_path) {
            s = std::fmod(s, length);
            if (s < 0) s += length;
        }
        const PathLocation location = arc_length.locate(s, arc_hint);
        const auto p = arc_length.path().pieces[location.piece].jet(location.x).value;
        return "t = " + number_text(t) + " (s = " + number_text(s) + ", position [" + number_text(p[0]) + ", " +
               number_text(p[1]) + ", " + number_text(p[2]) + "])";
    };
    const Vec3& u = frame.up();
    std::string up_text = "[";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "[" + std::string
    up_text += number_text(u.x) + ", ";
    up_text += number_text(u.y) + ", ";
    up_text += number_text(u.z) + "]";
    if (const auto t = first_entry(near_up(arc_length, u, 1e-6), timing, length, closed_path)) {
        source.fail("rotation.follow_path",
                    "the path's tangent comes within 1e-6 rad of the up direction " + up_text + " (or its opposite) at " +
                        where(*t) +
                        ": the follow_path frame is undefined where the tangent is parallel to up; choose another 'up' "
                        "or keep the path off that direction");
    }
    if (const auto t = first_entry(near_up(arc_length, u, 5 * std::numbers::pi / 180), timing, length, closed_path)) {
        warnings.push_back(source.diagnose(Severity::warning, "rotation.follow_path",
                                           "the path's tangent comes within 5 degrees of the up direction " + up_text +
                                               " (or its opposite) at " + where(*t) +
                                               ": the body rolls fast about the tangent near there"));
    }
}

}  // namespace scriptmotion
