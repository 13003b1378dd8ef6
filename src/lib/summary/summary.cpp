#include <scriptmotion/summary/summary.hpp>

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/scene/scene.hpp>

#include "scene/scene_states.hpp"
#include "summary/extreme_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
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

// A scene body's scan, fed its samples in order by a sweep that evaluates every body sharing
// its grid at each time (so that what they depend on is evaluated once per time). Its sampled
// local extremes are refined as scan() refines them, but only those that could beat the best
// sample: the best (ties to the earliest) and at most kSceneRivals others whose score plus its
// rise above its lower neighbour (four times what a parabola through the three samples rises)
// passes the best by more than 1e-12 of it. A plateau or rounding noise, where every sample is
// a local extreme, is then refined once, not at every sample.
constexpr std::size_t kSceneRivals = 3;

class BodyScan {
public:
    BodyScan(std::size_t body, PiecewiseGrid grid, double tolerance, std::vector<Quantity> quantities)
        : body_(body), grid_(std::move(grid)), tolerance_(tolerance), quantities_(std::move(quantities)),
          before_(quantities_.size()), here_(quantities_.size()), after_(quantities_.size()),
          candidates_(quantities_.size()) {}

    std::size_t body() const { return body_; }
    const PiecewiseGrid& grid() const { return grid_; }

    /// Sample k of the grid (k = 0, 1, ... in turn).
    void feed(std::size_t k, const State& s) {
        for (std::size_t q = 0; q < quantities_.size(); ++q) after_[q] = quantities_[q].sign * quantities_[q].f(s);
        if (k > 0) judge(k - 1, true);
        std::swap(before_, here_);
        std::swap(here_, after_);
        if (k + 1 == grid_.count()) judge(k, false);
    }

    /// Refines the candidates and writes each quantity's result.
    void refine_all(SceneStates& states) {
        for (std::size_t q = 0; q < quantities_.size(); ++q) {
            const Quantity& quantity = quantities_[q];
            Kept& kept = candidates_[q];
            Extreme best;
            double best_score = -INFINITY;
            auto consider = [&](double t) {
                const State s = states.world(body_, t);
                const double value = quantity.f(s), signed_value = quantity.sign * value;
                if (signed_value > best_score) {
                    best_score = signed_value;
                    best = {value, t, s.position};
                }
                return signed_value;
            };
            for (const std::size_t i : chosen(kept)) refine(consider, grid_, i, tolerance_);
            *quantity.result = best;
        }
    }

private:
    struct Candidate {
        double score, rise;
        std::size_t index;
    };
    // Sample k (here_) against its neighbours (before_ when k > 0, after_ when `right`).
    void judge(std::size_t k, bool right) {
        for (std::size_t q = 0; q < quantities_.size(); ++q) {
            const bool left_ok = k == 0 || here_[q] >= before_[q];
            const bool right_ok = !right || here_[q] >= after_[q];
            if (!(left_ok && right_ok)) continue;
            double rise = 0;
            if (k > 0) rise = std::max(rise, here_[q] - before_[q]);
            if (right) rise = std::max(rise, here_[q] - after_[q]);
            add(candidates_[q], {here_[q], rise, k});
        }
    }
    // Keeps the best candidate and its rivals (pruned as it goes: a rival of the best so far is
    // only less likely to be one of the final best's), so that a long scan keeps little.
    struct Kept {
        std::optional<Candidate> top;
        std::vector<Candidate> rivals;
    };
    static void add(Kept& kept, const Candidate& c) {
        if (!kept.top) {
            kept.top = c;
            return;
        }
        if (c.score > kept.top->score) {
            kept.rivals.push_back(*kept.top);
            kept.top = c;
        } else {
            kept.rivals.push_back(c);
        }
        if (kept.rivals.size() >= 64) prune(kept);
    }
    static void prune(Kept& kept) {
        const double best = kept.top->score, margin = 1e-12 * std::abs(best);
        std::erase_if(kept.rivals, [&](const Candidate& c) { return !(c.score + c.rise > best + margin); });
        const auto higher = [](const Candidate& a, const Candidate& b) {
            return a.score + a.rise > b.score + b.rise || (a.score + a.rise == b.score + b.rise && a.index < b.index);
        };
        if (kept.rivals.size() > kSceneRivals) {
            std::nth_element(kept.rivals.begin(), kept.rivals.begin() + kSceneRivals, kept.rivals.end(), higher);
            kept.rivals.resize(kSceneRivals);
        }
    }
    // The candidates refined, in time order.
    static std::vector<std::size_t> chosen(Kept& kept) {
        if (!kept.top) return {};
        prune(kept);
        std::vector<std::size_t> out{kept.top->index};
        for (const Candidate& c : kept.rivals) out.push_back(c.index);
        std::sort(out.begin(), out.end());
        return out;
    }

    std::size_t body_;
    PiecewiseGrid grid_;
    double tolerance_;
    std::vector<Quantity> quantities_;
    std::vector<double> before_, here_, after_;
    std::vector<Kept> candidates_;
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

namespace {

// A body moved by nothing else over its own whole range is a motion alone: its figures are the
// motion's, found as summarize(motion) finds them (its cycles included).
bool motion_alone(const Scene& scene, std::size_t i) {
    const SceneBody& body = scene.body(i);
    return !body.parent && !body.aim && body.motion.start_time() == scene.start_time() &&
           body.motion.end_time() == scene.end_time();
}

MotionSummary alone_summary(const Scene& scene, std::size_t i, Progress* progress = nullptr) {
    try {
        return summarize(scene.body(i).motion, progress);
    } catch (const SummaryTooLarge& e) {
        throw SummaryTooLarge(e.key_path(), e.what(), scene.body(i).name);
    }
}

// Body i's figures into summary, and its scan: kSamplesPerPiece between the breakpoints of the
// body and of every body it depends on (more where there are few, fewer where there are very
// many), at most kMaxSummarySamples.
BodyScan body_scan(const Scene& scene, std::size_t i, MotionSummary& summary) {
    const SceneBody& body = scene.body(i);
    const double t0 = scene.start_time(), t1 = scene.end_time();
    summary = motion_figures(body.motion);
    summary.timing = timing_report(body.motion);  // on its own motion, where its limits apply
    summary.start_time = t0;
    summary.end_time = t1;
    summary.length_unit = scene.length_unit();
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
    return BodyScan(i, PiecewiseGrid(std::move(breaks), static_cast<std::size_t>(per)), 1e-12 * (t1 - t0),
                    all_quantities(summary));
}

// Samples every scan, those on the same grid together, time by time, then refines them.
// `progress` is told the samples taken, every 4096 of them.
void sweep(SceneStates& states, std::vector<BodyScan>& scans, Progress* progress) {
    std::map<std::pair<std::vector<double>, std::size_t>, std::vector<BodyScan*>> groups;
    for (BodyScan& scan : scans) groups[{scan.grid().breaks(), scan.grid().per()}].push_back(&scan);
    double total = 0, done = 0;
    for (const BodyScan& scan : scans) total += static_cast<double>(scan.grid().count());
    for (auto& [key, group] : groups) {
        const PiecewiseGrid& grid = group.front()->grid();
        for (std::size_t k = 0; k < grid.count(); ++k) {
            const double t = grid.time(k);
            for (BodyScan* scan : group) scan->feed(k, states.world(scan->body(), t));
            done += static_cast<double>(group.size());
            if ((k + 1) % 4096 == 0) advance(progress, done, total);
        }
    }
    for (BodyScan& scan : scans) scan.refine_all(states);
    advance(progress, total, total);
}

std::size_t states_capacity(const Scene& scene) { return std::max<std::size_t>(4096, 4 * scene.size()); }

}  // namespace

MotionSummary summarize(const Scene& scene, std::size_t i, Progress* progress) {
    if (motion_alone(scene, i)) return alone_summary(scene, i, progress);
    scene.prepare();  // so that the scan does not allocate per sample
    MotionSummary summary;
    std::vector<BodyScan> scans{body_scan(scene, i, summary)};
    SceneStates states(scene, states_capacity(scene));
    sweep(states, scans, progress);
    return summary;
}

std::vector<MotionSummary> summarize_bodies(const Scene& scene, Progress* progress) {
    std::vector<MotionSummary> out(scene.size());  // (the scans write into it: never resized)
    std::vector<BodyScan> scans;
    std::map<std::size_t, std::size_t> alone;  // a built motion -> the first body alone on it
    for (std::size_t i = 0; i < scene.size(); ++i) {
        if (!motion_alone(scene, i)) {
            scans.push_back(body_scan(scene, i, out[i]));
        } else if (const auto same = alone.find(scene.body(i).motion_of); same != alone.end()) {
            out[i] = out[same->second];  // one motion alone (a YAML alias): the same figures
        } else {
            ProgressPart part(progress, i, scene.size());  // (the sweep below then takes the rest)
            out[i] = alone_summary(scene, i, part.get());
            alone.emplace(scene.body(i).motion_of, i);
        }
    }
    if (scans.empty()) return advance(progress, 1, 1), out;
    scene.prepare();
    SceneStates states(scene, states_capacity(scene));
    sweep(states, scans, progress);
    return out;
}

}  // namespace scriptmotion
