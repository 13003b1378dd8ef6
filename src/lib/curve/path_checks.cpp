#include "curve/path_builder.hpp"
#include "curve/piecewise_eval.hpp"
#include "curve/polynomial.hpp"
#include "spec/numeric_range.hpp"

#include <scriptmotion/base/number_format.hpp>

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

// The path with its derivative coefficients (k >= 1) multiplied by 2^-exponent, the exponent
// of the largest of them: a power of two, so exactly, and the squares of |C'| then neither
// overflow nor underflow whatever the size of the path. Every comparison below is between two
// such values (or relative), so it comes out as on the path itself. The values are
// 2^exponent times the path's own; the bounds are scaled to match.
struct ScaledPath {
    PiecewisePolynomial<3> path;
    int exponent = 0;
    bool finite = true;   // every coefficient is a finite number
    bool constant = true;  // every derivative coefficient is zero
};

ScaledPath scaled_derivatives(const PiecewisePolynomial<3>& path) {
    ScaledPath out;
    double largest = 0;
    for (const auto& piece : path.pieces) {
        for (int k = 0; k <= piece.degree; ++k) {
            for (double c : piece.coefficients[k]) {
                if (!std::isfinite(c)) out.finite = false;
                if (k >= 1) largest = std::max(largest, std::abs(c));
            }
        }
    }
    out.path = path;
    if (!out.finite || largest == 0) return out;
    out.constant = false;
    out.exponent = std::ilogb(largest);
    for (auto& piece : out.path.pieces) {
        for (int k = 1; k <= piece.degree; ++k) {
            for (double& c : piece.coefficients[k]) c = std::scalbn(c, -out.exponent);
        }
    }
    return out;
}

// The extremes of a scaled piece on the path's own scale.
PieceSpeeds unscaled(const SpeedMinimum& m, int exponent) {
    return {std::scalbn(static_cast<long double>(m.speed), exponent), std::scalbn(static_cast<long double>(m.largest), exponent)};
}

}  // namespace

std::vector<PieceSpeeds> path_piece_speeds(const PiecewisePolynomial<3>& path) {
    const ScaledPath scaled = scaled_derivatives(path);
    std::vector<PieceSpeeds> out;
    for (const auto& piece : scaled.path.pieces) out.push_back(unscaled(speed_extremes(piece), scaled.exponent));
    return out;
}

std::vector<PieceSpeeds> check_path_speed(PiecewisePolynomial<3>& path, const std::string& key,
                                          const SourceMap& source, Diagnostics& warnings) {
    const ScaledPath scaled = scaled_derivatives(path);
    if (!scaled.finite) {
        source.fail(key, "the path cannot be held in double precision: its polynomial pieces overflow (the "
                         "distances between its points differ too much in size); choose other units or space the "
                         "points more evenly");
    }
    if (scaled.constant) source.fail(key, "the path has zero length: the control points that shape it coincide");
    const int e = scaled.exponent;
    std::vector<SpeedMinimum> minima;  // of the scaled pieces
    double largest = 0;  // max |dC/du| over the path, scaled
    for (const auto& piece : scaled.path.pieces) {
        minima.push_back(speed_extremes(piece));
        largest = std::max(largest, minima.back().largest / (piece.end - piece.begin));
    }
    // Squares of the derivatives (|C'|^2, C'.C'') must not overflow a double: that bounds the
    // derivatives in each piece's own variable, which are about the span between the points.
    for (std::size_t i = 0; i < path.pieces.size(); ++i) {
        if (!(minima[i].largest <= std::scalbn(kLargestPathSpeed, -e))) {
            source.fail(key, "the path is too large for double precision: the control points of its piece on u in [" +
                                 number_text(path.pieces[i].begin) + ", " + number_text(path.pieces[i].end) +
                                 "] are more than about 1e150 length units apart (the squares of its derivatives "
                                 "would overflow); choose larger units");
        }
    }

    // Zero-length pieces (all derivatives vanish) carry no motion: drop them.
    std::vector<PolynomialPiece<3>> kept, kept_scaled;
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
        kept_scaled.push_back(scaled.path.pieces[i]);
        kept_minima.push_back(minima[i]);
    }
    path.pieces = std::move(kept);

    double length_estimate = 0, parameter_range = 0;
    for (std::size_t i = 0; i < path.pieces.size(); ++i) {
        const auto& piece = kept_scaled[i];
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
        const double speed = m.speed / h;  // |dC/du|, scaled
        const auto j = piece.jet(m.x), scaled_jet = kept_scaled[i].jet(m.x);
        const double u = piece.parameter(m.x);
        const std::string where = "u = " + number_text(u) + ", position [" + number_text(j.value[0]) + ", " +
                                  number_text(j.value[1]) + ", " + number_text(j.value[2]) + "]";
        const std::string range = "u in [" + number_text(piece.begin) + ", " + number_text(piece.end) + "]";
        // The smallest |dC/dx| a piece may have, except where it is zero at a stop.
        const double smallest = std::scalbn(kSmallestPathSpeed, -e);
        if (speed < 1e-12 * largest) {
            // C' vanishes: a cusp unless C'' vanishes too (a straight stop of the parameterisation).
            const double second = norm(vec(scaled_jet.d2)), third = norm(vec(scaled_jet.d3));
            if (second > 1e-6 * third) {
                source.fail(key, "the path has a cusp at " + where +
                                                 ": its direction reverses there, so the velocity would jump; "
                                                 "move the control points apart");
            }
            if (m.largest < smallest) {
                source.fail(key, "the path is too small for double precision at its piece on " + range +
                                     ": its derivative |dC/dx| stays below 1e-150 length units (" +
                                     magnitude_text(std::scalbn(static_cast<long double>(m.largest), e)) +
                                     "), where its square would underflow; choose smaller units, or space the "
                                     "control points more evenly");
            }
        } else if (m.speed < smallest) {
            const long double lowest = std::scalbn(static_cast<long double>(m.speed), e);
            source.fail(key, "the path is too small for double precision at its piece on " + range +
                                 ": its derivative |dC/dx| falls to " + magnitude_text(lowest) + " length units at " +
                                 where + ", below the 1e-150 where its square would underflow; choose smaller units, "
                                 "or space the control points more evenly");
        } else if (speed < 0.05 * mean_speed) {
            warnings.push_back(source.diagnose(Severity::warning, key,
                                               "near cusp at " + where + ": |C'(u)| = " + number_text(std::scalbn(speed, e)) +
                                                   " is below 5% of the path's mean " +
                                                   number_text(std::scalbn(mean_speed, e))));
        }
    }
    // The pieces dropped have no derivative coefficients of any size (their |C'| is 0 at the
    // ends and at its stationary points), so the kept path scales by the same e, and these
    // are path_piece_speeds(path).
    std::vector<PieceSpeeds> speeds;
    for (const SpeedMinimum& m : kept_minima) speeds.push_back(unscaled(m, e));
    return speeds;
}

}  // namespace scriptmotion
