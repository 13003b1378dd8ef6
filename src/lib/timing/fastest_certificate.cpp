#include "timing/fastest_certificate.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace scriptmotion {

PathGeometry path_geometry(const ArcLength& arc_length, double s, ArcLengthHint& hint, bool left) {
    const PathLocation where = arc_length.locate(s, hint, left);
    const auto jet = arc_length.path().pieces[where.piece].jet(where.x);
    const Vec3 d1{jet.d1[0], jet.d1[1], jet.d1[2]}, d2{jet.d2[0], jet.d2[1], jet.d2[2]};
    const double n2 = dot(d1, d1), n = std::sqrt(n2), g = dot(d1, d2) * (1 / n2);
    const Vec3 t = d1 * (n * (1 / n2)), k = (d2 - d1 * g) * (1 / n2);
    return {{t.x, t.y, t.z}, {k.x, k.y, k.z}};
}

namespace {

constexpr int kSamples = 4;
constexpr double kMargin = 1e-3;

// One limit: its key, value and what it measures at a state.
struct Check {
    std::string key;
    double limit = 0;
    int kind = 0;  // 0 speed, 1 acceleration, 2 jerk
    int axis = -1; // -1: the norm
};

struct Values {
    double v[3], a[3], jerk;
};

double measure(const Check& c, const Values& x) {
    const double* w = c.kind == 0 ? x.v : x.a;
    if (c.kind == 2) return std::abs(x.jerk);
    if (c.axis >= 0) return std::abs(w[c.axis]);
    return std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
}

}  // namespace

FastestCertificate certify_fastest(const FastestLimits& limits, const Timing& timing, const ArcLength& arc_length) {
    std::vector<Check> checks;
    const char* axis_names[] = {"[0]", "[1]", "[2]"};
    if (limits.max_speed < INFINITY) checks.push_back({"max_speed", limits.max_speed, 0, -1});
    for (int i = 0; i < 3; ++i) {
        if (limits.axis_speed[i] < INFINITY) checks.push_back({std::string("axis_speed") + axis_names[i], limits.axis_speed[i], 0, i});
    }
    if (limits.max_acceleration < INFINITY) checks.push_back({"max_acceleration", limits.max_acceleration, 1, -1});
    for (int i = 0; i < 3; ++i) {
        if (limits.axis_acceleration[i] < INFINITY) {
            checks.push_back({std::string("axis_acceleration") + axis_names[i], limits.axis_acceleration[i], 1, i});
        }
    }
    if (limits.max_jerk < INFINITY) checks.push_back({"max_jerk", limits.max_jerk, 2, -1});

    TimingHint timing_hint;
    ArcLengthHint arc_hint;
    const auto values = [&](double t, bool left) {
        const TimingJet jet = timing.at(t, timing_hint, left);
        const PathGeometry g = path_geometry(arc_length, jet.distance, arc_hint, left);
        Values out;
        for (int i = 0; i < 3; ++i) {
            out.v[i] = g.tangent[i] * jet.speed;
            out.a[i] = g.tangent[i] * jet.acceleration + g.curvature[i] * (jet.speed * jet.speed);
        }
        out.jerk = jet.jerk;
        return out;
    };

    // Sampled local maxima: (ratio, bracket) per check.
    struct Candidate {
        double ratio, a, b;
    };
    std::vector<std::vector<Candidate>> candidates(checks.size());
    FastestCertificate out;
    out.maxima.resize(checks.size());
    for (std::size_t c = 0; c < checks.size(); ++c) out.maxima[c] = {checks[c].key, checks[c].limit, 0, timing.begin()};
    const auto record = [&](std::size_t c, double value, double t) {
        if (value > out.maxima[c].value) out.maxima[c].value = value, out.maxima[c].time = t;
    };
    const auto& pieces = timing.curve().pieces;
    std::vector<double> ratio((kSamples + 1) * checks.size());
    for (std::size_t p = 0; p < pieces.size(); ++p) {
        const double t0 = pieces[p].coefficients[0][0];
        const double t1 = pieces[p].has_end_value ? pieces[p].end_value[0] : pieces[p].jet(1).value[0];
        double times[kSamples + 1];
        for (int k = 0; k <= kSamples; ++k) {
            times[k] = k == kSamples ? t1 : t0 + (t1 - t0) * k / kSamples;
            const Values x = values(times[k], k == kSamples);
            for (std::size_t c = 0; c < checks.size(); ++c) {
                const double m = measure(checks[c], x);
                record(c, m, times[k]);
                ratio[k * checks.size() + c] = m / checks[c].limit;
            }
        }
        // Sampled local maxima within the piece, its ends included (one-sided: s'' may jump there).
        for (std::size_t c = 0; c < checks.size(); ++c) {
            for (int k = 0; k <= kSamples; ++k) {
                const double r = ratio[k * checks.size() + c];
                const bool left = k == 0 || r >= ratio[(k - 1) * checks.size() + c];
                const bool right = k == kSamples || r >= ratio[(k + 1) * checks.size() + c];
                if (left && right) candidates[c].push_back({r, times[k == 0 ? 0 : k - 1], times[k == kSamples ? k : k + 1]});
            }
        }
    }
    const double golden = (std::sqrt(5.0) - 1) / 2;
    for (std::size_t c = 0; c < checks.size(); ++c) {
        // Every sampled local maximum within kMargin of the largest sample is refined: between
        // samples 1/8 of a grid piece apart a smooth quantity rises far less than that.
        const double floor = out.maxima[c].value / checks[c].limit * (1 - kMargin);
        for (const Candidate& candidate : candidates[c]) {
            if (candidate.ratio < floor) continue;
            double a = candidate.a, b = candidate.b;
            const double tolerance = 1e-6 * (b - a);
            const auto f = [&](double t) {
                const double m = measure(checks[c], values(t, false));
                record(c, m, t);
                return m;
            };
            double x1 = b - golden * (b - a), x2 = a + golden * (b - a), f1 = f(x1), f2 = f(x2);
            while (b - a > tolerance && a < x1 && x1 < x2 && x2 < b) {
                if (f1 > f2) {
                    b = x2, x2 = x1, f2 = f1, x1 = b - golden * (b - a), f1 = f(x1);
                } else {
                    a = x1, x1 = x2, f1 = f2, x2 = a + golden * (b - a), f2 = f(x2);
                }
            }
        }
    }
    for (std::size_t c = 0; c < checks.size(); ++c) {
        double& r = checks[c].kind == 0 ? out.speed_ratio : checks[c].kind == 1 ? out.acceleration_ratio : out.jerk_ratio;
        r = std::max(r, out.maxima[c].value / checks[c].limit);
    }
    return out;
}

}  // namespace scriptmotion
