#pragma once
// What a user needs to know about a motion before sampling it (`scriptmotion info`): its time
// range, path length, spans, and the extremes of speed, acceleration, angular speed and
// angular acceleration, each with the time where it occurs.
//
// The extremes are sampled (at least 64 samples per timing piece and 4096 in all) and each
// sampled local extreme is refined by golden-section search to 1e-12 of the duration in time
// (past 65536 samples, the 1024 best of each quantity). Where a quantity jumps (at a knot) the
// extreme is its one-sided limit there. At most kMaxSummarySamples samples are taken: a
// repeated timing whose cycles are alike is sampled over its first cycle alone when the whole
// would take more than 65536 (the times given are then in the first cycle); beyond the bound
// the summary is refused (SummaryTooLarge).
//
// A body of a scene is summarised from its world states over the scene's time range, 64
// samples between consecutive breakpoints of it and of the bodies it depends on
// (Scene::breakpoints). Its path and timing figures are its own motion's; its curvature is the
// world trajectory's, |v x a| / |v|^3. Of its sampled local extremes, the best of each quantity
// and at most 3 rivals that could beat it are refined (scriptmotion(1) info), so that a plateau
// or rounding noise costs one refinement, not one per sample.

#include <scriptmotion/base/progress.hpp>
#include <scriptmotion/base/units.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/summary/timing_report.hpp>

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace scriptmotion {

class Scene;

/// An extreme value of a quantity and where it occurs.
struct Extreme {
    double value = 0;  ///< the extreme value
    double time = 0;   ///< [T] where it occurs
    Vec3 position;     ///< [L] the body's position then
};

/// The summary of a motion.
struct MotionSummary {
    LengthUnit length_unit = LengthUnit::m;  ///< L, the spec's units.length; T is the second
    double start_time = 0, end_time = 0;  ///< [T]
    double path_length = 0;               ///< [L]
    std::size_t path_spans = 0;           ///< polynomial pieces of the path
    std::size_t timing_spans = 0;         ///< polynomial pieces of one timing cycle
    int repeat = 1;                       ///< timing cycles
    Extreme min_speed, max_speed;         ///< |v| [L/T]
    Extreme max_acceleration;             ///< |a| [L/T^2]
    Extreme max_angular_speed;            ///< |omega| [rad/T]
    Extreme max_angular_acceleration;     ///< |alpha| [rad/T^2]
    Extreme max_curvature;                ///< curvature of the path at the body's position [1/L]
    std::optional<TimingReport> timing;   ///< timing.fastest: what binds, on the body's own motion (timing_report.hpp)
};

/// The most samples summarize() takes (2^24, a few seconds).
inline constexpr double kMaxSummarySamples = 16777216;

/// A motion that summarize() cannot summarise within kMaxSummarySamples; key_path() names the
/// spec key that makes it so, for a located message: a key of the motion's spec, or, when
/// body() is not empty, of that scene body's (BodySpec::motion).
class SummaryTooLarge : public std::invalid_argument {
public:
    SummaryTooLarge(std::string key_path, const std::string& message, std::string body = {})
        : std::invalid_argument(message), key_path_(std::move(key_path)), body_(std::move(body)) {}
    const std::string& key_path() const { return key_path_; }
    const std::string& body() const { return body_; }

private:
    std::string key_path_;
    std::string body_;
};

/// Summarises a motion (see the header comment for how the extremes are found). Throws
/// SummaryTooLarge for a motion whose many cycles are not alike. `progress`, when given, is
/// told the samples scanned.
MotionSummary summarize(const Motion& motion, Progress* progress = nullptr);

/// Summarises body i of a scene (see the header comment). Throws SummaryTooLarge, naming the
/// body whose key it is, when the body and those it depends on have more than
/// kMaxSummarySamples breakpoints in the range, or as summarize(Motion) does. `progress` as
/// summarize(Motion)'s.
MotionSummary summarize(const Scene& scene, std::size_t i, Progress* progress = nullptr);

/// Every body's summary, in the file's order: summarize(scene, i) for each i, at a cost that
/// grows with the bodies, not with bodies times the depth of their chains (the bodies on one
/// sample grid are swept together and each body is evaluated once per time). Throws as
/// summarize(scene, i) does, for the first body in the file's order. `progress` as
/// summarize(Motion)'s.
std::vector<MotionSummary> summarize_bodies(const Scene& scene, Progress* progress = nullptr);

}  // namespace scriptmotion
