#include <scriptmotion/summary/summary.hpp>

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/scene/scene.hpp>

#include "summary/extreme_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace scriptmotion {
namespace {

constexpr double kSamplesPerPiece = 64;
constexpr double kMinSamples = 4096;
using namespace extreme_scan;

// Curvature |v x a| / |v|^3 of the trajectory, which is the path's curvature where v != 0.
double curvature(const State& s) {
    const double v = norm(s.velocity);
    if (!(v > 0)) return 0;
    const double cube = v * v * v;
    // |v|^3 under- or overflows for speeds outside about 1e-102 .. 1e102 (and |v x a| can
    // overflow): then the same ratio as |(v/|v|) x a| / |v| / |v|, which stays in range.
    if (cube >= std::numeric_limits<double>::min() && cube <= std::numeric_limits<double>::max()) {
        const double c = norm(cross(s.velocity, s.acceleration)) / cube;
        if (c <= std::numeric_limits<double>::max()) return c;
    }
    return norm(cross(direction(s.velocity), s.acceleration)) / v / v;
}
double speed(const State& s) { return norm(s.velocity); }
double acceleration(const State& s) { return norm(s.acceleration); }
double angular_speed(const State& s) { return norm(s.angular_velocity); }
double angular_acceleration(const State& s) { return norm(s.angular_acceleration); }

// The same for one body of a scene: its world state, the bodies it depends on evaluated (in
// order) into room allocated once.
class SceneBodyStates {
public:
    SceneBodyStates(const Scene& scene, std::size_t body)
        : scene_(&scene), body_(body), order_(scene.evaluation_order(body)), states_(scene.size()),
          hints_(scene.size()) {}
    State next(double t) {
        scene_->at_only(order_, t, states_, hints_);
        return states_[body_];
    }
    State at(double t) {
        scene_->at_only(order_, t, states_);
        return states_[body_];
    }

private:
    const Scene* scene_;
    std::size_t body_;
    std::vector<std::size_t> order_;
    std::vector<State> states_;
    std::vector<SampleHint> hints_;
};

// True when every cycle of a repeated timing is the first one shifted in time: it brings the
// body back where it started on an open path, or on by a whole number of laps on a closed one
// (to rounding).
bool cycles_alike(const Motion& motion) {
    const double advance = motion.timing().cycle_advance(), length = motion.path_length();
    const double laps = motion.closed_path() ? std::round(advance / length) : 0;
    return std::abs(advance - laps * length) <= 8 * std::numeric_limits<double>::epsilon() * std::max(std::abs(advance), length);
}

// The grid of the rotation.through curve over the motion's time range: kSamplesPerPiece
// samples between consecutive knots (more where there are few pieces), at most kMaxSamples.
PiecewiseGrid rotation_grid(const Motion& motion, const QuaternionSpline& rotation) {
    std::vector<double> breaks{motion.start_time()};
    for (const double knot : rotation.knots()) {
        if (knot > breaks.back() && knot < motion.end_time()) breaks.push_back(knot);
    }
    breaks.push_back(motion.end_time());
    const double pieces = static_cast<double>(breaks.size() - 1);
    const double per = std::max({1.0, std::ceil(kMinSamples / pieces),
                                 std::min(kSamplesPerPiece, std::floor(kMaxSummarySamples / pieces))});
    return PiecewiseGrid(std::move(breaks), static_cast<std::size_t>(per));
}

// The quantities of a summary: those of the position, those of the rotation, and all of them
// in the order they are scanned.
std::vector<Quantity> linear_quantities(MotionSummary& summary) {
    return {{speed, -1, &summary.min_speed},
            {speed, +1, &summary.max_speed},
            {acceleration, +1, &summary.max_acceleration},
            {curvature, +1, &summary.max_curvature}};
}
std::vector<Quantity> angular_quantities(MotionSummary& summary) {
    return {{angular_speed, +1, &summary.max_angular_speed},
            {angular_acceleration, +1, &summary.max_angular_acceleration}};
}
std::vector<Quantity> all_quantities(MotionSummary& summary) {
    std::vector<Quantity> all = linear_quantities(summary);
    const std::vector<Quantity> angular = angular_quantities(summary);
    all.insert(all.begin() + 3, angular.begin(), angular.end());
    return all;
}

// The figures of a motion that are not sampled: its range, path and timing.
MotionSummary motion_figures(const Motion& motion) {
    MotionSummary summary;
    summary.start_time = motion.start_time();
    summary.end_time = motion.end_time();
    summary.length_unit = motion.length_unit();
    summary.path_length = motion.path_length();
    summary.path_spans = motion.arc_length().path().pieces.size();
    summary.timing_spans = motion.timing().curve().pieces.size();
    summary.repeat = motion.timing().repeat();
    return summary;
}

}  // namespace

MotionSummary summarize(const Motion& motion, Progress* progress) {
    MotionSummary summary = motion_figures(motion);

    const std::vector<Quantity> linear = linear_quantities(summary), angular = angular_quantities(summary);
    const std::vector<Quantity> all = all_quantities(summary);

    const double spans = static_cast<double>(summary.timing_spans);
    const double every_cycle = std::max(kMinSamples, kSamplesPerPiece * spans * summary.repeat + 1);
    const double range = summary.end_time - summary.start_time;
    if (summary.repeat == 1 || every_cycle <= static_cast<double>(kRefineAll)) {
        // Every cycle sampled (one long timing is sampled less densely than 64 per piece).
        const auto count = static_cast<std::size_t>(std::min(every_cycle, kMaxSummarySamples));
        scan(MotionStates(motion), EvenGrid(summary.start_time, summary.end_time, count), 1e-12 * range, all, progress);
    } else if (cycles_alike(motion)) {
        // One cycle shows every extreme, joints included (its start is the right limit at a joint,
        // its end the left limit): times are in the first cycle. rotation.through is not periodic.
        const Motion one = motion.first_cycle();
        const QuaternionSpline* rotation = motion.rotation().get<QuaternionSpline>();
        const auto count = static_cast<std::size_t>(std::min(std::max(kMinSamples, kSamplesPerPiece * spans + 1), kMaxSummarySamples));
        ProgressPart first(progress, 0, rotation ? 2 : 1), second(progress, 1, 2);
        scan(MotionStates(one), EvenGrid(one.start_time(), one.end_time(), count), 1e-12 * (one.end_time() - one.start_time()),
             rotation ? linear : all, first.get());
        if (rotation) scan(MotionStates(motion), rotation_grid(motion, *rotation), 1e-12 * range, angular, second.get());
    } else if (every_cycle <= kMaxSummarySamples) {
        scan(MotionStates(motion), EvenGrid(summary.start_time, summary.end_time, static_cast<std::size_t>(every_cycle)),
             1e-12 * range, all, progress);
    } else {
        throw SummaryTooLarge("timing.repeat",
                              "info would have to sample each of the " + std::to_string(summary.repeat) +
                                  " cycles, since each moves the body on by " + number_text(motion.timing().cycle_advance()) +
                                  " along a path of length " + number_text(summary.path_length) +
                                  (motion.closed_path() ? " (not a whole number of laps)" : " (not back to its start)") +
                                  ", and that is more than " + number_text(kMaxSummarySamples) +
                                  " samples: make each cycle end where it started, or a whole number of laps on, "
                                  "or use fewer cycles");
    }
    summary.timing = timing_report(motion);
    return summary;
}

MotionSummary summarize(const Scene& scene, std::size_t i, Progress* progress) {
    const SceneBody& body = scene.body(i);
    const double t0 = scene.start_time(), t1 = scene.end_time();
    // A body moved by nothing else over its own whole range is a motion alone: its figures
    // are the motion's, found as summarize(motion) finds them (its cycles included).
    if (!body.parent && !body.aim && body.motion.start_time() == t0 && body.motion.end_time() == t1) {
        try {
            return summarize(body.motion, progress);
        } catch (const SummaryTooLarge& e) {
            throw SummaryTooLarge(e.key_path(), e.what(), body.name);
        }
    }
    scene.prepare();  // so that the scan does not allocate per sample
    MotionSummary summary = motion_figures(body.motion);
    summary.start_time = t0;
    summary.end_time = t1;
    summary.length_unit = scene.length_unit();

    // kSamplesPerPiece between the breakpoints of the body and of every body it depends on
    // (more where there are few, fewer where there are very many), at most kMaxSummarySamples.
    const auto max_breaks = static_cast<std::size_t>(kMaxSummarySamples) - 1;
    std::optional<std::vector<double>> inner = scene.breakpoints(i, t0, t1, max_breaks);
    if (!inner) {
        std::string key = scene.body(i).name;
        std::size_t most = 0;
        for (const std::size_t k : scene.dependencies(i)) {
            const auto some = scene.body(k).motion.breakpoints(t0, t1, max_breaks);
            const std::size_t count = some ? some->size() : max_breaks + 1;
            if (count > most) {
                most = count;
                key = scene.body(k).name;
            }
        }
        throw SummaryTooLarge("timing.repeat",
                              "info would have to sample body '" + scene.body(i).name + "' between more than " +
                                  number_text(kMaxSummarySamples) + " breakpoints (its own and those of the bodies " +
                                  "it depends on): use fewer cycles",
                              key);
    }
    std::vector<double> breaks{t0};
    breaks.insert(breaks.end(), inner->begin(), inner->end());
    breaks.push_back(t1);
    const double pieces = static_cast<double>(breaks.size() - 1);
    const double per = std::max({1.0, std::ceil(kMinSamples / pieces),
                                 std::min(kSamplesPerPiece, std::floor(kMaxSummarySamples / pieces))});
    scan(SceneBodyStates(scene, i), PiecewiseGrid(std::move(breaks), static_cast<std::size_t>(per)), 1e-12 * (t1 - t0),
         all_quantities(summary), progress);
    summary.timing = timing_report(body.motion);
    return summary;
}

}  // namespace scriptmotion
