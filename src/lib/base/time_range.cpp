#include <scriptmotion/base/time_range.hpp>

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace scriptmotion {

double end_tolerance(TimeWindow range) {
    const double largest = std::max(std::abs(range.t0), std::abs(range.t1));
    return kEndUlps * (std::nextafter(largest, std::numeric_limits<double>::infinity()) - largest);
}

double time_in_range(TimeWindow range, std::string_view what, double t, OutsideRange outside, const std::string& name) {
    const double t0 = range.t0, t1 = range.t1;
    if (t >= t0 && t <= t1) return t;
    const double tolerance = end_tolerance(range);
    if (t < t0 && (t0 - t <= tolerance || outside == OutsideRange::clamp)) return t0;
    if (t > t1 && (t - t1 <= tolerance || outside == OutsideRange::clamp)) return t1;
    throw ArgumentError({parameter(name), " = " + number_text(t) + " is outside " + std::string(what) + " time range [" +
                                              number_text(t0) + ", " + number_text(t1) + "]"});
}

TimeWindow checked_window(TimeWindow range, std::string_view what, std::optional<double> from, std::optional<double> to,
                          OutsideRange outside) {
    TimeWindow w = range;
    if (from) w.t0 = time_in_range(range, what, *from, outside, "from");
    if (to) w.t1 = time_in_range(range, what, *to, outside, "to");
    const double given_t0 = from.value_or(w.t0), given_t1 = to.value_or(w.t1);
    if (given_t0 > given_t1) {  // snapping and clamping keep the order: the given times decide
        throw ArgumentError({parameter("from"), " " + number_text(given_t0) + " is after ", parameter("to"),
                             " " + number_text(given_t1)});
    }
    return w;
}

}  // namespace scriptmotion
