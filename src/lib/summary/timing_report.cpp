#include <scriptmotion/summary/timing_report.hpp>

#include <scriptmotion/base/number_format.hpp>

#include "summary/extreme_scan.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace scriptmotion {
namespace {

using namespace extreme_scan;

constexpr std::size_t kPartsPerPiece = 64;

// A state with the jerk da/dt, what the limits' quantities are functions of.
struct LimitSample : State {
    Vec3 jerk;  ///< da/dt [L/T^3]
};

// The motion's LimitSamples for scan(): r(t) = R(s(t)) with R(s) = C(u(s)), so
// da/dt = R_sss s'^3 + 3 R_ss s' s'' + R_s s''', and, with w = |C'|, g = C'.C'' (C's
// derivatives in the piece's own variable, as good as any),
// u_s = 1/w, u_ss = -g/w^4, u_sss = (4 g^2/w^6 - (C''.C'' + C'.C''')/w^4)/w.
class LimitStates {
public:
    explicit LimitStates(const Motion& motion) : motion_(&motion) {}
    LimitSample next(double t) { return sample(t, hint_); }
    LimitSample at(double t) const {
        SampleHint hint;
        return sample(t, hint);
    }

private:
    LimitSample sample(double t, SampleHint& hint) const {
        LimitSample out;
        static_cast<State&>(out) = motion_->at(t, hint);
        const bool at_end = t >= motion_->end_time();
        const TimingJet s = motion_->timing().at(t, hint.timing, at_end);
        const ArcLength& arc = motion_->arc_length();
        const PathLocation where = arc.locate(out.distance, hint.arc_length, at_end);
        const auto jet = arc.path().pieces[where.piece].jet(where.x);
        const Vec3 c1{jet.d1[0], jet.d1[1], jet.d1[2]}, c2{jet.d2[0], jet.d2[1], jet.d2[2]}, c3{jet.d3[0], jet.d3[1], jet.d3[2]};
        const double w2 = dot(c1, c1), w = std::sqrt(w2), g = dot(c1, c2);
        const double us = 1 / w, uss = -g / (w2 * w2), usss = (4 * g * g / (w2 * w2 * w2) - (dot(c2, c2) + dot(c1, c3)) / (w2 * w2)) / w;
        const Vec3 rs = c1 * us, rss = c2 * (us * us) + c1 * uss, rsss = c3 * (us * us * us) + c2 * (3 * us * uss) + c1 * usss;
        out.jerk = rsss * (s.speed * s.speed * s.speed) + rss * (3 * s.speed * s.acceleration) + rs * s.jerk;
        return out;
    }

    const Motion* motion_;
    SampleHint hint_;
};

double speed(const LimitSample& s) { return norm(s.velocity); }
double acceleration(const LimitSample& s) { return norm(s.acceleration); }
double jerk(const LimitSample& s) { return norm(s.jerk); }
double angular_speed(const LimitSample& s) { return norm(s.angular_velocity); }
double angular_acceleration(const LimitSample& s) { return norm(s.angular_acceleration); }
template <int Axis>
double axis_speed(const LimitSample& s) { return std::abs(Axis == 0 ? s.velocity.x : Axis == 1 ? s.velocity.y : s.velocity.z); }
template <int Axis>
double axis_acceleration(const LimitSample& s) {
    return std::abs(Axis == 0 ? s.acceleration.x : Axis == 1 ? s.acceleration.y : s.acceleration.z);
}

// A limit to report: its key, axis, value and quantity.
struct Given {
    const char* key;
    int axis;
    double limit;
    double (*f)(const LimitSample&);
};

std::vector<Given> given_limits(const FastestSpec& f) {
    std::vector<Given> out;
    if (f.max_speed) out.push_back({"max_speed", -1, *f.max_speed, speed});
    if (f.max_acceleration) out.push_back({"max_acceleration", -1, *f.max_acceleration, acceleration});
    if (f.max_jerk) out.push_back({"max_jerk", -1, *f.max_jerk, jerk});
    if (f.axis_speed) {
        const std::array<double (*)(const LimitSample&), 3> fs{axis_speed<0>, axis_speed<1>, axis_speed<2>};
        for (int i = 0; i < 3; ++i) out.push_back({"axis_speed", i, (*f.axis_speed)[i], fs[i]});
    }
    if (f.axis_acceleration) {
        const std::array<double (*)(const LimitSample&), 3> fs{axis_acceleration<0>, axis_acceleration<1>, axis_acceleration<2>};
        for (int i = 0; i < 3; ++i) out.push_back({"axis_acceleration", i, (*f.axis_acceleration)[i], fs[i]});
    }
    if (f.max_angular_speed) out.push_back({"max_angular_speed", -1, *f.max_angular_speed, angular_speed});
    if (f.max_angular_acceleration) {
        out.push_back({"max_angular_acceleration", -1, *f.max_angular_acceleration, angular_acceleration});
    }
    return out;
}

std::string point(const Vec3& p) {
    return "[" + number_text(p.x) + "," + number_text(p.y) + "," + number_text(p.z) + "]";
}

std::string limit_json(const LimitReport& l) {
    return "{\"limit\":" + number_text(l.limit) + ",\"value\":" + number_text(l.value) + ",\"t\":" + number_text(l.time) +
           ",\"s\":" + number_text(l.distance) + ",\"u\":" + number_text(l.path_parameter) +
           ",\"position\":" + point(l.position) + ",\"active_fraction\":" + number_text(l.active_fraction) + "}";
}

}  // namespace

std::optional<TimingReport> timing_report(const Motion& motion) {
    if (!motion.fastest_limits()) return std::nullopt;
    const std::vector<Given> given = given_limits(*motion.fastest_limits());
    const double t0 = motion.start_time(), t1 = motion.end_time();
    TimingReport report;
    report.duration = t1 - t0;

    // The breaks: the timing's knots and the path's joins, where a quantity may jump.
    std::vector<double> breaks{t0};
    for (const double b : motion.breakpoints(t0, t1)) breaks.push_back(b);
    breaks.push_back(t1);

    std::vector<Extreme> maxima(given.size());
    std::vector<QuantityOf<LimitSample>> quantities;
    for (std::size_t k = 0; k < given.size(); ++k) quantities.push_back({given[k].f, +1, &maxima[k]});
    const double pieces = static_cast<double>(breaks.size() - 1);
    const auto per = static_cast<std::size_t>(std::max(static_cast<double>(kPartsPerPiece), std::ceil(4096 / pieces)));
    scan(LimitStates(motion), PiecewiseGrid(breaks, per), 1e-12 * report.duration, quantities);

    // The active time: the midpoint rule on kPartsPerPiece equal parts of each piece.
    std::vector<double> active(given.size(), 0);
    LimitStates states(motion);
    for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
        const double h = (breaks[b + 1] - breaks[b]) / static_cast<double>(kPartsPerPiece);
        for (std::size_t p = 0; p < kPartsPerPiece; ++p) {
            const LimitSample s = states.next(breaks[b] + (static_cast<double>(p) + 0.5) * h);
            for (std::size_t k = 0; k < given.size(); ++k) {
                if (given[k].f(s) >= given[k].limit * (1 - kActiveTolerance)) active[k] += h;
            }
        }
    }
    for (std::size_t k = 0; k < given.size(); ++k) {
        const State at = motion.at(maxima[k].time);
        report.limits.push_back({given[k].key, given[k].axis, given[k].limit, maxima[k].value, maxima[k].time, at.distance,
                                 at.path_parameter, maxima[k].position,
                                 report.duration > 0 ? std::min(1.0, active[k] / report.duration) : 0});
    }
    return report;
}

std::string timing_report_json(const TimingReport& report) {
    std::string out = "{\"duration\":" + number_text(report.duration) + ",\"tolerance\":" + number_text(kActiveTolerance);
    for (std::size_t k = 0; k < report.limits.size(); ++k) {
        const LimitReport& l = report.limits[k];
        if (l.axis <= 0) out += ",\"" + l.key + "\":" + (l.axis == 0 ? "[" : "");
        out += (l.axis > 0 ? "," : "") + limit_json(l);
        if (l.axis == 2) out += "]";
    }
    return out + "}";
}

}  // namespace scriptmotion
