#include "timing/timing_builder.hpp"
#include "curve/knots.hpp"
#include "spec/numeric_range.hpp"
#include "curve/cubic_interpolation.hpp"
#include "curve/piecewise_eval.hpp"
#include "curve/piece_polynomial.hpp"
#include "curve/polynomial.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/curve/bspline.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace scriptmotion {
namespace {

// A single polynomial piece over time [start, end] with s given in x, end = start + duration
// rounded. s_end: the exact value at the end (the power-basis sum may round away from it).
// t'(x) is end - start, the duration the piece really spans, not `duration`: Timing::at finds
// x from the piece's ends, so the speed s'/t' is then the derivative of the position it gives.
PiecewisePolynomial<2> single_piece(double start, double duration, std::array<double, 4> s, double s_end) {
    const double end = start + duration;
    PolynomialPiece<2> piece;
    piece.degree = 3;
    piece.begin = 0;
    piece.end = 1;
    piece.coefficients[0] = {start, s[0]};
    piece.coefficients[1] = {end - start, s[1]};
    piece.coefficients[2] = {0, s[2]};
    piece.coefficients[3] = {0, s[3]};
    piece.end_value = {end, s_end};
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

// How a timing's pieces are named in messages: the whole spline, or for `through` forms the
// keys each piece joins ("timing.through[2]", " between keys 2 and 3").
struct PieceNames {
    std::string key;          // the timing, e.g. "timing.bspline"
    std::string keys;         // `through` forms: the list of keys ("timing.through", "keys"); else empty
    std::string piece_key(std::size_t j) const { return keys.empty() ? key : keys + "[" + std::to_string(j) + "]"; }
    std::string between(std::size_t j) const {
        return keys.empty() ? "" : ", between keys " + std::to_string(j) + " and " + std::to_string(j + 1) + ",";
    }
    std::string within(std::size_t j) const {
        return keys.empty() ? "" : " (between keys " + std::to_string(j) + " and " + std::to_string(j + 1) + ")";
    }
};

// The time scale of every piece (NUMERIC RANGE): dt/dx, x the piece's own variable in [0, 1],
// within [kShortestTime, kLongestTime] wherever it is positive (a zero or negative dt/dx is
// the monotonicity rule's, below), found exactly at the roots of t'' and the ends. Checked
// first: an overflowed piece (NaN coefficients) must not reach the messages below.
void check_time_scale(const PiecewisePolynomial<2>& curve, const PieceNames& names, const SourceMap& source) {
    for (std::size_t j = 0; j < curve.pieces.size(); ++j) {
        const auto& piece = curve.pieces[j];
        const PiecePolynomial dt = piece_coordinate(piece, 0).derivative();
        double lo = INFINITY, hi = -INFINITY;
        bool overflowed = false;  // a NaN coefficient
        const auto take = [&](double x) {
            const double v = dt(x);
            overflowed = overflowed || std::isnan(v);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        };
        for_each_root(dt.derivative(), take);
        take(0);
        take(1);
        if (overflowed) hi = NAN;
        if (hi < INFINITY && !(hi > kLongestTime) && !(lo > 0 && lo < kShortestTime)) continue;  // (the messages' text only where one fails)
        // The ends as given (a jet would sum an overflowed coefficient into them).
        const double t0 = piece.coefficients[0][0], t1 = piece.has_end_value ? piece.end_value[0] : piece.jet(1).value[0];
        bool linear = true;  // t(x) linear: dt/dx is the piece's duration
        for (int k = 2; k <= piece.degree; ++k) linear = linear && piece.coefficients[k][0] == 0;
        std::string which, key = names.key;  // "keys 2 and 3 (t from 1 to 1.5)", or the spline's piece
        if (names.keys.empty()) {
            which = "the velocity spline's piece on v in [" + number_text(piece.begin) + ", " + number_text(piece.end) + "]";
        } else {
            which = "keys " + std::to_string(j) + " and " + std::to_string(j + 1) + " (t from " + number_text(t0) +
                    " to " + number_text(t1) + ")";
            key = names.keys + "[" + std::to_string(j + 1) + "]";
        }
        const std::string why = linear ? " a double holds for a timing piece (the jerk takes 1/duration^5, which would "
                                       : " a double holds for a timing piece (the jerk takes 1/(dt/dx)^5, which would ";
        const std::string rate = " time units (x the piece's own variable in [0, 1])";
        if (!(hi < INFINITY)) {
            source.fail(key, which + (linear ? " are farther apart in time than a double holds"
                                             : " overflows a double: its control points' t values or its knots span "
                                               "too wide a range of sizes") +
                                 "; choose larger time units");
        }
        if (hi > kLongestTime) {
            source.fail(key, which + (linear ? " are " + magnitude_text(hi) + " time units apart"
                                             : " runs at dt/dx up to " + magnitude_text(hi) + rate) +
                                 ", above the 1e60" + why + "underflow); choose larger time units");
        }
        if (lo > 0 && lo < kShortestTime) {
            source.fail(key, which + (linear ? " are only " + magnitude_text(lo) + " time units apart"
                                             : " runs at dt/dx down to " + magnitude_text(lo) + rate) +
                                 ", below the 1e-60" + why + "overflow); choose smaller time units");
        }
    }
}

// The article's "physically meaningful" rule, exactly per piece: min t'(v) > 0 (scriptmotion-spec(5) TIMING),
// and s(v) within [0, length] (1e-9 x length of slack) unless the path is closed; the extremes
// of s and of ds/dv are found exactly as the roots of their derivatives.
void check_velocity_curve(const PiecewisePolynomial<2>& curve, double length, bool closed_path,
                          const PieceNames& names, const SourceMap& source, Diagnostics& warnings) {
    check_time_scale(curve, names, source);
    const double mean_slope = (curve.pieces.back().jet(1).value[0] - curve.pieces.front().jet(0).value[0]) /
                              static_cast<double>(curve.pieces.size());
    const double slack = 1e-9 * length;
    std::optional<std::size_t> reverses;  // the first piece where s decreases
    double reverse_time = 0;
    for (std::size_t j = 0; j < curve.pieces.size(); ++j) {
        const auto& piece = curve.pieces[j];
        const PiecePolynomial t = piece_coordinate(piece, 0), s = piece_coordinate(piece, 1);
        const PiecePolynomial dt = t.derivative(), ds = s.derivative();
        const auto increasing = [&](double x) {
            if (!(dt(x) > 1e-9 * mean_slope)) {
                source.fail(names.key, "time must increase strictly along the velocity spline, but dt/dv = " +
                                           number_text(dt(x) / (piece.end - piece.begin)) + " at v = " +
                                           number_text(piece.parameter(x)) + " (t = " + number_text(t(x)) +
                                           "): make the t values of the control points strictly increasing");
            }
        };
        for_each_root(dt.derivative(), increasing);
        increasing(0);
        increasing(1);
        if (!reverses) {
            // Where s starts to decrease: the start of the first interval between the cuts 0,
            // the roots of ds/dv and 1 on which it is negative (a double root, a stop, is not a reversal).
            const auto interval = [&](double a, double b) {
                if (!reverses && b > a && ds((a + b) / 2) < 0) {
                    reverses = j;
                    reverse_time = t(a);
                }
            };
            double a = 0;
            for_each_root(ds, [&](double x) { interval(a, x), a = x; });
            interval(a, 1);
        }
        if (closed_path) continue;  // s is taken modulo the length
        const auto within = [&](double x) {
            const double value = x == 1 ? piece.jet(1).value[1] : s(x);
            if (value < -slack || value > length + slack) {
                source.fail(names.piece_key(j), "s = " + number_text(value) + " at t = " + number_text(t(x)) +
                                                    names.between(j) + " leaves the path, whose length is " +
                                                    number_text(length) + " (s must stay within [0, length])");
            }
        };
        for_each_root(ds, within);
        within(0);
        within(1);
    }
    if (reverses) {
        warnings.push_back(source.diagnose(Severity::warning, names.piece_key(*reverses),
                                           "s(t) decreases from t = " + number_text(reverse_time) +
                                               names.within(*reverses) + ": the body reverses along the path"));
    }
}

// constant_speed and ease_in_out: the duration the piece really spans, fl(start + duration)
// - start, must be one a double can hold (NUMERIC RANGE).
void check_duration(double start, double duration, const std::string& key, const SourceMap& source) {
    const double spanned = (start + duration) - start;
    if (!(spanned > 0)) {
        source.fail(key, "the duration " + number_text(duration) + " is lost against the start time " + number_text(start) +
                             ": start + duration rounds to start in double precision, which resolves only " +
                             number_text(std::nextafter(start, INFINITY) - start) +
                             " there; make the duration longer or the start nearer 0");
    }
    if (spanned < kShortestTime) {
        source.fail(key, "the duration " + number_text(duration) +
                             " is below the 1e-60 time units a double holds for a timing piece (the jerk takes "
                             "1/duration^5, which would overflow); choose smaller time units");
    }
    if (!(spanned <= kLongestTime)) {
        source.fail(key, "the duration " + number_text(duration) +
                             " is above the 1e60 time units a double holds for a timing piece (the jerk takes "
                             "1/duration^5, which would underflow); choose larger time units");
    }
}

// timing.through (and the timing of `keys`): s(t) is the C2 cubic through the keys with
// natural or clamped ends, t linear on each piece so that v = t exactly.
PiecewisePolynomial<2> timing_through(const TimingSpec& spec, double scale, double length, bool closed_path,
                                      const std::string& key, const SourceMap& source) {
    const auto& keys = spec.points;
    auto item = [&](std::size_t i) { return key + "[" + std::to_string(i) + "]"; };
    if (keys.size() < 2) source.fail(key, "expected at least 2 (t, s) keys, found " + std::to_string(keys.size()));
    for (std::size_t i = 1; i < keys.size(); ++i) {
        if (!(keys[i][0] > keys[i - 1][0])) {
            source.fail(item(i), "t = " + number_text(keys[i][0]) + " must be greater than the previous key's t = " +
                                     number_text(keys[i - 1][0]) + " (key times must increase strictly)");
        }
    }
    std::vector<double> t, s;
    for (const auto& k : keys) {
        t.push_back(k[0]);
        s.push_back(k[1] * scale);
    }
    if (!closed_path) {
        const double slack = 1e-9 * length;
        for (std::size_t i = 0; i < keys.size(); ++i) {
            if (s[i] < -slack || s[i] > length + slack) {
                source.fail(item(i), "s = " + number_text(keys[i][1]) + " is outside the path: expected s within [0, " +
                                         number_text(spec.distance_fraction ? 1.0 : length) + "]" +
                                         (spec.distance_fraction ? " (distance: fraction)" : " (the path's length)"));
            }
        }
    }
    CubicEnds ends;
    if (spec.start_speed) ends.start = {true, *spec.start_speed * scale};
    if (spec.end_speed) ends.end = {true, *spec.end_speed * scale};
    const std::vector<double> m = cubic_slopes(t, s, ends);
    PiecewisePolynomial<2> curve;
    curve.degree = 3;
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        const double h = t[i + 1] - t[i];
        const auto c = hermite_coefficients(h, s[i], s[i + 1], m[i], m[i + 1]);
        PolynomialPiece<2> piece;
        piece.degree = 3;
        piece.begin = t[i];
        piece.end = t[i + 1];
        piece.coefficients[0] = {t[i], c[0]};
        piece.coefficients[1] = {h, c[1]};
        piece.coefficients[2] = {0, c[2]};
        piece.coefficients[3] = {0, c[3]};
        piece.end_value = {t[i + 1], s[i + 1]};
        piece.has_end_value = true;
        curve.pieces.push_back(piece);
    }
    return curve;
}

// S' and S'' at one end of the curve (article eqs. 1.4.37, 1.4.38).
std::array<double, 2> end_rates(const PolynomialPiece<2>& piece, double x) {
    const auto j = piece.jet(x);
    const double t1 = j.d1[0];
    return {j.d1[1] / t1, (j.d2[1] * t1 - j.d1[1] * j.d2[0]) / (t1 * t1 * t1)};
}

// timing.repeat: an open path needs a cycle that returns (s_end = s_start); where the speed
// or acceleration at the end of a cycle differs from that at the start, the joint is warned about.
void check_repeat(const PiecewisePolynomial<2>& curve, double length, bool closed_path,
                  const SourceMap& source, Diagnostics& warnings) {
    const std::string key = "timing.repeat";
    const auto first = curve.pieces.front().jet(0).value, last = curve.pieces.back().jet(1).value;
    const double duration = last[0] - first[0];
    if (!closed_path && std::abs(last[1] - first[1]) > 1e-9 * length) {
        source.fail(key, "repeat on an open path needs a cycle that ends where it starts (s_end = s_start), but s goes from " +
                             number_text(first[1]) + " to " + number_text(last[1]) +
                             ": make the timing go out and back, or close the path");
    }
    const auto start = end_rates(curve.pieces.front(), 0), end = end_rates(curve.pieces.back(), 1);
    const double speed_scale = std::max({std::abs(start[0]), std::abs(end[0]), length / duration});
    const double acceleration_scale = std::max({std::abs(start[1]), std::abs(end[1]), length / (duration * duration)});
    std::string jumps;
    if (std::abs(end[0] - start[0]) > 1e-9 * speed_scale) {
        jumps = "the speed ds/dt jumps from " + number_text(end[0]) + " to " + number_text(start[0]);
    }
    if (std::abs(end[1] - start[1]) > 1e-9 * acceleration_scale) {
        jumps += (jumps.empty() ? "" : " and ") + std::string("the acceleration d2s/dt2 jumps from ") +
                 number_text(end[1]) + " to " + number_text(start[1]);
    }
    if (!jumps.empty()) {
        warnings.push_back(source.diagnose(Severity::warning, key,
                                           "the cycles do not join smoothly: where one ends and the next starts, " +
                                               jumps + " (give the timing the same speed and acceleration at both ends)"));
    }
}

}  // namespace

Timing build_timing(const TimingSpec& spec, double length, bool closed_path, const SourceMap& source,
                    Diagnostics& warnings, const std::string& through_key) {
    if (spec.repeat < 1) source.fail("timing.repeat", "expected a number of cycles >= 1, found " + std::to_string(spec.repeat));
    const double scale = spec.distance_fraction ? length : 1.0;
    PiecewisePolynomial<2> curve;
    PieceNames names;
    switch (spec.form) {
        case TimingSpec::Form::bspline:
            names.key = "timing.bspline";
            curve = timing_bspline(spec, scale, source, warnings);
            break;
        case TimingSpec::Form::through:
            names.key = through_key;
            names.keys = through_key;
            curve = timing_through(spec, scale, length, closed_path, through_key, source);
            break;
        case TimingSpec::Form::constant_speed:
            names.key = "timing.constant_speed";
            if (!(spec.duration > 0)) source.fail(names.key + ".duration", "duration must be > 0, found " + number_text(spec.duration));
            check_duration(spec.start, spec.duration, names.key + ".duration", source);
            curve = single_piece(spec.start, spec.duration, {0, length, 0, 0}, length);
            break;
        case TimingSpec::Form::ease_in_out:
            names.key = "timing.ease_in_out";
            if (!(spec.duration > 0)) source.fail(names.key + ".duration", "duration must be > 0, found " + number_text(spec.duration));
            check_duration(spec.start, spec.duration, names.key + ".duration", source);
            curve = single_piece(spec.start, spec.duration, {0, 0, 3 * length, -2 * length}, length);  // L (3x^2 - 2x^3)
            break;
        case TimingSpec::Form::fastest:  // build_motion solves it into a bspline timing first (fastest_timing.hpp)
            throw std::logic_error("build_timing: timing.fastest must be solved by solve_fastest first");
    }
    check_velocity_curve(curve, length, closed_path, names, source, warnings);
    if (spec.repeat > 1) check_repeat(curve, length, closed_path, source, warnings);
    return Timing(std::move(curve), spec.repeat, /*returns=*/!closed_path);
}

Timing checked_timing(PiecewisePolynomial<2> curve, double length, bool closed_path, const SourceMap& source,
                      Diagnostics& warnings) {
    check_velocity_curve(curve, length, closed_path, PieceNames{"timing.bspline", ""}, source, warnings);
    return Timing(std::move(curve), 1, /*returns=*/!closed_path);
}

}  // namespace scriptmotion
