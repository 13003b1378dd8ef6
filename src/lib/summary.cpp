#include <scriptmotion/summary.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vector>

namespace scriptmotion {
namespace {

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

// The extreme of f (sign +1: maximum, -1: minimum) over the samples, each sampled local
// extreme refined by golden-section search on the bracket of its two neighbours.
Extreme extreme(const Motion& motion, const std::vector<double>& times, const std::vector<double>& values,
                const std::function<double(const State&)>& f, double sign) {
    Extreme best;
    double best_score = -INFINITY;
    auto consider = [&](double t) {
        const State s = motion.at(t);
        const double score = sign * f(s);
        if (score > best_score) {
            best_score = score;
            best = {f(s), t, s.position};
        }
        return score;
    };
    // 1e-12 of the time range, but no finer than the spacing of doubles there (start >>
    // duration), where the bracket below could shrink no further.
    const double t_end = motion.end_time(), spacing = std::nextafter(std::abs(t_end) + std::abs(motion.start_time()), INFINITY) -
                                                      (std::abs(t_end) + std::abs(motion.start_time()));
    const double tolerance = std::max(1e-12 * (t_end - motion.start_time()), 4 * spacing);
    for (std::size_t i = 0; i < times.size(); ++i) {
        const double here = sign * values[i];
        const bool left_ok = i == 0 || here >= sign * values[i - 1];
        const bool right_ok = i + 1 == times.size() || here >= sign * values[i + 1];
        if (!(left_ok && right_ok)) continue;
        consider(times[i]);
        double a = times[i == 0 ? 0 : i - 1], b = times[i + 1 == times.size() ? i : i + 1];
        const double golden = (std::sqrt(5.0) - 1) / 2;
        double c = b - golden * (b - a), d = a + golden * (b - a);
        double fc = consider(c), fd = consider(d);
        while (b - a > tolerance) {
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
    return best;
}

}  // namespace

MotionSummary summarize(const Motion& motion) {
    MotionSummary summary;
    summary.start_time = motion.start_time();
    summary.end_time = motion.end_time();
    summary.path_length = motion.path_length();
    summary.path_spans = motion.arc_length().path().pieces.size();
    summary.timing_spans = motion.timing().curve().pieces.size();
    summary.repeat = motion.timing().repeat();

    const std::size_t count = std::max<std::size_t>(4096, 64 * summary.timing_spans * static_cast<std::size_t>(summary.repeat) + 1);
    std::vector<double> times(count);
    std::vector<State> states(count);
    SampleHint hint;
    for (std::size_t i = 0; i < count; ++i) {
        times[i] = summary.start_time + (summary.end_time - summary.start_time) * static_cast<double>(i) / static_cast<double>(count - 1);
        states[i] = motion.at(times[i], hint);
    }
    auto run = [&](const std::function<double(const State&)>& f, double sign) {
        std::vector<double> values(count);
        for (std::size_t i = 0; i < count; ++i) values[i] = f(states[i]);
        return extreme(motion, times, values, f, sign);
    };
    const auto speed = [](const State& s) { return norm(s.velocity); };
    summary.min_speed = run(speed, -1);
    summary.max_speed = run(speed, +1);
    summary.max_acceleration = run([](const State& s) { return norm(s.acceleration); }, +1);
    summary.max_angular_speed = run([](const State& s) { return norm(s.angular_velocity); }, +1);
    summary.max_angular_acceleration = run([](const State& s) { return norm(s.angular_acceleration); }, +1);
    summary.max_curvature = run(curvature, +1);
    return summary;
}

}  // namespace scriptmotion
