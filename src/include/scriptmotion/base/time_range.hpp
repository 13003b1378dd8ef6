#pragma once
// A window of time and the checks that take a time into a time range (a motion's or a
// scene's): below sampling and scenes alike, which both name their range in messages.

#include <optional>
#include <string>
#include <string_view>

namespace scriptmotion {

/// A window [t0, t1] of a time range.
struct TimeWindow {
    double t0 = 0, t1 = 0;  ///< [T]
};

/// What to do with a time outside the time range (scriptmotion(1) --outside).
enum class OutsideRange {
    error,  ///< refuse it (ArgumentError)
    clamp,  ///< take the nearest end instead
};

/// How far past an end a time is still that end, in either mode: kEndUlps ulps of the larger
/// of |t0| and |t1| (an accumulated clock lands a rounding or two past the end).
inline constexpr int kEndUlps = 4;
/// kEndUlps ulps of max(|range.t0|, |range.t1|) [T].
double end_tolerance(TimeWindow range);

/// The time at which to evaluate t: t itself within range; the end within end_tolerance() of
/// it; else the nearest end with OutsideRange::clamp, and with OutsideRange::error an
/// ArgumentError "NAME = t is outside WHAT time range [t0, t1]", NAME being the parameter `name`
/// and WHAT `what` ("the motion's", "the scene's"). A NaN is refused in both modes.
double time_in_range(TimeWindow range, std::string_view what, double t, OutsideRange outside, const std::string& name);

/// The window of scriptmotion(1) --from and --to: from/to, by default the whole range, each
/// taken by time_in_range (naming the parameters "from" and "to"). Throws ArgumentError when
/// from is after to (as given: with OutsideRange::clamp, from = 6, to = 5 past an end at 4 is
/// refused too).
TimeWindow checked_window(TimeWindow range, std::string_view what, std::optional<double> from, std::optional<double> to,
                          OutsideRange outside = OutsideRange::error);

}  // namespace scriptmotion
