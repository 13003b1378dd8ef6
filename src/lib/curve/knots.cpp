#include "curve/knots.hpp"
#include "spec/numeric_range.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/curve/bspline.hpp>

namespace scriptmotion {
namespace {

std::string jumps_there(int continuity) {
    if (continuity == 0) return "the velocity's direction may jump";
    if (continuity == 1) return "the acceleration jumps";
    return "a derivative of order " + std::to_string(continuity + 1) + " jumps";
}

}  // namespace

std::vector<double> checked_knots(int degree, std::size_t point_count, const std::vector<double>& knots,
                                  const std::string& key, const SourceMap& source, Diagnostics& warnings) {
    if (degree <= 1) {
        source.fail(key + ".degree", "degree " + std::to_string(degree) +
                                         " is not allowed (the velocity would jump at every point): use 2, 3, 4 or 5");
    }
    if (degree > kMaxDegree) {
        source.fail(key + ".degree", "degree " + std::to_string(degree) + " is not supported: degrees 2, 3, 4 and 5 are");
    }
    const std::size_t p = static_cast<std::size_t>(degree);
    if (point_count < p + 1) {
        source.fail(key + ".points", "a degree-" + std::to_string(degree) + " spline needs at least " +
                                         std::to_string(p + 1) + " control points, found " + std::to_string(point_count));
    }
    if (knots.empty()) return clamped_uniform_knots(point_count, degree);

    const std::string where = key + ".knots";
    if (knots.size() != point_count + p + 1) {
        source.fail(where, "expected " + std::to_string(point_count + p + 1) + " knots (control points + degree + 1), found " +
                               std::to_string(knots.size()));
    }
    for (std::size_t i = 1; i < knots.size(); ++i) {
        if (knots[i] < knots[i - 1]) {
            source.fail(where + "[" + std::to_string(i) + "]", "knots must not decrease: " + number_text(knots[i]) +
                                                                   " is less than the previous " + number_text(knots[i - 1]));
        }
    }
    // Multiplicities: at most degree + 1 at the ends, at most degree inside, above 1 a warning.
    const double lo = knots[p], hi = knots[knots.size() - p - 1];
    if (!(hi > lo)) source.fail(where, "the domain [knots[degree], knots[count - degree - 1]] is empty");
    for (std::size_t i = 0; i < knots.size();) {
        std::size_t j = i;
        while (j < knots.size() && knots[j] == knots[i]) ++j;
        const std::size_t multiplicity = j - i;
        const bool at_end = i == 0 || j == knots.size();
        const std::string at = where + "[" + std::to_string(i) + "]";
        if (at_end && multiplicity > p + 1) {
            source.fail(at, "end knot " + number_text(knots[i]) + " has multiplicity " + std::to_string(multiplicity) +
                                ", at most degree + 1 = " + std::to_string(p + 1) + " is allowed");
        }
        const bool interior = knots[i] > lo && knots[i] < hi;
        if (interior && multiplicity > p) {
            source.fail(at, "interior knot " + number_text(knots[i]) + " has multiplicity " + std::to_string(multiplicity) +
                                ", at most the degree " + std::to_string(p) + " is allowed");
        }
        if (interior && multiplicity > 1) {
            warnings.push_back(source.diagnose(
                Severity::warning, at,
                "interior knot " + number_text(knots[i]) + " has multiplicity " + std::to_string(multiplicity) +
                    ": the curve is only C" + std::to_string(degree - static_cast<int>(multiplicity)) +
                    " there, so " + jumps_there(degree - static_cast<int>(multiplicity))));
        }
        i = j;
    }
    // Turning the spline into polynomial pieces takes derivatives that go as 1/span^degree of
    // the knot spans around each piece (NUMERIC RANGE): with spans within [1e-30, 1e30] and
    // points within 1e150 they stay within a double.
    for (std::size_t i = 1; i < knots.size(); ++i) {
        const double span = knots[i] - knots[i - 1];
        if (span == 0) continue;
        if (!(span >= kShortestKnotSpan && span <= kLongestKnotSpan)) {
            source.fail(where + "[" + std::to_string(i) + "]",
                        "knots " + std::to_string(i - 1) + " and " + std::to_string(i) + " are " + magnitude_text(span) +
                            " apart, outside the [1e-30, 1e30] that a double holds for a knot span (turning the "
                            "spline into polynomial pieces takes 1/span^degree); scale all the knots " +
                            (span < kShortestKnotSpan ? "up" : "down") + ", or space them more evenly");
        }
    }
    return knots;
}

}  // namespace scriptmotion
