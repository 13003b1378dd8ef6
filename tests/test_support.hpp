#pragma once
// Helpers shared by the tests: an independent reference quadrature, building a Motion from
// inline YAML, and running the command-line tool.

#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace scriptmotion::test {

/// Gauss-Legendre nodes and weights on [-1, 1] in long double (Newton on P_n).
inline void gauss_legendre_rule(int n, std::vector<long double>& nodes, std::vector<long double>& weights) {
    nodes.assign(static_cast<std::size_t>(n), 0);
    weights.assign(static_cast<std::size_t>(n), 0);
    const long double pi = 3.141592653589793238462643383279502884L;
    for (int i = 0; i < n; ++i) {
        long double x = std::cos(pi * (i + 0.75L) / (n + 0.5L));
        long double dp = 0;
        for (int iteration = 0; iteration < 100; ++iteration) {
            long double p0 = 1, p1 = x;
            for (int k = 2; k <= n; ++k) {
                const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (x * p1 - p0) / (x * x - 1);
            const long double step = p1 / dp;
            x -= step;
            if (std::fabs(step) < 1e-21L) break;
        }
        nodes[static_cast<std::size_t>(i)] = x;
        weights[static_cast<std::size_t>(i)] = 2 / ((1 - x * x) * dp * dp);
    }
}

/// Integral of f over [a, b]: composite 24-point Gauss-Legendre on `parts` equal parts, in
/// long double. A different method from the library's Chebyshev panels, used as reference.
inline long double integrate(const std::function<long double(long double)>& f, long double a, long double b,
                             int parts = 64) {
    static std::vector<long double> nodes, weights;
    if (nodes.empty()) gauss_legendre_rule(24, nodes, weights);
    long double sum = 0;
    const long double h = (b - a) / parts;
    for (int p = 0; p < parts; ++p) {
        const long double mid = a + (p + 0.5L) * h;
        for (std::size_t i = 0; i < nodes.size(); ++i) sum += weights[i] * f(mid + nodes[i] * h / 2);
    }
    return sum * h / 2;
}

/// |C'(x)| of a polynomial piece in long double, with respect to its local variable.
inline long double piece_speed(const PolynomialPiece<3>& piece, long double x) {
    long double d[3] = {0, 0, 0};
    for (int k = piece.degree; k >= 1; --k) {
        for (int i = 0; i < 3; ++i) d[i] = d[i] * x + k * static_cast<long double>(piece.coefficients[k][i]);
    }
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

/// Arc length of a path from its start to (piece, x), by the reference quadrature. The
/// lengths of the whole pieces are computed once per path and kept.
class ReferenceArcLength {
public:
    explicit ReferenceArcLength(const PiecewisePolynomial<3>& path) : path_(path), start_{0} {
        for (const auto& p : path.pieces) start_.push_back(start_.back() + integrate([&](long double w) { return piece_speed(p, w); }, 0, 1));
    }
    long double operator()(std::size_t piece, long double x) const {
        const auto& p = path_.pieces[piece];
        return start_[piece] + integrate([&](long double w) { return piece_speed(p, w); }, 0, x);
    }
    long double total() const { return start_.back(); }

private:
    const PiecewisePolynomial<3>& path_;
    std::vector<long double> start_;
};

/// A one-span path at constant speed over t in [0, 2], for tests of the tool around the motion.
inline constexpr const char* kConstantSpeedSpec = R"(scriptmotion: 1
path:
  bspline:
    points: [[0,0,0], [1,2,0], [3,3,1], [4,1,2]]
timing:
  constant_speed: {start: 0, duration: 2}
)";

/// build_motion(parse_spec(yaml)).
inline Motion motion_from_yaml(const std::string& yaml, const std::string& name = "test.yaml") {
    return build_motion(parse_spec(yaml, name));
}

/// The motion's states at n times evenly over its time range, the first and last its ends.
inline std::vector<State> even_states(const Motion& m, std::size_t n) {
    std::vector<double> times(n);
    for (std::size_t i = 0; i < n; ++i) {
        times[i] = m.start_time() + (m.end_time() - m.start_time()) * static_cast<double>(i) / static_cast<double>(n - 1);
    }
    std::vector<State> states(n);
    m.sample(times, states);
    return states;
}

/// The scene of an inline YAML text, named "scene.yaml" in messages.
inline Scene scene_from_yaml(const std::string& yaml) { return build_scene(parse_scene(yaml, "scene.yaml")); }

/// The SpecError scene_from_yaml(yaml) throws, or "" when the scene builds.
inline std::string scene_build_error(const std::string& yaml) {
    try {
        scene_from_yaml(yaml);
    } catch (const SpecError& e) {
        return e.what();
    }
    return "";
}

/// What a run of the command-line tool gave.
struct CommandResult {
    int status = -1;
    std::string out;
    std::string err;
};

/// A fresh empty directory for one test.
inline std::filesystem::path temp_dir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / ("scriptmotion-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

/// temp_dir(), removed at the end of the test, also when a REQUIRE ends it early.
struct ScratchDir {
    explicit ScratchDir(const std::string& name) : path(temp_dir(name)) {}
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path, ignored);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;
    std::filesystem::path operator/(const std::string& name) const { return path / name; }
    std::filesystem::path path;
};

inline std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

/// Runs `scriptmotion ARGS` through the shell in directory dir (ARGS quoted by the caller),
/// with stdin_text as input.
inline CommandResult run_cli_in(const std::filesystem::path& dir_to_run_in, const std::string& args,
                                const std::string& stdin_text = "") {
    static int counter = 0;
    const auto dir = temp_dir("cli" + std::to_string(counter++));
    write_file(dir / "in", stdin_text);
    const std::string command = "cd '" + dir_to_run_in.string() + "' && '" + std::string(SCRIPTMOTION_CLI) + "' " + args + " <'" + (dir / "in").string() +
                                "' >'" + (dir / "out").string() + "' 2>'" + (dir / "err").string() + "'";
    const int raw = std::system(command.c_str());
    CommandResult result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    result.out = read_file(dir / "out");
    result.err = read_file(dir / "err");
    std::filesystem::remove_all(dir);
    return result;
}

/// Runs `scriptmotion ARGS` in the current directory.
inline CommandResult run_cli(const std::string& args, const std::string& stdin_text = "") {
    return run_cli_in(std::filesystem::current_path(), args, stdin_text);
}

/// Splits a CSV text into rows of numbers (header skipped).
inline std::vector<std::vector<double>> csv_numbers(const std::string& text) {
    std::vector<std::vector<double>> rows;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::istringstream fields(line);
        std::string field;
        while (std::getline(fields, field, ',')) row.push_back(std::stod(field));
        rows.push_back(row);
    }
    return rows;
}

}  // namespace scriptmotion::test
