// The times where a motion is not smooth (Motion::breakpoints): the timing's knots of each
// cycle, the crossings of the path's piece joins, and the rotation spline's knots.

#include <scriptmotion/motion/motion.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace scriptmotion {
namespace {

// The x in [lo, hi] where the increasing (sign = 1) or decreasing (sign = -1) f crosses target.
template <typename F>
double bisect(F f, double lo, double hi, double target, double sign) {
    for (int iteration = 0; iteration < 200; ++iteration) {
        const double mid = lo + (hi - lo) / 2;
        if (mid <= lo || mid >= hi) break;
        if (sign * (f(mid) - target) < 0) lo = mid; else hi = mid;
    }
    return lo + (hi - lo) / 2;
}

}  // namespace

std::optional<std::vector<double>> Motion::breakpoints(double t0, double t1, std::size_t max_count) const {
    // More than max_count: given up at once (a repeat of 1e9 would otherwise take minutes).
    struct TooMany {};
    try {
        std::vector<double> out;
        const auto sort_unique = [&] {
            std::sort(out.begin(), out.end());
            out.erase(std::unique(out.begin(), out.end()), out.end());
        };
        // (a piece's start can also be a path join: duplicates are counted once)
        const auto add = [&](double t) {
            if (!(t > t0 && t < t1)) return;
            out.push_back(t);
            if (out.size() > 2 * max_count) {
                sort_unique();
                if (out.size() > max_count) throw TooMany{};
            }
        };
        const Timing& timing = timing_;
        const auto& pieces = timing.curve().pieces;
        const double begin = timing.begin(), duration = timing.cycle_duration(), advance = timing.cycle_advance();
        const double length = path_length();
        const auto& starts = arc_length_.piece_starts();  // the path's piece joins in s

        int first_cycle = 0, last_cycle = timing.repeat() - 1;
        if (timing.repeat() > 1) {
            const auto cycle = [&](double t) {
                return static_cast<int>(std::clamp(std::floor((t - begin) / duration), 0.0, double(timing.repeat() - 1)));
            };
            first_cycle = cycle(t0);
            last_cycle = cycle(t1);
        }
        // The timing's and the path's breakpoints of cycle k.
        const auto cycle_breakpoints = [&](int k) {
            const double shift_t = k * duration, shift_s = k * advance;
            for (std::size_t j = 0; j < pieces.size(); ++j) {
                const auto& piece = pieces[j];
                const auto t_of = [&](double x) { return piece.jet(x).value[0] + shift_t; };
                const auto s_of = [&](double x) { return piece.jet(x).value[1] + shift_s; };
                add(t_of(0));
                // The part of the piece inside the window (t increases with x).
                if (t_of(1) <= t0 || t_of(0) >= t1) continue;
                const double x0 = t_of(0) < t0 ? bisect(t_of, 0, 1, t0, 1) : 0;
                const double x1 = t_of(1) > t1 ? bisect(t_of, 0, 1, t1, 1) : 1;
                // Split it where s(x) turns (zeros of s', located from a fine scan), then find each
                // path join s = c + m L crossed on each monotone part (m: laps of a closed path).
                std::vector<double> splits{x0};
                constexpr int kScan = 64;
                const auto ds = [&](double x) { return piece.jet(x).d1[1]; };
                for (int i = 0; i < kScan; ++i) {
                    const double xa = x0 + (x1 - x0) * i / kScan, xb = x0 + (x1 - x0) * (i + 1) / kScan;
                    const double da = ds(xa), db = ds(xb);
                    if (da == 0 && i > 0) splits.push_back(xa);
                    if ((da < 0 && db > 0) || (da > 0 && db < 0)) splits.push_back(bisect(ds, xa, xb, 0, da < 0 ? 1 : -1));
                }
                splits.push_back(x1);
                for (std::size_t p = 0; p + 1 < splits.size(); ++p) {
                    const double sa = s_of(splits[p]), sb = s_of(splits[p + 1]);
                    const double lo = std::min(sa, sb), hi = std::max(sa, sb);
                    for (std::size_t c = 0; c + 1 < starts.size(); ++c) {
                        const double m0 = std::ceil((lo - starts[c]) / length), m1 = std::floor((hi - starts[c]) / length);
                        for (double m = m0; m <= m1; ++m) {
                            const double x = bisect(s_of, splits[p], splits[p + 1], starts[c] + m * length, sb >= sa ? 1 : -1);
                            add(t_of(x));
                        }
                    }
                }
            }
        };
        // A cycle strictly inside the window has all its breakpoints in it: their count times the
        // number of such cycles is refused at once when too large, rather than after minutes.
        if (last_cycle - first_cycle > 1) {
            cycle_breakpoints(first_cycle + 1);
            sort_unique();
            const double inner_cycles = static_cast<double>(last_cycle) - first_cycle - 1;
            if (static_cast<double>(out.size()) * inner_cycles > static_cast<double>(max_count)) throw TooMany{};
            out.clear();
        }
        for (int k = first_cycle; k <= last_cycle; ++k) cycle_breakpoints(k);
        if (const QuaternionSpline* rotation = rotation_.get<QuaternionSpline>()) {
            for (double knot : rotation->knots()) add(knot);
        }
        sort_unique();
        if (out.size() > max_count) throw TooMany{};
        return out;
    } catch (const TooMany&) {
        return std::nullopt;
    }
}

std::vector<double> Motion::breakpoints(double t0, double t1) const {
    return *breakpoints(t0, t1, std::numeric_limits<std::size_t>::max() / 2);
}

}  // namespace scriptmotion
