#include <scriptmotion/curve/arclength.hpp>

#include "curve/double_double.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <type_traits>

namespace scriptmotion {
namespace {

constexpr int kN = kPanelDegree;
constexpr int kM = kInverseDegree;
constexpr int kMaxSegmentDepth = 12;       // a segment is at least 2^-12 of its panel
constexpr int kMaxDepth = 40;              // a panel is never split below 2^-40 of its piece
constexpr std::size_t kPanelBudget = 4096;  // panels per piece, whatever the shape
// Size of the last two Chebyshev coefficients relative to the piece's largest speed: the
// rounding noise of |C'| is relative to the piece's scale, not to the panel's (a panel near
// a near cusp, where the speed is small, would otherwise be split for ever).
constexpr double kTailTolerance = 1e-15;

double speed(const PolynomialPiece<3>& piece, double x) {
    const auto j = piece.jet(x);
    return std::sqrt(j.d1[0] * j.d1[0] + j.d1[1] * j.d1[1] + j.d1[2] * j.d1[2]);
}

// The Chebyshev points cos(pi k / N) and the DCT-I matrix, computed once per degree N.
template <int N>
struct ChebyshevTables {
    std::array<double, N + 1> node{};
    std::array<std::array<double, N + 1>, N + 1> cosine{};
    ChebyshevTables() {
        for (int k = 0; k <= N; ++k) {
            node[k] = std::cos(std::numbers::pi * k / N);
            for (int j = 0; j <= N; ++j) cosine[j][k] = std::cos(std::numbers::pi * ((j * k) % (2 * N)) / N);
        }
    }
};
template <int N>
const ChebyshevTables<N>& tables() {
    static const ChebyshevTables<N> t;
    return t;
}

// Chebyshev coefficients of the interpolant through values f at the points cos(pi k / N).
template <int N>
std::array<double, N + 1> chebyshev_coefficients(const std::array<double, N + 1>& f) {
    const auto& t = tables<N>();
    std::array<double, N + 1> a{};
    for (int j = 0; j <= N; ++j) {
        double sum = 0;
        for (int k = 0; k <= N; ++k) sum += (k == 0 || k == N ? 0.5 : 1.0) * f[k] * t.cosine[j][k];
        a[j] = sum * 2 / N;
    }
    a[0] /= 2;
    a[N] /= 2;
    return a;
}

// Only the first `terms` coefficients are summed (the rest are negligible: see trimmed()).
// Real is the arithmetic, Arg the argument's type (a double y in double-double arithmetic
// costs a third less than a double-double one).
template <class Real, class Arg, std::size_t M>
Real clenshaw(const std::array<double, M>& c, Arg y, std::size_t terms = M) {
    Real b1 = 0, b2 = 0;
    for (std::size_t k = terms - 1; k >= 1; --k) {
        const Real b0 = c[k] + b1 * (2 * y) - b2;
        b2 = b1;
        b1 = b0;
    }
    return c[0] + b1 * y - b2;
}

// How many leading coefficients matter: trailing ones whose sum is below 2^-60 of the
// largest change no sum by more than a rounding error, and are skipped when evaluating.
template <std::size_t M>
std::uint8_t trimmed(const std::array<double, M>& c) {
    double largest = 0;
    for (double v : c) largest = std::max(largest, std::abs(v));
    std::size_t terms = M;
    double tail = 0;
    while (terms > 2 && tail + std::abs(c[terms - 1]) <= 0x1p-60 * largest) tail += std::abs(c[--terms]);
    return static_cast<std::uint8_t>(terms);
}

// The coefficients of the powers of x in T_0(x) .. T_M(x) (integers, exact in double).
const std::array<std::array<double, kM + 1>, kM + 1>& chebyshev_powers() {
    static const auto powers = [] {
        std::array<std::array<double, kM + 1>, kM + 1> p{};
        p[0][0] = 1;
        p[1][1] = 1;
        for (int k = 2; k <= kM; ++k) {  // T_k = 2x T_(k-1) - T_(k-2)
            for (int j = 0; j <= k; ++j) p[k][j] = (j > 0 ? 2 * p[k - 1][j - 1] : 0) - p[k - 2][j];
        }
        return p;
    }();
    return powers;
}

// sum c_k x^k by Estrin's scheme: pairs c_2i + c_2i+1 x, then pairs of those in x^2, ...; a
// tree of depth log2(N) instead of Horner's chain of N dependent steps.
template <std::size_t N>
double estrin(const std::array<double, N>& c, double x) {
    if constexpr (N == 1) {
        return c[0];
    } else {
        std::array<double, (N + 1) / 2> pairs{};
        for (std::size_t i = 0; i < N / 2; ++i) pairs[i] = c[2 * i] + c[2 * i + 1] * x;
        if constexpr (N % 2 == 1) pairs[N / 2] = c[N - 1];
        return estrin(pairs, x * x);
    }
}

// Neumaier's compensated running sum: the cumulative lengths stay exact to rounding
// however many panels the path has.
struct CompensatedSum {
    double sum = 0, compensation = 0;
    void add(double v) {
        const double t = sum + v;
        compensation += std::abs(sum) >= std::abs(v) ? (sum - t) + v : (v - t) + sum;
        sum = t;
    }
    double value() const { return sum + compensation; }
};

}  // namespace

ArcLength::ArcLength(const PiecewisePolynomial<3>& path) : path_(path) {
    for (std::size_t i = 0; i < path_.pieces.size(); ++i) {
        piece_first_panel_.push_back(panels_.size());
        double scale = 0;
        for (int k = 0; k <= 64; ++k) scale = std::max(scale, speed(path_.pieces[i], k / 64.0));
        std::size_t budget = kPanelBudget;
        add_panels(i, 0.0, 1.0, 0, scale, budget);
    }
    piece_first_panel_.push_back(panels_.size());
    CompensatedSum running;
    std::size_t piece = 0;
    for (auto& panel : panels_) {
        while (piece <= panel.piece) {
            if (piece == panel.piece) piece_start_.push_back(running.value());
            ++piece;
        }
        panel.s0 = running.value();
        panel_start_.push_back(panel.s0);
        running.add(panel.length);
    }
    total_ = running.value();
    piece_start_.push_back(total_);
    for (std::size_t k = 0; k < panels_.size(); ++k) add_segments(k, panel_start_[k], panel_end(k), 0);
    for (const auto& segment : segments_) segment_start_.push_back(segment.s_begin);
}

double ArcLength::panel_end(std::size_t k) const { return k + 1 < panels_.size() ? panel_start_[k + 1] : total_; }

// Halves [s_begin, s_end] until the polynomial of each half is within rounding of U, or the
// depth limit is reached (then the segment polishes its polynomial by Newton's method).
void ArcLength::add_segments(std::size_t k, double s_begin, double s_end, int depth) {
    const Panel& panel = panels_[k];
    Segment segment;
    segment.s_begin = s_begin;
    segment.s_end = s_end;
    segment.center = (s_begin + s_end) / 2;
    segment.inverse_half = 2 / (s_end - s_begin);
    segment.piece = static_cast<std::uint32_t>(panel.piece);
    segment.panel = static_cast<std::uint32_t>(k);
    // A panel of zero length has one point, s_begin, which locate() answers from x_begin.
    const Fit fit = s_end > s_begin ? fit_segment(panel, segment) : Fit::within_rounding;
    const double mid = segment.center;
    if (fit == Fit::too_coarse && depth < kMaxSegmentDepth && mid > s_begin && mid < s_end) {
        add_segments(k, s_begin, mid, depth + 1);
        add_segments(k, mid, s_end, depth + 1);
        return;
    }
    segment.newton = fit != Fit::within_rounding;
    segment.x_begin = s_begin == panel_start_[k] ? panel.x0 : root(panel, s_begin);
    segment.x_end = s_end == panel_end(k) ? panel.x1 : root(panel, s_end);
    segments_.push_back(segment);
}

// Interpolates the exact roots x(sigma) at the Chebyshev points, turns the series into powers
// of sigma (evaluated by Estrin's scheme at run time) and checks the result, evaluated exactly
// as locate() does, against exact roots between the nodes: |x - U(s)| |dS/dx| must be within
// 2^-51 of |x| dS/dx and of the panel's length. That is the rounding of the Newton iteration
// it replaces, whose root is rounded in x (and in the panel's y) and whose S has the rounding
// of the panel's series; the polynomial's own sum rounds by an ulp or two of x. A fit that
// fails although its series has converged (its last two coefficients are below 2^-56 of x)
// fails by rounding, which halving would not cure.
ArcLength::Fit ArcLength::fit_segment(const Panel& panel, Segment& segment) const {
    // sigma as locate() computes it, from the rounded center and scale: s = center + sigma / scale.
    // The roots in double-double; the series of their differences from one of them in double.
    const auto& t = tables<kM>();
    std::array<DoubleDouble, kM + 1> roots{};
    for (int k = 0; k <= kM; ++k) {
        roots[k] = x_of(panel, root_y(panel, DoubleDouble(segment.center) + DoubleDouble(t.node[k]) / segment.inverse_half));
    }
    const DoubleDouble reference = roots[kM / 2];
    std::array<double, kM + 1> f{};
    double largest = 0;
    for (int k = 0; k <= kM; ++k) {
        f[k] = static_cast<double>(roots[k] - reference);
        largest = std::max(largest, std::abs(static_cast<double>(roots[k])));
    }
    const std::array<double, kM + 1> chebyshev = chebyshev_coefficients<kM>(f);
    const auto& powers = chebyshev_powers();
    std::array<double, kM + 1> monomial{};
    for (int k = kM; k >= 0; --k) {
        for (int j = 0; j <= k; ++j) monomial[j] += chebyshev[k] * powers[k][j];
    }
    segment.x = monomial;
    segment.x[0] = static_cast<double>(reference + monomial[0]);
    const bool converged = std::abs(chebyshev[kM]) + std::abs(chebyshev[kM - 1]) <= 0x1p-56 * largest;
    const Fit failure = converged ? Fit::rounding : Fit::too_coarse;

    const auto& poly = path_.pieces[panel.piece];
    constexpr int kChecks = 3 * kM;  // three between each pair of nodes, on average
    for (int j = 0; j < kChecks; ++j) {
        const double half = (segment.s_end - segment.s_begin) / 2;
        const double s = segment.center + half * std::cos(std::numbers::pi * (j + 0.5) / kChecks);
        const DoubleDouble exact = x_of(panel, root_y(panel, s));
        const double slope = speed(poly, static_cast<double>(exact));
        const double error = std::abs(static_cast<double>(DoubleDouble(evaluate(segment, s)) - exact)) * slope;
        const double tolerance = 0x1p-51 * (std::abs(static_cast<double>(exact)) * slope + panel.length);
        if (!(error <= tolerance)) return failure;
    }
    return Fit::within_rounding;
}

// The root at s in the panel's y, in double-double for the fits: the double root y, then one
// Newton step from it on the series evaluated in double-double at that double y (quadratic
// convergence takes its error of about 1e-16 to about 1e-32), or the whole bracketed
// iteration in double-double should the step not be that small.
DoubleDouble ArcLength::root_y(const Panel& panel, const DoubleDouble& s) const {
    const DoubleDouble target = s - panel.s0;
    const double start = static_cast<double>(target);
    const double y = solve(panel, start, 2 * start / panel.length - 1);
    const double half_width = (panel.x1 - panel.x0) / 2;
    const double slope = speed(path_.pieces[panel.piece], panel.x0 + half_width * (y + 1)) * half_width;
    const DoubleDouble correction = (clenshaw<DoubleDouble>(panel.antiderivative, y, panel.terms) - target) / slope;
    if (!(std::abs(correction.hi) < 1e-12)) return solve(panel, target, target / panel.length * 2 - 1);
    return DoubleDouble(y) - correction;
}

double ArcLength::root(const Panel& panel, double s) const { return static_cast<double>(x_of(panel, root_y(panel, s))); }

template <class Real>
Real ArcLength::x_of(const Panel& panel, Real y) {
    return panel.x0 + (Real{panel.x1} - panel.x0) / 2 * (y + 1);
}

double ArcLength::evaluate(const Segment& segment, double s) {
    return estrin(segment.x, (s - segment.center) * segment.inverse_half);
}

void ArcLength::add_panels(std::size_t piece, double x0, double x1, int depth, double scale, std::size_t& budget) {
    const auto& t = tables<kN>();
    const auto& poly = path_.pieces[piece];
    std::array<double, kN + 1> f{};
    double largest = 0;
    for (int k = 0; k <= kN; ++k) {
        f[k] = speed(poly, x0 + (x1 - x0) * (t.node[k] + 1) / 2);
        largest = std::max(largest, f[k]);
    }
    const std::array<double, kN + 1> a = chebyshev_coefficients<kN>(f);
    const double tail = std::abs(a[kN - 1]) + std::abs(a[kN]);
    if (tail > kTailTolerance * std::max(largest, scale) && depth < kMaxDepth && budget >= 2) {
        --budget;  // one panel becomes two
        const double mid = (x0 + x1) / 2;
        add_panels(piece, x0, mid, depth + 1, scale, budget);
        add_panels(piece, mid, x1, depth + 1, scale, budget);
        return;
    }
    // Antiderivative of sum a_j T_j: int T_0 = T_1, int T_1 = T_2/4 + c,
    // int T_j = T_{j+1}/(2(j+1)) - T_{j-1}/(2(j-1)); scaled by dx/dy and pinned to 0 at y = -1.
    Panel panel;
    panel.piece = piece;
    panel.x0 = x0;
    panel.x1 = x1;
    auto& b = panel.antiderivative;
    b[1] += a[0];
    b[2] += a[1] / 4;
    for (int j = 2; j <= kN; ++j) {
        b[j + 1] += a[j] / (2.0 * (j + 1));
        b[j - 1] -= a[j] / (2.0 * (j - 1));
    }
    const double half_width = (x1 - x0) / 2;
    double at_minus_one = 0;
    for (int k = 1; k <= kN + 1; ++k) {
        b[k] *= half_width;
        at_minus_one += (k % 2 == 0 ? 1.0 : -1.0) * b[k];
    }
    b[0] = -at_minus_one;
    panel.length = clenshaw<double>(b, 1.0);
    panel.terms = trimmed(b);
    panels_.push_back(panel);
}

// Solves panel_length_to(y) = target by Newton's method from y, kept inside the bracket
// (bisection fallback). The iterates depend only on (target, y).
template <class Real>
Real ArcLength::solve(const Panel& panel, Real target, Real y) const {
    const auto& poly = path_.pieces[panel.piece];
    const double half_width = (panel.x1 - panel.x0) / 2;
    // A bracket this narrow has reached rounding; after a Newton step this small, the next
    // error (the step squared, by quadratic convergence) is below rounding.
    constexpr bool precise = std::is_same_v<Real, DoubleDouble>;
    const Real resolution = precise ? 1e-31 : 4e-16, small_step = precise ? 1e-17 : 1e-10;
    // The fits look a little past the panel's end: the next panel starts at the running sum
    // of the lengths, which may exceed s0 + length by an ulp, and a root clamped there would
    // put a kink into the function being fitted.
    const Real edge = precise ? 1 + 0x1p-40 : 1;
    if (!(y > -edge && y < edge)) y = std::clamp(y, -edge, edge);
    Real lo = -edge, hi = edge;
    for (int iteration = 0; iteration < 200; ++iteration) {
        const Real residual = panel_length_to(panel, y) - target;
        if (residual > 0) hi = y; else if (residual < 0) lo = y; else break;
        const double slope = speed(poly, panel.x0 + half_width * static_cast<double>(y + 1)) * half_width;
        const Real newton = y - residual / slope;
        if (newton == y) break;  // converged to rounding
        const bool inside = newton > lo && newton < hi;  // false also for slope == 0
        const Real next = inside ? newton : (lo + hi) / 2;
        const Real step = next - y;
        y = next;
        using std::abs;
        if ((inside && abs(step) < small_step) || hi - lo < resolution) break;
    }
    return y;
}

template <class Real>
Real ArcLength::panel_length_to(const Panel& panel, Real y) const {
    return clenshaw<Real>(panel.antiderivative, y, panel.terms);
}

double ArcLength::at(const PathLocation& where) const {
    const auto first = panels_.begin() + static_cast<std::ptrdiff_t>(piece_first_panel_[where.piece]);
    const auto last = panels_.begin() + static_cast<std::ptrdiff_t>(piece_first_panel_[where.piece + 1]);
    auto it = std::upper_bound(first, last, where.x, [](double x, const Panel& p) { return x < p.x0; });
    const Panel& panel = it == first ? *first : *(it - 1);
    const double y = std::clamp(2 * (where.x - panel.x0) / (panel.x1 - panel.x0) - 1, -1.0, 1.0);
    return panel.s0 + panel_length_to(panel, y);
}

std::size_t ArcLength::newton_segment_count() const {
    return static_cast<std::size_t>(std::count_if(segments_.begin(), segments_.end(), [](const Segment& g) { return g.newton; }));
}

std::size_t ArcLength::find_segment(double s, const ArcLengthHint& hint, bool left) const {
    const std::size_t n = segments_.size();
    auto contains = [&](std::size_t k) {
        const double lo = segments_[k].s_begin, hi = segments_[k].s_end;
        return left ? (lo < s && s <= hi) || (k == 0 && s <= hi) : (lo <= s && s < hi) || (k + 1 == n && s >= lo);
    };
    if (hint.segment < n) {
        if (contains(hint.segment)) return hint.segment;
        if (hint.segment + 1 < n && contains(hint.segment + 1)) return hint.segment + 1;
        if (hint.segment > 0 && contains(hint.segment - 1)) return hint.segment - 1;
    }
    auto it = left ? std::lower_bound(segment_start_.begin(), segment_start_.end(), s)
                   : std::upper_bound(segment_start_.begin(), segment_start_.end(), s);
    const auto k = static_cast<std::size_t>(it - segment_start_.begin());
    return k == 0 ? 0 : std::min(k - 1, n - 1);
}

PathLocation ArcLength::locate(double s, ArcLengthHint& hint, bool left) const {
    // The ends exactly, so that the body starts and stops on the path's end points.
    if (!(s > 0)) return {panels_.front().piece, panels_.front().x0};
    if (!(s < total_)) return {panels_.back().piece, panels_.back().x1};
    // Strictly inside the hint's segment (the common case in order) left and right agree.
    std::size_t k = hint.segment;
    if (!(k < segments_.size() && s > segments_[k].s_begin && s < segments_[k].s_end)) k = find_segment(s, hint, left);
    hint.segment = k;
    const Segment& segment = segments_[k];
    double x;
    if (s == segment.s_begin) {
        x = segment.x_begin;
    } else if (s == segment.s_end) {
        x = segment.x_end;
    } else {
        x = evaluate(segment, s);
        if (segment.newton) {
            const Panel& panel = panels_[segment.panel];
            x = x_of(panel, solve(panel, s - panel.s0, (x - panel.x0) / ((panel.x1 - panel.x0) / 2) - 1));
        }
    }
    return {segment.piece, std::clamp(x, 0.0, 1.0)};
}

}  // namespace scriptmotion
