// The arc length's method (curve/arclength.hpp). Each polynomial piece is split into panels
// until the Chebyshev interpolant of the speed |C'| on a panel has a tail below 1e-15 of its
// magnitude; the panel stores the Chebyshev series of the antiderivative. Each panel's s range
// is cut into segments, on each of which a polynomial in s is fitted to roots of the panel's
// series found to double-double precision (Newton's method in double, kept inside a bracket by
// bisection, then one Newton step in double-double) and verified against such roots between its
// nodes to be within rounding of U; a segment is halved until it is. locate() then costs one
// polynomial (Estrin's scheme) and no root finding. Where no fit is good enough the polynomial
// is the start of Newton's method instead.

#include <scriptmotion/curve/arclength.hpp>

#include "curve/arclength_layout.hpp"
#include "curve/double_double.hpp"
#include "curve/piecewise_eval.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <numbers>
#include <thread>
#include <type_traits>

namespace scriptmotion {

using arc_length_detail::Fit;
using arc_length_detail::kInverseDegree;
using arc_length_detail::kPanelDegree;
using arc_length_detail::Layout;
using arc_length_detail::Panel;
using arc_length_detail::PanelSegments;
using arc_length_detail::Segment;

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

// Chebyshev coefficient j of the interpolant through values f at the points cos(pi k / N).
template <int N>
double chebyshev_coefficient(const std::array<double, N + 1>& f, int j) {
    const auto& t = tables<N>();
    double sum = 0;
    for (int k = 0; k <= N; ++k) sum += (k == 0 || k == N ? 0.5 : 1.0) * f[k] * t.cosine[j][k];
    double a = sum * 2 / N;
    if (j == 0 || j == N) a /= 2;
    return a;
}

// All of them.
template <int N>
std::array<double, N + 1> chebyshev_coefficients(const std::array<double, N + 1>& f) {
    std::array<double, N + 1> a{};
    for (int j = 0; j <= N; ++j) a[j] = chebyshev_coefficient<N>(f, j);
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

template <class Real>
Real x_of(const Panel& panel, Real y) {
    return panel.x0 + (Real{panel.x1} - panel.x0) / 2 * (y + 1);
}

double evaluate(const Segment& segment, double s) {
    return estrin(segment.x, (s - segment.center) * segment.inverse_half);
}

template <class Real>
Real panel_length_to(const Panel& panel, Real y) {
    return clenshaw<Real>(panel.antiderivative, y, panel.terms);
}

// Solves panel_length_to(y) = target by Newton's method from y, kept inside the bracket
// (bisection fallback). The iterates depend only on (target, y).
template <class Real>
Real solve(const PolynomialPiece<3>& poly, const Panel& panel, Real target, Real y) {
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

// The segments of U on one panel (see arclength.hpp): a pure function of the panel and its
// s range, built on the panel's first lookup.
class SegmentBuilder {
public:
    SegmentBuilder(const PolynomialPiece<3>& poly, const Panel& panel, std::size_t index, double start, double end)
        : poly_(poly), panel_(panel), index_(index), start_(start), end_(end) {}

    std::vector<Segment> build() {
        add_segments(start_, end_, 0);
        return std::move(segments_);
    }

private:
    void add_segments(double s_begin, double s_end, int depth);
    Fit fit_segment(Segment& segment) const;
    DoubleDouble root_y(const DoubleDouble& s) const;
    double root(double s) const { return static_cast<double>(x_of(panel_, root_y(s))); }

    const PolynomialPiece<3>& poly_;
    const Panel& panel_;
    std::size_t index_;
    double start_, end_;  // the panel's s range: its s0, and the next panel's
    std::vector<Segment> segments_;
};

// Halves [s_begin, s_end] until the polynomial of each half is within rounding of U, or the
// depth limit is reached (then the segment polishes its polynomial by Newton's method).
void SegmentBuilder::add_segments(double s_begin, double s_end, int depth) {
    Segment segment;
    segment.s_begin = s_begin;
    segment.s_end = s_end;
    segment.center = (s_begin + s_end) / 2;
    segment.inverse_half = 2 / (s_end - s_begin);
    segment.piece = static_cast<std::uint32_t>(panel_.piece);
    segment.panel = static_cast<std::uint32_t>(index_);
    // A panel of zero length has one point, s_begin, which locate() answers from x_begin.
    const Fit fit = s_end > s_begin ? fit_segment(segment) : Fit::within_rounding;
    const double mid = segment.center;
    if (fit == Fit::too_coarse && depth < kMaxSegmentDepth && mid > s_begin && mid < s_end) {
        add_segments(s_begin, mid, depth + 1);
        add_segments(mid, s_end, depth + 1);
        return;
    }
    segment.newton = fit != Fit::within_rounding;
    segment.x_begin = s_begin == start_ ? panel_.x0 : root(s_begin);
    segment.x_end = s_end == end_ ? panel_.x1 : root(s_end);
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
Fit SegmentBuilder::fit_segment(Segment& segment) const {
    // sigma as locate() computes it, from the rounded center and scale: s = center + sigma / scale.
    // The roots in double-double; the series of their differences from one of them in double.
    const auto& t = tables<kM>();
    std::array<DoubleDouble, kM + 1> roots{};
    for (int k = 0; k <= kM; ++k) {
        roots[k] = x_of(panel_, root_y(DoubleDouble(segment.center) + DoubleDouble(t.node[k]) / segment.inverse_half));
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

    constexpr int kChecks = 3 * kM;  // three between each pair of nodes, on average
    for (int j = 0; j < kChecks; ++j) {
        const double half = (segment.s_end - segment.s_begin) / 2;
        const double s = segment.center + half * std::cos(std::numbers::pi * (j + 0.5) / kChecks);
        const DoubleDouble exact = x_of(panel_, root_y(s));
        const double slope = speed(poly_, static_cast<double>(exact));
        const double error = std::abs(static_cast<double>(DoubleDouble(evaluate(segment, s)) - exact)) * slope;
        const double tolerance = 0x1p-51 * (std::abs(static_cast<double>(exact)) * slope + panel_.length);
        if (!(error <= tolerance)) return failure;
    }
    return Fit::within_rounding;
}

// The root at s in the panel's y, in double-double for the fits: the double root y, then one
// Newton step from it on the series evaluated in double-double at that double y (quadratic
// convergence takes its error of about 1e-16 to about 1e-32), or the whole bracketed
// iteration in double-double should the step not be that small.
DoubleDouble SegmentBuilder::root_y(const DoubleDouble& s) const {
    const Panel& panel = panel_;
    const DoubleDouble target = s - panel.s0;
    const double start = static_cast<double>(target);
    const double y = solve(poly_, panel, start, 2 * start / panel.length - 1);
    const double half_width = (panel.x1 - panel.x0) / 2;
    const double slope = speed(poly_, panel.x0 + half_width * (y + 1)) * half_width;
    const DoubleDouble correction = (clenshaw<DoubleDouble>(panel.antiderivative, y, panel.terms) - target) / slope;
    if (!(std::abs(correction.hi) < 1e-12)) return solve(poly_, panel, target, target / panel.length * 2 - 1);
    return DoubleDouble(y) - correction;
}

// Splits [x0, x1] of a piece until the Chebyshev interpolant of the speed has converged, and
// appends the panels with the series of their antiderivatives.
void add_panels(const PolynomialPiece<3>& poly, std::size_t piece, double x0, double x1, int depth, double scale,
                std::size_t& budget, std::vector<Panel>& panels) {
    const auto& t = tables<kN>();
    std::array<double, kN + 1> f{};
    double largest = 0;
    for (int k = 0; k <= kN; ++k) {
        f[k] = speed(poly, x0 + (x1 - x0) * (t.node[k] + 1) / 2);
        largest = std::max(largest, f[k]);
    }
    // The tail first: a panel that is split needs no other coefficient.
    const double tail = std::abs(chebyshev_coefficient<kN>(f, kN - 1)) + std::abs(chebyshev_coefficient<kN>(f, kN));
    if (tail > kTailTolerance * std::max(largest, scale) && depth < kMaxDepth && budget >= 2) {
        --budget;  // one panel becomes two
        const double mid = (x0 + x1) / 2;
        add_panels(poly, piece, x0, mid, depth + 1, scale, budget, panels);
        add_panels(poly, piece, mid, x1, depth + 1, scale, budget, panels);
        return;
    }
    // Antiderivative of sum a_j T_j: int T_0 = T_1, int T_1 = T_2/4 + c,
    // int T_j = T_{j+1}/(2(j+1)) - T_{j-1}/(2(j-1)); scaled by dx/dy and pinned to 0 at y = -1.
    const std::array<double, kN + 1> a = chebyshev_coefficients<kN>(f);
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
    panels.push_back(panel);
}

// The segments of panel k, built and published. Two threads may both build them; one
// publishes, the other drops its copy (the same bits).
[[gnu::noinline]] const PanelSegments& build_segments(const Layout& layout, const PiecewisePolynomial<3>& path,
                                                      std::size_t k) {
    std::atomic<const PanelSegments*>& slot = layout.segments[k];
    const Panel& panel = layout.panels[k];
    auto fresh = std::make_unique<PanelSegments>();
    fresh->segments = SegmentBuilder(path.pieces[panel.piece], panel, k, layout.panel_start[k], layout.panel_end(k)).build();
    const PanelSegments* expected = nullptr;
    if (slot.compare_exchange_strong(expected, fresh.get(), std::memory_order_acq_rel, std::memory_order_acquire)) {
        return *fresh.release();
    }
    return *expected;
}

// The segments of panel k, built on first use.
const PanelSegments& segments_of(const Layout& layout, const PiecewisePolynomial<3>& path, std::size_t k) {
    if (const PanelSegments* built = layout.segments[k].load(std::memory_order_acquire)) return *built;
    return build_segments(layout, path, k);
}

// Whether s falls in the segment, on its left or right side at its ends (see find_segment).
bool contains(const Segment& segment, double s, bool left) {
    return left ? segment.s_begin < s && s <= segment.s_end : segment.s_begin <= s && s < segment.s_end;
}

// The last segment of a panel that starts at or before s (left: before s); the first always
// does. Most panels have a few segments: a short scan, else a binary search.
const Segment& segment_in(const std::vector<Segment>& segments, double s, bool left) {
    const std::size_t n = segments.size();
    std::size_t j = 1;
    if (n <= 8) {
        if (left) {
            while (j < n && segments[j].s_begin < s) ++j;
        } else {
            while (j < n && segments[j].s_begin <= s) ++j;
        }
    } else {
        auto starts_before = [&](const Segment& g) { return left ? g.s_begin < s : g.s_begin <= s; };
        j = static_cast<std::size_t>(std::partition_point(segments.begin() + 1, segments.end(), starts_before) - segments.begin());
    }
    return segments[j - 1];
}

// The segment of s: the last one that starts at or before s (left: before s) over the whole
// path, so the same for every hint. Segments tile [0, length] without gaps, so one that
// contains s (contains()) is that segment: the hint's neighbours are tried first, and the
// first segment of the next panel. hinted: whether the hint comes from this layout.
const Segment& find_segment(const Layout& layout, const PiecewisePolynomial<3>& path, double s, ArcLengthHint& hint,
                            bool left, bool hinted) {
    const std::size_t n = layout.panels.size();
    if (hinted) {  // then its panel's segments are built, and its segment is one of them
        const std::vector<Segment>& segments = layout.segments[hint.panel].load(std::memory_order_acquire)->segments;
        const auto j = static_cast<std::size_t>(hint.segment - segments.data());
        for (std::size_t i : {j, j + 1, j - 1}) {
            if (i < segments.size() && contains(segments[i], s, left)) {
                hint.segment = &segments[i];
                return segments[i];
            }
        }
        if (j + 1 == segments.size() && hint.panel + 1 < n) {
            const PanelSegments* next = layout.segments[hint.panel + 1].load(std::memory_order_acquire);
            if (next != nullptr && contains(next->segments.front(), s, left)) {
                ++hint.panel;
                hint.segment = next->segments.data();
                return next->segments.front();
            }
        }
    }
    const auto& starts = layout.panel_start;
    auto it = left ? std::lower_bound(starts.begin(), starts.end(), s) : std::upper_bound(starts.begin(), starts.end(), s);
    const auto k = static_cast<std::size_t>(it - starts.begin());
    const std::size_t panel = k == 0 ? 0 : std::min(k - 1, n - 1);
    const Segment& segment = segment_in(segments_of(layout, path, panel).segments, s, left);
    hint.panel = panel;
    hint.segment = &segment;
    return segment;
}

}  // namespace

arc_length_detail::Layout::~Layout() {
    if (!segments) return;
    for (std::size_t k = 0; k < panels.size(); ++k) delete segments[k].load(std::memory_order_acquire);
}

ArcLength::ArcLength(const PiecewisePolynomial<3>& path) : path_(path) {
    auto layout = std::make_shared<Layout>();
    std::vector<Panel>& panels = layout->panels;
    for (std::size_t i = 0; i < path_.pieces.size(); ++i) {
        layout->piece_first_panel.push_back(panels.size());
        double scale = 0;
        for (int k = 0; k <= 64; ++k) scale = std::max(scale, speed(path_.pieces[i], k / 64.0));
        std::size_t budget = kPanelBudget;
        add_panels(path_.pieces[i], i, 0.0, 1.0, 0, scale, budget, panels);
    }
    layout->piece_first_panel.push_back(panels.size());
    CompensatedSum running;
    std::size_t piece = 0;
    for (auto& panel : panels) {
        while (piece <= panel.piece) {
            if (piece == panel.piece) piece_start_.push_back(running.value());
            ++piece;
        }
        panel.s0 = running.value();
        layout->panel_start.push_back(panel.s0);
        running.add(panel.length);
    }
    total_ = running.value();
    layout->total = total_;
    piece_start_.push_back(total_);
    layout->segments = std::make_unique<std::atomic<const PanelSegments*>[]>(panels.size());  // all null
    layout_ = std::move(layout);
    static std::atomic<std::uint64_t> next_id{1};
    id_ = next_id.fetch_add(1, std::memory_order_relaxed);
}

void ArcLength::prepare() const {
    if (!layout_) return;
    const std::size_t n = layout_->panels.size();
    constexpr std::size_t kChunk = 16;  // panels per claim: a few ms of work
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto work = [&] {
        try {
            for (std::size_t first; (first = next.fetch_add(kChunk)) < n;) {
                for (std::size_t k = first; k < std::min(first + kChunk, n); ++k) segments_of(*layout_, path_, k);
            }
        } catch (...) {
            const std::lock_guard<std::mutex> lock(failure_mutex);
            if (!failure) failure = std::current_exception();
            next = n;
        }
    };
    const std::size_t threads = std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()), n / (4 * kChunk) + 1);
    std::vector<std::thread> helpers;
    for (std::size_t i = 1; i < threads; ++i) helpers.emplace_back(work);
    work();
    for (auto& helper : helpers) helper.join();
    if (failure) std::rethrow_exception(failure);
}

double ArcLength::at(const PathLocation& where) const {
    const std::vector<Panel>& panels = layout_->panels;
    const auto first = panels.begin() + static_cast<std::ptrdiff_t>(layout_->piece_first_panel[where.piece]);
    const auto last = panels.begin() + static_cast<std::ptrdiff_t>(layout_->piece_first_panel[where.piece + 1]);
    auto it = std::upper_bound(first, last, where.x, [](double x, const Panel& p) { return x < p.x0; });
    const Panel& panel = it == first ? *first : *(it - 1);
    const double y = std::clamp(2 * (where.x - panel.x0) / (panel.x1 - panel.x0) - 1, -1.0, 1.0);
    return panel.s0 + panel_length_to(panel, y);
}

ArcLengthCounts arc_length_counts(const ArcLength& arc_length) {
    arc_length.prepare();
    const Layout& layout = *arc_length.layout_;
    ArcLengthCounts counts;
    counts.panels = layout.panels.size();
    for (std::size_t k = 0; k < counts.panels; ++k) {
        for (const Segment& g : layout.segments[k].load(std::memory_order_acquire)->segments) {
            ++counts.segments;
            if (g.newton) ++counts.newton_segments;
        }
    }
    return counts;
}


PathLocation ArcLength::locate(double s, ArcLengthHint& hint, bool left) const {
    const Layout& layout = *layout_;
    // The ends exactly, so that the body starts and stops on the path's end points.
    if (!(s > 0)) return {layout.panels.front().piece, layout.panels.front().x0};
    if (!(s < total_)) return {layout.panels.back().piece, layout.panels.back().x1};
    // Strictly inside the hint's segment (the common case in order) left and right agree.
    const Segment* segment = hint.segment;
    const bool hinted = hint.arc_length == id_;
    if (!(hinted && s > segment->s_begin && s < segment->s_end)) {
        segment = &find_segment(layout, path_, s, hint, left, hinted);
        hint.arc_length = id_;
    }
    double x;
    if (s == segment->s_begin) {
        x = segment->x_begin;
    } else if (s == segment->s_end) {
        x = segment->x_end;
    } else {
        x = evaluate(*segment, s);
        if (segment->newton) {
            const Panel& panel = layout.panels[segment->panel];
            x = x_of(panel, solve(path_.pieces[panel.piece], panel, s - panel.s0, (x - panel.x0) / ((panel.x1 - panel.x0) / 2) - 1));
        }
    }
    return {segment->piece, std::clamp(x, 0.0, 1.0)};
}

}  // namespace scriptmotion
