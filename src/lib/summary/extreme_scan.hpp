#pragma once
// The extreme finder of `scriptmotion info` (summary.hpp's header comment says how it samples
// and refines), shared by the summary and the fastest timing's report (timing_report.hpp).

#include <scriptmotion/base/progress.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/summary/summary.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace scriptmotion::extreme_scan {

// Up to this many samples every sampled local extreme is refined (as info always did); a
// longer scan refines only the kKept best of each quantity, so that its cost stays linear.
inline constexpr std::size_t kRefineAll = 65536;
inline constexpr std::size_t kKept = 1024;

/// One quantity of a Sample to find the extreme of (sign +1: maximum, -1: minimum).
template <class Sample>
struct QuantityOf {
    double (*f)(const Sample&);
    double sign;
    Extreme* result;
};
/// A quantity of a motion's State.
using Quantity = QuantityOf<State>;

// The sample times of a scan: time(i) for i in [0, count).
class Grid {
public:
    virtual ~Grid() = default;
    virtual std::size_t count() const = 0;
    virtual double time(std::size_t i) const = 0;
};

// count times evenly over [t0, t1], the first t0 and the last t1.
class EvenGrid : public Grid {
public:
    EvenGrid(double t0, double t1, std::size_t count) : t0_(t0), t1_(t1), count_(count) {}
    std::size_t count() const override { return count_; }
    double time(std::size_t i) const override {
        return t0_ + (t1_ - t0_) * static_cast<double>(i) / static_cast<double>(count_ - 1);
    }

private:
    double t0_, t1_;
    std::size_t count_;
};

// per times evenly over each of the intervals between consecutive breaks, and the last break.
class PiecewiseGrid : public Grid {
public:
    PiecewiseGrid(std::vector<double> breaks, std::size_t per) : breaks_(std::move(breaks)), per_(per) {}
    const std::vector<double>& breaks() const { return breaks_; }
    std::size_t per() const { return per_; }
    std::size_t count() const override { return per_ * (breaks_.size() - 1) + 1; }
    double time(std::size_t i) const override {
        const std::size_t piece = i / per_, r = i % per_;
        if (piece + 1 >= breaks_.size()) return breaks_.back();
        const double a = breaks_[piece], b = breaks_[piece + 1];
        return a + (b - a) * static_cast<double>(r) / static_cast<double>(per_);
    }

private:
    std::vector<double> breaks_;
    std::size_t per_;
};

// The sampled local extremes of one quantity that are refined: all of them, or (with keep > 0)
// the `keep` best, ties to the earliest.
class Candidates {
public:
    explicit Candidates(std::size_t keep) : keep_(keep) {}
    void add(double score, std::size_t index) {
        list_.push_back({score, index});
        if (keep_ > 0 && list_.size() >= 2 * keep_) prune();
    }
    // The kept sample indices in time order.
    std::vector<std::size_t> indices() {
        if (keep_ > 0) prune();
        std::vector<std::size_t> out;
        out.reserve(list_.size());
        for (const auto& c : list_) out.push_back(c.index);
        std::sort(out.begin(), out.end());
        return out;
    }

private:
    struct Entry {
        double score;
        std::size_t index;
    };
    void prune() {
        if (list_.size() <= keep_) return;
        const auto better = [](const Entry& a, const Entry& b) {
            return a.score > b.score || (a.score == b.score && a.index < b.index);
        };
        std::nth_element(list_.begin(), list_.begin() + static_cast<std::ptrdiff_t>(keep_), list_.end(), better);
        list_.resize(keep_);
    }
    std::size_t keep_;
    std::vector<Entry> list_;
};

// Refines the sampled local extreme at sample i: consider(t) (which returns the score at t) at
// its time, then golden-section search on the bracket of its two neighbours, to `tolerance` in
// time or until the bracket cannot shrink.
template <class Consider>
void refine(Consider& consider, const Grid& grid, std::size_t i, double tolerance) {
    const double golden = (std::sqrt(5.0) - 1) / 2;
    const std::size_t count = grid.count();
    consider(grid.time(i));
    double a = grid.time(i == 0 ? 0 : i - 1), b = grid.time(i + 1 == count ? i : i + 1);
    double c = b - golden * (b - a), d = a + golden * (b - a);
    double fc = consider(c), fd = consider(d);
    // (at a time far larger than the bracket, rounding stops it shrinking before tolerance)
    while (b - a > tolerance && a < c && c < d && d < b) {
        if (fc > fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - golden * (b - a);
            fc = consider(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + golden * (b - a);
            fd = consider(d);
        }
    }
}

// What scan() samples, a motion's states: next() warm-started along the scan, at() alone.
class MotionStates {
public:
    explicit MotionStates(const Motion& motion) : motion_(&motion) {}
    State next(double t) { return motion_->at(t, hint_); }
    State at(double t) const { return motion_->at(t); }

private:
    const Motion* motion_;
    SampleHint hint_;
};

// The extreme of each quantity over the grid: the samples, streamed in order (nothing per
// sample is kept), then each sampled local extreme refined by golden-section search on the
// bracket of its two neighbours, to `tolerance` in time or until the bracket cannot shrink.
// States gives next(t) (warm-started, in order) and at(t), each a Sample with a .position.
// progress, if not null, is told of every 4096 samples and of the end.
template <class States, class Sample = decltype(std::declval<States&>().next(0.0))>
void scan(States states, const Grid& grid, double tolerance, const std::vector<QuantityOf<Sample>>& quantities,
          Progress* progress = nullptr) {
    const std::size_t count = grid.count(), n = quantities.size();
    std::vector<Candidates> candidates(n, Candidates(count <= kRefineAll ? 0 : kKept));
    // Scores (sign * value) of samples i - 1, i and i + 1 of each quantity.
    std::vector<double> before(n), here(n), after(n);
    const auto score = [&](std::vector<double>& out, std::size_t i) {
        const Sample s = states.next(grid.time(i));
        for (std::size_t q = 0; q < n; ++q) out[q] = quantities[q].sign * quantities[q].f(s);
    };
    score(here, 0);
    for (std::size_t i = 0; i < count; ++i) {
        if (i + 1 < count) score(after, i + 1);
        for (std::size_t q = 0; q < n; ++q) {
            const bool left_ok = i == 0 || here[q] >= before[q];
            const bool right_ok = i + 1 == count || here[q] >= after[q];
            if (left_ok && right_ok) candidates[q].add(here[q], i);
        }
        std::swap(before, here);
        std::swap(here, after);
        if ((i + 1) % 4096 == 0) advance(progress, double(i + 1), double(count));
    }

    for (std::size_t q = 0; q < n; ++q) {
        const QuantityOf<Sample>& quantity = quantities[q];
        Extreme best;
        double best_score = -INFINITY;
        auto consider = [&](double t) {
            const Sample s = states.at(t);
            const double value = quantity.f(s), signed_value = quantity.sign * value;
            if (signed_value > best_score) {
                best_score = signed_value;
                best = {value, t, s.position};
            }
            return signed_value;
        };
        for (const std::size_t i : candidates[q].indices()) refine(consider, grid, i, tolerance);
        *quantity.result = best;
    }
    advance(progress, double(count), double(count));
}

}  // namespace scriptmotion::extreme_scan
