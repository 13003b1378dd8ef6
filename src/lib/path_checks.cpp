#include "builders.hpp"
#include "polynomial.hpp"

#include <algorithm>
#include <cmath>

namespace scriptmotion {
namespace {

Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

// f'(x) = 2 C'(x).C''(x) as a dense polynomial, to isolate the stationary points of |C'|^2.
Polynomial speed_squared_derivative(const PolynomialPiece<3>& piece) {
    Polynomial total;
    for (int i = 0; i < 3; ++i) {
        Polynomial c;
        c.degree = piece.degree;
        for (int k = 0; k <= piece.degree; ++k) c.c[k] = piece.coefficients[k][i];
        const Polynomial d1 = c.derivative(), d2 = d1.derivative();
        total = total + d1 * d2;
    }
    for (double& v : total.c) v *= 2;
    return total;
}

struct SpeedMinimum {
    double x = 0;        // where |C'| is smallest on the piece
    double speed = 0;    // |dC/dx| there
    double largest = 0;  // largest |dC/dx| on the piece
};

SpeedMinimum speed_extremes(const PolynomialPiece<3>& piece) {
    auto speed_squared = [&](double x) { const auto j = piece.jet(x); return dot(vec(j.d1), vec(j.d1)); };
    std::vector<double> candidates = real_roots(speed_squared_derivative(piece), 0.0, 1.0, [&](double x) {
        const auto j = piece.jet(x);
        return 2 * dot(vec(j.d1), vec(j.d2));  // the hodograph form, never the expanded quartic
    });
    candidates.push_back(0.0);
    candidates.push_back(1.0);
    SpeedMinimum out{0, INFINITY, 0};
    for (double x : candidates) {
        const double f = speed_squared(x);
        if (f < out.speed) { out.speed = f; out.x = x; }
        out.largest = std::max(out.largest, f);
    }
    out.speed = std::sqrt(out.speed);
    out.largest = std::sqrt(out.largest);
    return out;
}

// The largest |dC/dx| of a piece in its own variable x: its square stays below 1e300.
constexpr double kLargestPieceSpeed = 1e150;

}  // namespace

void check_path_speed(PiecewisePolynomial<3>& path, const std::string& key, const SourceMap& source,
                      Diagnostics& warnings) {
    std::vector<SpeedMinimum> minima;
    double largest = 0;  // max |dC/du| over the path
    for (const auto& piece : path.pieces) {
        minima.push_back(speed_extremes(piece));
        largest = std::max(largest, minima.back().largest / (piece.end - piece.begin));
    }
    if (!(largest > 0)) source.fail(key, "the path has zero length: all control points coincide");
    // Squares of the derivatives (|C'|^2, C'.C'') must not overflow a double: that bounds the
    // derivatives in each piece's own variable, which are about the span between the points.
    for (std::size_t i = 0; i < path.pieces.size(); ++i) {
        if (!(minima[i].largest <= kLargestPieceSpeed)) {
            source.fail(key, "the path is too large for double precision: the control points of its piece on u in [" +
                                 number_text(path.pieces[i].begin) + ", " + number_text(path.pieces[i].end) +
                                 "] are more than about 1e150 length units apart (the squares of its derivatives "
                                 "would overflow); choose larger units");
        }
    }

    // Zero-length pieces (all derivatives vanish) carry no motion: drop them.
    std::vector<PolynomialPiece<3>> kept;
    std::vector<SpeedMinimum> kept_minima;
    for (std::size_t i = 0; i < path.pieces.size(); ++i) {
        if (minima[i].largest == 0) {
            warnings.push_back(source.diagnose(Severity::warning, key,
                                               "the path's piece on u in [" + number_text(path.pieces[i].begin) + ", " +
                                                   number_text(path.pieces[i].end) +
                                                   "] has zero length and is skipped: the direction may jump there"));
            continue;
        }
        kept.push_back(path.pieces[i]);
        kept_minima.push_back(minima[i]);
    }
    path.pieces = std::move(kept);

    double length_estimate = 0, parameter_range = 0;
    for (std::size_t i = 0; i < path.pieces.size(); ++i) {
        const auto& piece = path.pieces[i];
        // A 16-point midpoint sum: enough to scale a warning threshold (a single midpoint can sit
        // exactly on the minimum it is meant to judge).
        for (int k = 0; k < 16; ++k) length_estimate += norm(vec(piece.jet((k + 0.5) / 16).d1)) / 16;
        parameter_range += piece.end - piece.begin;
    }
    const double mean_speed = length_estimate / parameter_range;

    for (std::size_t i = 0; i < path.pieces.size(); ++i) {
        const auto& piece = path.pieces[i];
        const double h = piece.end - piece.begin;
        const SpeedMinimum& m = kept_minima[i];
        const double speed = m.speed / h;  // |dC/du|
        const auto j = piece.jet(m.x);
        const double u = piece.parameter(m.x);
        const std::string where = "u = " + number_text(u) + ", position [" + number_text(j.value[0]) + ", " +
                                  number_text(j.value[1]) + ", " + number_text(j.value[2]) + "]";
        if (speed < 1e-12 * largest) {
            // C' vanishes: a cusp unless C'' vanishes too (a straight stop of the parameterisation).
            const double second = norm(vec(j.d2)), third = norm(vec(j.d3));
            if (second > 1e-6 * third) {
                source.fail(key, "the path has a cusp at " + where +
                                                 ": its direction reverses there, so the velocity would jump; "
                                                 "move the control points apart");
            }
        } else if (speed < 0.05 * mean_speed) {
            warnings.push_back(source.diagnose(Severity::warning, key,
                                               "near cusp at " + where + ": |C'(u)| = " + number_text(speed) +
                                                   " is below 5% of the path's mean " + number_text(mean_speed)));
        }
    }
}

}  // namespace scriptmotion
