// scriptmotion benchmark (scripts/bench): the exact evaluation (batch, hinted, random order)
// against the plain lookup table of issue 16 and a naive exact method on the reference path,
// their accuracy against a 40-digit reference (reference_path.txt), `eval` to CSV against a
// to_chars floor, and the set-up time per span on paths of 10^2 to 10^5 control points.
// Rounds are interleaved and medians reported; only ratios within one run mean anything.

#include <scriptmotion/curve/bspline.hpp>
#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/timing/fastest.hpp>

#include "curve/piecewise_eval.hpp"  // the baselines inline the pieces as the library does

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <functional>
#include <random>
#include <span>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

using namespace scriptmotion;

namespace {

const char* const kSpec = R"(scriptmotion: 1
name: reference
path:
  bspline:
    points: [[0,0,0],[1,2,0],[3,3,1],[4,1,2],[6,0,2],[7,2,1],[9,3,0],[10,1,-1],[12,0,0],[13,2,1]]
timing:
  constant_speed: {start: 0, duration: 10}
)";

using Clock = std::chrono::steady_clock;

double seconds_of(const std::function<void()>& f) {
    const auto start = Clock::now();
    f();
    return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// The linear state from a path location and the constant speed c: v = T c, a = K c^2.
struct Linear {
    Vec3 p, v, a;
};
Linear linear_state(const PolynomialPiece<3>& piece, double x, double c) {
    const auto j = piece.jet(x);
    const double h = piece.end - piece.begin;
    const Vec3 d1{j.d1[0] / h, j.d1[1] / h, j.d1[2] / h}, d2{j.d2[0] / (h * h), j.d2[1] / (h * h), j.d2[2] / (h * h)};
    const double n2 = dot(d1, d1), n = std::sqrt(n2);
    const Vec3 T = d1 * (1 / n);
    const Vec3 K = (d2 - T * dot(d2, T)) * (1 / n2);
    return {{j.value[0], j.value[1], j.value[2]}, T * c, K * (c * c)};
}

// 16-point Gauss-Legendre on [-1, 1]: the nodes +-kGaussNode[i], weights kGaussWeight[i].
constexpr double kGaussNode[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                                  0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
constexpr double kGaussWeight[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                                    0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};

// The plain Unreal-style table of issue 16, the baseline of the sampling rows: per span 10
// pairs (s, u), s by 16-point Gauss-Legendre, a binary search for s, u linearly interpolated,
// then the span's cubic jet from its power-basis coefficients and v = T c, a = K c^2.
class PlainTable {
public:
    static constexpr int kPerSpan = 10;
    explicit PlainTable(const PiecewisePolynomial<3>& path) {
        for (const auto& piece : path.pieces) {
            std::array<Vec3, 4> c{};
            for (int k = 0; k <= std::min(piece.degree, 3); ++k) c[k] = {piece.coefficients[k][0], piece.coefficients[k][1], piece.coefficients[k][2]};
            cubic_.push_back(c);
        }
        double s = 0;
        for (std::size_t k = 0; k < cubic_.size(); ++k) {
            for (int i = 0; i < kPerSpan; ++i) {
                s_.push_back(s);
                u_.push_back(static_cast<double>(k) + static_cast<double>(i) / kPerSpan);
                const double half = 0.5 / kPerSpan, mid = (i + 0.5) / kPerSpan;
                double sum = 0;
                for (int g = 0; g < 8; ++g) {
                    for (double sign : {-1.0, 1.0}) sum += kGaussWeight[g] * norm(jet(k, mid + sign * half * kGaussNode[g]).d1);
                }
                s += sum * half;
            }
        }
        s_.push_back(s);
        u_.push_back(static_cast<double>(cubic_.size()));
    }
    struct CubicJet {
        Vec3 p, d1, d2;
    };
    CubicJet jet(std::size_t span, double x) const {
        const auto& c = cubic_[span];
        return {((c[3] * x + c[2]) * x + c[1]) * x + c[0], (c[3] * (3 * x) + c[2] * 2) * x + c[1], c[3] * (6 * x) + c[2] * 2};
    }
    PathLocation locate(double s) const {
        const auto it = std::upper_bound(s_.begin(), s_.end(), s);
        const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s_.begin() - 1, 0)), s_.size() - 2);
        const double u = u_[i] + (s - s_[i]) / (s_[i + 1] - s_[i]) * (u_[i + 1] - u_[i]);
        const std::size_t span = std::min(static_cast<std::size_t>(u), cubic_.size() - 1);
        return {span, u - static_cast<double>(span)};
    }
    // p, v = T c and a = K c^2 at arc length s (K is the same in x as in u: no scale needed).
    Linear at(double s, double c) const {
        const PathLocation w = locate(s);
        const CubicJet j = jet(w.piece, w.x);
        const double n2 = dot(j.d1, j.d1);
        const Vec3 T = j.d1 * (1 / std::sqrt(n2));
        return {j.p, T * c, (j.d2 - T * dot(j.d2, T)) * (c * c / n2)};
    }

private:
    std::vector<std::array<Vec3, 4>> cubic_;
    std::vector<double> s_, u_;
};

// The naive exact method: S(u) integrated from the path start for every evaluation, with
// 16-point Gauss-Legendre on `subdivisions` equal parts of every span, and bisection on u.
// main() takes the fewest parts that reach the library's accuracy (1e-15 L), so that both
// methods are exact to the same standard.
class NaiveExact {
public:
    NaiveExact(const PiecewisePolynomial<3>& path, int subdivisions) : path_(path), subdivisions_(subdivisions) {}
    double length_to(std::size_t piece, double x) const {
        double s = 0, compensation = 0;  // Neumaier's sum over the parts: rounding stays below 1e-16 L
        for (std::size_t k = 0; k <= piece; ++k) {
            const double end = k == piece ? x : 1.0, part = end / subdivisions_;
            for (int m = 0; m < subdivisions_; ++m) {
                const double half = part / 2, mid = part * m + half;
                double sum = 0;
                for (int i = 0; i < 8; ++i) {
                    for (double sign : {-1.0, 1.0}) {
                        const auto j = path_.pieces[k].jet<1>(mid + sign * half * kGaussNode[i]);
                        sum += kGaussWeight[i] * std::sqrt(j.d1[0] * j.d1[0] + j.d1[1] * j.d1[1] + j.d1[2] * j.d1[2]);
                    }
                }
                const double v = sum * half, t = s + v;
                compensation += std::abs(s) >= std::abs(v) ? (s - t) + v : (v - t) + s;
                s = t;
            }
        }
        return s + compensation;
    }
    PathLocation locate(double s) const {
        double lo = 0, hi = static_cast<double>(path_.pieces.size());
        for (int i = 0; i < 60 && hi - lo > 1e-15; ++i) {
            const double mid = (lo + hi) / 2;
            const auto piece = std::min<std::size_t>(static_cast<std::size_t>(mid), path_.pieces.size() - 1);
            (length_to(piece, mid - static_cast<double>(piece)) < s ? lo : hi) = mid;
        }
        const auto piece = std::min<std::size_t>(static_cast<std::size_t>(lo), path_.pieces.size() - 1);
        return {piece, lo - static_cast<double>(piece)};
    }
    int subdivisions() const { return subdivisions_; }

private:
    const PiecewisePolynomial<3>& path_;
    int subdivisions_;
};

// Geometric Tools' ParametricCurve::GetTime as the issue describes it (the "exact library
// approach"): F(u) = Romberg integral of order 8 (129 speeds) of |C'| from the start of the
// curve to u, minus s; a first guess u = s/L, then bisection until the midpoint equals an
// end. Speeds come from the same polynomial pieces as the library's (GTE evaluates its
// B-spline, which is slower), so the ratio favours this baseline.
class RombergFromStart {
public:
    explicit RombergFromStart(const PiecewisePolynomial<3>& path, double length) : path_(path), length_(length) {}
    double speed(double u) const {
        std::size_t k = 0;
        while (k + 1 < path_.pieces.size() && u >= path_.pieces[k].end) ++k;
        const auto& piece = path_.pieces[k];
        const double h = piece.end - piece.begin;
        const auto j = piece.jet<1>((u - piece.begin) / h);
        return std::sqrt(j.d1[0] * j.d1[0] + j.d1[1] * j.d1[1] + j.d1[2] * j.d1[2]) / h;
    }
    double romberg(double a, double b) const {
        constexpr int kOrder = 8;
        double previous[kOrder] = {}, current[kOrder] = {};
        double h = b - a;
        previous[0] = 0.5 * h * (speed(a) + speed(b));
        for (int i0 = 2, p0 = 1; i0 <= kOrder; ++i0, p0 *= 2, h *= 0.5) {
            double sum = 0;
            for (int i1 = 1; i1 <= p0; ++i1) sum += speed(a + h * (i1 - 0.5));
            current[0] = 0.5 * (previous[0] + h * sum);
            for (int i2 = 1, p2 = 4; i2 < i0; ++i2, p2 *= 4) current[i2] = (p2 * current[i2 - 1] - previous[i2 - 1]) / (p2 - 1);
            for (int i1 = 0; i1 < i0; ++i1) previous[i1] = current[i1];
        }
        return previous[kOrder - 1];
    }
    PathLocation locate(double s) const {
        const double u0 = path_.begin(), u1 = path_.end();
        double lo = u0, hi = u1;
        const double guess = u0 + (u1 - u0) * (s / length_);
        (romberg(u0, guess) - s > 0 ? hi : lo) = guess;
        for (int i = 0; i < 1024; ++i) {
            const double mid = (lo + hi) / 2;
            if (mid == lo || mid == hi) break;
            const double f = romberg(u0, mid) - s;
            if (f == 0) { lo = hi = mid; break; }
            (f < 0 ? lo : hi) = mid;
        }
        std::size_t k = 0;
        while (k + 1 < path_.pieces.size() && lo >= path_.pieces[k].end) ++k;
        const auto& piece = path_.pieces[k];
        return {k, std::clamp((lo - piece.begin) / (piece.end - piece.begin), 0.0, 1.0)};
    }

private:
    const PiecewisePolynomial<3>& path_;
    double length_;
};

struct Reference {
    double length = 0;
    std::vector<double> s, u;
    std::vector<Vec3> p;
};

Reference read_reference(const std::string& file) {
    std::ifstream in(file);
    if (!in) throw std::runtime_error("cannot read " + file);
    Reference r;
    std::string line;
    std::getline(in, line);
    in >> r.length;
    double s, u, x, y, z;
    while (in >> s >> u >> x >> y >> z) {
        r.s.push_back(s);
        r.u.push_back(u);
        r.p.push_back({x, y, z});
    }
    return r;
}

struct Accuracy {
    double arc = 0, position = 0;
};

// max |S(u) - s| / L ~ |u - u*| |C'(u*)| / L, and max |C(u) - C(u*)| / L.
Accuracy accuracy(const Reference& ref, const PiecewisePolynomial<3>& path, const std::function<PathLocation(double)>& locate) {
    Accuracy a;
    for (std::size_t k = 0; k < ref.s.size(); ++k) {
        const PathLocation where = locate(ref.s[k]);
        const auto& piece = path.pieces[where.piece];
        const auto j = piece.jet(where.x);
        const double h = piece.end - piece.begin;
        const double speed = std::sqrt(j.d1[0] * j.d1[0] + j.d1[1] * j.d1[1] + j.d1[2] * j.d1[2]) / h;
        const double u = piece.parameter(where.x);
        a.arc = std::max(a.arc, std::abs(u - ref.u[k]) * speed / ref.length);
        const Vec3 p{j.value[0], j.value[1], j.value[2]};
        a.position = std::max(a.position, norm(p - ref.p[k]) / ref.length);
    }
    return a;
}

// Runs the CLI with stdout to /dev/null; returns wall seconds and peak RSS in KiB.
std::pair<double, long> run_eval(const std::string& cli, const std::vector<std::string>& args) {
    std::vector<char*> argv{const_cast<char*>(cli.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    pid_t pid = 0;
    const auto start = Clock::now();
    if (posix_spawn(&pid, cli.c_str(), &actions, nullptr, argv.data(), environ) != 0) throw std::runtime_error("cannot run " + cli);
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    posix_spawn_file_actions_destroy(&actions);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("eval failed");
    return {wall, usage.ru_maxrss};
}

// The floor: format the same doubles as eval writes (20 columns) with to_chars, write them.
double format_floor(const Motion& motion, int samples) {
    std::vector<double> values;
    values.reserve(static_cast<std::size_t>(samples) * 20);
    SampleHint hint;
    for (int k = 0; k < samples; ++k) {
        const double t = motion.start_time() + (motion.end_time() - motion.start_time()) * k / (samples - 1);
        const State s = motion.at(t, hint);
        const double row[20] = {t, s.position.x, s.position.y, s.position.z, s.velocity.x, s.velocity.y, s.velocity.z,
                                s.acceleration.x, s.acceleration.y, s.acceleration.z, s.orientation.w, s.orientation.x,
                                s.orientation.y, s.orientation.z, s.angular_velocity.x, s.angular_velocity.y,
                                s.angular_velocity.z, s.angular_acceleration.x, s.angular_acceleration.y,
                                s.angular_acceleration.z};
        values.insert(values.end(), row, row + 20);
    }
    const int fd = ::open("/dev/null", O_WRONLY);
    std::vector<char> buffer(1 << 16);
    return seconds_of([&] {
        std::size_t used = 0;
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (used + 32 > buffer.size()) {
                if (::write(fd, buffer.data(), used) < 0) std::abort();
                used = 0;
            }
            used = static_cast<std::size_t>(std::to_chars(buffer.data() + used, buffer.data() + buffer.size(), values[i]).ptr - buffer.data());
            buffer[used++] = (i % 20 == 19) ? '\n' : ',';
        }
        if (::write(fd, buffer.data(), used) < 0) std::abort();
        ::close(fd);
    });
}

// ---------------------------------------------------------------------------------------------
// Set-up: parse_spec + build_motion (what `scriptmotion validate` does) on smooth random paths
// of 10^2 .. 10^5 control points, per span; and the fits of the inverse arc length, which
// build_motion leaves to the first lookup of each panel (ArcLength::prepare() builds them all).

// A random walk of control points (steps of 0.5 to 1.5, turning by less than 90 degrees) as a
// spec, as scripts/random-spec writes it.
std::string random_path_spec(std::size_t count, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1, 1), step(0.5, 1.5);
    std::string text = "scriptmotion: 1\npath:\n  bspline:\n    points:\n      - [0, 0, 0]\n";
    double p[3] = {0, 0, 0}, d[3] = {1, 0, 0};
    char number[32];
    for (std::size_t i = 1; i < count; ++i) {
        double turn[3], n = 0;
        for (int k = 0; k < 3; ++k) {
            turn[k] = d[k] + 0.8 * unit(rng);
            n += turn[k] * turn[k];
        }
        const double h = step(rng);
        text += "      - [";
        for (int k = 0; k < 3; ++k) {
            d[k] = turn[k] / std::sqrt(n);
            p[k] += h * d[k];
            text.append(number, static_cast<std::size_t>(std::to_chars(number, number + sizeof number, p[k]).ptr - number));
            text += k < 2 ? ", " : "]\n";
        }
    }
    return text + "timing:\n  constant_speed: {start: 0, duration: " + std::to_string(count) + "}\n";
}

// Medians over the rounds, in seconds per span; 10^5 points are built once per round.
void print_setup_times(int rounds) {
    std::printf("\nset-up on a smooth random path, us per span (median of %d rounds; build_motion target <= 10):\n", rounds);
    std::printf("%10s %8s %12s %14s %16s %20s\n", "points", "spans", "parse_spec", "build_motion", "validate (both)",
                "fits, prepare()");
    for (std::size_t count : {std::size_t{100}, std::size_t{1000}, std::size_t{10000}, std::size_t{100000}}) {
        const std::string text = random_path_spec(count, 1);
        std::vector<double> parse, build, fits;
        double spans = 0;
        for (int r = 0; r < rounds; ++r) {
            Spec spec;
            parse.push_back(seconds_of([&] { spec = parse_spec(text, "random.yaml"); }));
            Motion motion;
            build.push_back(seconds_of([&] { motion = build_motion(spec); }));
            spans = static_cast<double>(motion.arc_length().path().pieces.size());
            // The fits of every panel (several seconds per 10^4 spans): only on the small paths.
            if (count <= 1000) fits.push_back(seconds_of([&] { motion.arc_length().prepare(); }));
        }
        const double p = median(parse) / spans * 1e6, b = median(build) / spans * 1e6;
        const std::string f = fits.empty() ? "-" : std::to_string(median(fits) / spans * 1e6).substr(0, 6);
        std::printf("%10zu %8.0f %12.2f %14.2f %16.2f %20s\n", count, spans, p, b, p + b, f.c_str());
    }
}

// timing.fastest on the 100-point random path (about 100 spans): build_motion with the solved
// timing minus build_motion with constant_speed, the solve, its certificate and build_motion's
// checks of the solved timing's pieces (targets: <= 10 ms without jerk, <= 100 ms with it; and
// a straight line with jerk); and plan_fastest alone without jerk (the path, the solve and its
// certificate, without those checks). For instruction counts (reliable on a loaded machine,
// unlike times): valgrind --tool=callgrind scriptmotion_bench --fastest 1.
// The 100-point random path with the fastest timing, without jerk or with max_jerk 3000.
std::string fastest_spec(bool jerk) {
    const std::string path = random_path_spec(100, 1);
    return path.substr(0, path.find("timing:")) + "timing:\n  fastest: {max_speed: 2, max_acceleration: 3, " +
           (jerk ? "max_jerk: 3000" : "axis_acceleration: [2, 2, 2]") + "}\n";
}

void print_fastest_times(int rounds) {
    const std::string curved = fastest_spec(false), jerky = fastest_spec(true);
    const std::string plain = random_path_spec(100, 1);
    const std::string line = "scriptmotion: 1\npath: {bspline: {points: [[0,0,0], [1,1.3333333333333333,0], [2,2.6666666666666665,0], [3,4,0]]}}\n"
                             "timing: {fastest: {max_speed: 2, max_acceleration: 3, max_jerk: 20}}\n";
    const Spec curved_spec = parse_spec(curved, "fastest.yaml"), plain_spec = parse_spec(plain, "plain.yaml");
    const Spec jerky_spec = parse_spec(jerky, "jerky.yaml");
    const Spec line_spec = parse_spec(line, "line.yaml");
    std::vector<double> with, without, jerk, curved_jerk, planned;
    double sink = 0;  // the durations, so that nothing is optimised away
    for (int r = 0; r < rounds; ++r) {
        with.push_back(seconds_of([&] { sink += build_motion(curved_spec).end_time(); }));
        without.push_back(seconds_of([&] { sink += build_motion(plain_spec).end_time(); }));
        jerk.push_back(seconds_of([&] { sink += build_motion(line_spec).end_time(); }));
        curved_jerk.push_back(seconds_of([&] { sink += build_motion(jerky_spec).end_time(); }));
        planned.push_back(seconds_of([&] { sink += plan_fastest(curved_spec).duration; }));
    }
    std::printf("\ntiming.fastest solve + certificate, 100-point random path, no jerk: %.2f ms (target <= 10; "
                "plan_fastest alone %.2f ms); with max_jerk 3000 (1e4 A^2 / V is 45000): %.2f ms (target <= 100); "
                "straight line with jerk (whole build): %.3f ms (checksum %g)\n",
                (median(with) - median(without)) * 1e3, median(planned) * 1e3, (median(curved_jerk) - median(without)) * 1e3,
                median(jerk) * 1e3, sink);
}

}  // namespace

int main(int argc, char** argv) {
    // `bench --fastest [ROUNDS]`: the timing.fastest entry alone (for profiling it).
    // `bench --fastest-spec [jerk]`: the spec it times, for `perf stat scriptmotion plan`.
    if (argc > 1 && std::string(argv[1]) == "--fastest-spec") {
        std::fputs(fastest_spec(argc > 2).c_str(), stdout);
        return 0;
    }
    // `bench --fastest-once fastest|constant`: one build_motion of the 100-span path with the
    // fastest timing or with constant_speed, for the instruction count of each, e.g.
    // valgrind --tool=callgrind --toggle-collect='scriptmotion::build_motion*' (the figure of
    // --fastest is the difference).
    if (argc > 2 && std::string(argv[1]) == "--fastest-once") {
        const bool fastest = std::string(argv[2]) == "fastest";
        const Spec spec = parse_spec(fastest ? fastest_spec(false) : random_path_spec(100, 1), "once.yaml");
        std::printf("%.17g\n", build_motion(spec).end_time());
        return 0;
    }
    if (argc > 1 && std::string(argv[1]) == "--fastest") {
        print_fastest_times(argc > 2 ? std::atoi(argv[2]) : 5);
        return 0;
    }
    const std::string cli = argc > 1 ? argv[1] : SCRIPTMOTION_CLI;
    const std::string reference_file = argc > 2 ? argv[2] : SCRIPTMOTION_BENCH_REFERENCE;
    const int rounds = argc > 3 ? std::atoi(argv[3]) : 5;
    const Motion motion = build_motion(parse_spec(kSpec, "reference.yaml"));
    motion.arc_length().prepare();  // the fits now, not in the first timed round
    const ArcLength& arc = motion.arc_length();
    const auto& path = arc.path();
    const double L = arc.length(), c = L / 10;
    const Reference ref = read_reference(reference_file);
    // The naive method with the fewest Gauss-Legendre parts per span that is exact to 1e-15 L.
    int parts = 1;
    while (parts < 16 && accuracy(ref, path, [&](double s) { return NaiveExact(path, parts).locate(s); }).arc > 1e-15) ++parts;
    const NaiveExact naive(path, parts);
    const RombergFromStart romberg(path, L);

    // End to end: eval to CSV (default 20 columns) into /dev/null, against the to_chars floor.
    char spec_file[] = "/tmp/scriptmotion-bench-XXXXXX.yaml";
    const int fd = mkstemps(spec_file, 5);
    if (fd < 0 || ::write(fd, kSpec, std::strlen(kSpec)) < 0) return 3;
    ::close(fd);
    // Peak memory first, while this process is small: a spawned child's maximum RSS counts
    // what it shared with the parent before exec.
    const long rss_small = run_eval(cli, {"eval", spec_file, "--samples", "1000"}).second;
    const long rss_large = run_eval(cli, {"eval", spec_file, "--samples", "10000000"}).second;

    constexpr int kN = 1000000, kNaiveN = 2000, kRombergN = 200;
    std::vector<double> times(kN), shuffled;
    for (int i = 0; i < kN; ++i) times[static_cast<std::size_t>(i)] = 10.0 * i / (kN - 1);
    shuffled = times;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(1));

    // The sampling rows, interleaved round by round. Each stores its whole result (the table
    // p, v, a; the exact methods the whole State) into a ring of 4096 entries, as a caller would.
    double sink = 0;
    const PlainTable plain(path);
    constexpr std::size_t kRing = 4096;
    std::vector<Linear> plain_ring(kRing);
    std::vector<State> state_ring(kRing);
    const auto batch = [&](const std::vector<double>& t) {
        SampleHint hint;
        for (std::size_t k = 0; k < t.size(); k += kRing) {
            const std::size_t n = std::min(kRing, t.size() - k);
            motion.sample(std::span(t).subspan(k, n), std::span(state_ring).first(n), hint);
        }
    };
    std::vector<double> plain_time, batch_time, hinted_time, batch_random_time, random_time, naive_time, romberg_time;
    for (int r = 0; r < rounds; ++r) {
        plain_time.push_back(seconds_of([&] {
            for (std::size_t k = 0; k < times.size(); ++k) plain_ring[k % kRing] = plain.at(c * times[k], c);
        }) / kN);
        sink += plain_ring[static_cast<std::size_t>(r)].a.x;
        batch_time.push_back(seconds_of([&] { batch(times); }) / kN);
        sink += state_ring[static_cast<std::size_t>(r)].acceleration.x;
        hinted_time.push_back(seconds_of([&] {
            SampleHint hint;
            for (std::size_t k = 0; k < times.size(); ++k) state_ring[k % kRing] = motion.at(times[k], hint);
        }) / kN);
        sink += state_ring[static_cast<std::size_t>(r)].acceleration.x;
        batch_random_time.push_back(seconds_of([&] { batch(shuffled); }) / kN);
        sink += state_ring[static_cast<std::size_t>(r)].acceleration.x;
        random_time.push_back(seconds_of([&] {
            for (std::size_t k = 0; k < shuffled.size(); ++k) state_ring[k % kRing] = motion.at(shuffled[k]);
        }) / kN);
        sink += state_ring[static_cast<std::size_t>(r)].acceleration.x;
        naive_time.push_back(seconds_of([&] {
            for (int i = 0; i < kNaiveN; ++i) {
                const PathLocation w = naive.locate(c * times[static_cast<std::size_t>(i) * (kN / kNaiveN)]);
                sink += linear_state(path.pieces[w.piece], w.x, c).a.x;
            }
        }) / kNaiveN);
        romberg_time.push_back(seconds_of([&] {
            for (int i = 0; i < kRombergN; ++i) {
                const PathLocation w = romberg.locate(c * times[static_cast<std::size_t>(i) * (kN / kRombergN)]);
                sink += linear_state(path.pieces[w.piece], w.x, c).a.x;
            }
        }) / kRombergN);
    }
    // The batch call gives the bits of at(): its accuracy is at()'s, warm or cold.
    const Accuracy exact = accuracy(ref, path, [&](double s) { ArcLengthHint h; return arc.locate(s, h); });
    const Accuracy exact_warm = [&] { ArcLengthHint h; return accuracy(ref, path, [&](double s) { return arc.locate(s, h); }); }();
    const Accuracy plain_accuracy = accuracy(ref, path, [&](double s) { return plain.locate(s); });
    const Accuracy naive_accuracy = accuracy(ref, path, [&](double s) { return naive.locate(s); });
    const Accuracy romberg_accuracy = accuracy(ref, path, [&](double s) { return romberg.locate(s); });

    std::vector<double> eval_time, floor_time;
    constexpr int kEvalN = 1000000;
    for (int r = 0; r < rounds; ++r) {
        eval_time.push_back(run_eval(cli, {"eval", spec_file, "--samples", std::to_string(kEvalN)}).first);
        floor_time.push_back(format_floor(motion, kEvalN));
    }
    std::remove(spec_file);

    const double tab = median(plain_time), bat = median(batch_time), seq = median(hinted_time),
                 bat_rnd = median(batch_random_time), rnd = median(random_time), nai = median(naive_time),
                 rom = median(romberg_time);
    std::printf("scriptmotion benchmark: reference path (10 control points, 7 spans, length %.6f), %d rounds, medians\n\n", L, rounds);
    const std::string naive_name = "naive exact, GL16 x" + std::to_string(naive.subdivisions()) + " per span";
    const auto row = [](const char* name, double seconds, const Accuracy& a) {
        std::printf("%-38s %12.1f %14.1e %14.1e\n", name, seconds * 1e9, a.arc, a.position);
    };
    std::printf("%-38s %12s %14s %14s\n", "method (sequential unless said)", "ns/sample", "max|S(u)-s|/L", "max|dp|/L");
    row("plain table, 10 per span: p, v, a", tab, plain_accuracy);
    row("exact, batch sample(): whole State", bat, exact_warm);
    row("exact, at(t, hint): whole State", seq, exact_warm);
    row("exact, batch sample(), random order", bat_rnd, exact);
    row("exact, at(t), random order (cold)", rnd, exact);
    row(naive_name.c_str(), nai, naive_accuracy);
    row("GTE GetTime style (Romberg 8, bisect)", rom, romberg_accuracy);
    std::printf("\n(the table: per span 10 pairs (s, u), s by 16-point Gauss-Legendre, binary search, u interpolated\n"
                " linearly, the span's cubic in powers; every sampling row stores into a 4096-entry ring. The naive\n"
                " method integrates from the path start with the fewest 16-point Gauss-Legendre parts per span that\n"
                " reach 1e-15 L, then bisects; the GTE-style row integrates the whole curve by Romberg)\n");
    std::printf("\nratios to the table: batch %.2f (target <= 1.0), at(t, hint) %.2f (target <= 1.5), random batch %.2f, "
                "random at(t) %.2f\n", bat / tab, seq / tab, bat_rnd / tab, rnd / tab);
    std::printf("ratios: naive / at(t, hint) %.0f (target >= 1000), GTE-style / at(t, hint) %.0f, random / in order: "
                "at(t) %.2f (target <= 3), batch %.2f\n", nai / seq, rom / seq, rnd / seq, bat_rnd / bat);
    const double ev = median(eval_time), fl = median(floor_time);
    std::printf("eval to CSV, %d samples x 20 columns: %.3f s; to_chars floor %.3f s; throughput ratio %.2f (target >= 0.95)\n",
                kEvalN, ev, fl, fl / ev);
    std::printf("eval peak RSS: 1e3 samples %ld KiB, 1e7 samples %ld KiB, ratio %.3f (target <= 1.10)\n", rss_small,
                rss_large, static_cast<double>(rss_large) / static_cast<double>(rss_small));
    print_setup_times(rounds);
    print_fastest_times(rounds);
    std::printf("(checksum %g)\n", sink);
    return 0;
}
