#include "builders.hpp"
#include "polynomial.hpp"

#include <algorithm>
#include <cmath>

namespace scriptmotion {
namespace {

Polynomial coordinate(const PolynomialPiece<2>& piece, int i) {
    Polynomial p;
    p.degree = piece.degree;
    for (int k = 0; k <= piece.degree; ++k) p.c[k] = piece.coefficients[k][i];
    return p;
}

// A single polynomial piece over time [start, start + duration] with s given in x.
// s_end: the exact value at the end (the power-basis sum may round away from it).
PiecewisePolynomial<2> single_piece(double start, double duration, std::array<double, 4> s, double s_end) {
    PolynomialPiece<2> piece;
    piece.degree = 3;
    piece.begin = 0;
    piece.end = 1;
    piece.coefficients[0] = {start, s[0]};
    piece.coefficients[1] = {duration, s[1]};
    piece.coefficients[2] = {0, s[2]};
    piece.coefficients[3] = {0, s[3]};
    piece.end_value = {start + duration, s_end};
    piece.has_end_value = true;
    PiecewisePolynomial<2> curve;
    curve.degree = 3;
    curve.pieces.push_back(piece);
    return curve;
}

PiecewisePolynomial<2> timing_bspline(const TimingSpec& spec, double scale, const SourceMap& source,
                                      Diagnostics& warnings) {
    const std::string key = "timing.bspline";
    BSpline<2> spline;
    spline.degree = spec.degree;
    spline.knots = checked_knots(spec.degree, spec.points.size(), spec.knots, key, source, warnings);
    for (const auto& p : spec.points) spline.points.push_back({p[0], p[1] * scale});
    return to_piecewise(spline);
}

// The article's "physically meaningful" rule, exactly per piece: min t'(v) > 0 (math.md 2.2),
// and s(v) within [0, length] (1e-9 x length of slack).
void check_velocity_curve(const PiecewisePolynomial<2>& curve, double length, const std::string& key,
                          const SourceMap& source, Diagnostics& warnings) {
    const double mean_slope = (curve.pieces.back().jet(1).value[0] - curve.pieces.front().jet(0).value[0]) /
                              static_cast<double>(curve.pieces.size());
    const double slack = 1e-9 * length;
    bool reverses = false;
    for (const auto& piece : curve.pieces) {
        const Polynomial t = coordinate(piece, 0), s = coordinate(piece, 1);
        const Polynomial dt = t.derivative(), ds = s.derivative();
        std::vector<double> where = real_roots(dt.derivative(), 0, 1);
        where.push_back(0);
        where.push_back(1);
        for (double x : where) {
            if (!(dt(x) > 1e-9 * mean_slope)) {
                source.fail(key, "time must increase strictly along the velocity spline, but dt/dv = " +
                                     number_text(dt(x) / (piece.end - piece.begin)) + " at v = " +
                                     number_text(piece.parameter(x)) + " (t = " + number_text(t(x)) +
                                     "): make the t values of the control points strictly increasing");
            }
        }
        std::vector<double> slowest = real_roots(ds.derivative(), 0, 1);
        slowest.push_back(0);
        slowest.push_back(1);
        for (double x : slowest) reverses = reverses || ds(x) < 0;
        std::vector<double> extremes = real_roots(ds, 0, 1);
        extremes.push_back(0);
        extremes.push_back(1);
        for (double x : extremes) {
            const double value = s(x);
            if (value < -slack || value > length + slack) {
                source.fail(key, "s = " + number_text(value) + " at t = " + number_text(t(x)) +
                                     " leaves the path, whose length is " + number_text(length) +
                                     " (s must stay within [0, length])");
            }
        }
    }
    if (reverses) {
        warnings.push_back(source.diagnose(Severity::warning, key,
                                           "s(t) decreases somewhere: the body reverses along the path"));
    }
}

}  // namespace

Timing build_timing(const TimingSpec& spec, double length, const SourceMap& source, Diagnostics& warnings) {
    if (spec.repeat != 1) source.fail("timing.repeat", "'timing.repeat' is not supported yet");
    const double scale = spec.distance_fraction ? length : 1.0;
    PiecewisePolynomial<2> curve;
    std::string key;
    switch (spec.form) {
        case TimingSpec::Form::bspline:
            key = "timing.bspline";
            curve = timing_bspline(spec, scale, source, warnings);
            break;
        case TimingSpec::Form::through:
            source.fail("timing.through", "'timing.through' is not supported yet");
        case TimingSpec::Form::constant_speed:
            key = "timing.constant_speed";
            if (!(spec.duration > 0)) source.fail(key + ".duration", "duration must be > 0, found " + number_text(spec.duration));
            curve = single_piece(spec.start, spec.duration, {0, length, 0, 0}, length);
            break;
        case TimingSpec::Form::ease_in_out:
            key = "timing.ease_in_out";
            if (!(spec.duration > 0)) source.fail(key + ".duration", "duration must be > 0, found " + number_text(spec.duration));
            curve = single_piece(spec.start, spec.duration, {0, 0, 3 * length, -2 * length}, length);  // L (3x^2 - 2x^3)
            break;
    }
    check_velocity_curve(curve, length, key, source, warnings);
    return Timing(std::move(curve));
}

}  // namespace scriptmotion
