#include <scriptmotion/arclength.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace scriptmotion {
namespace {

constexpr int kN = kPanelDegree;
constexpr int kM = kInverseDegree;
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
template <std::size_t M>
double clenshaw(const std::array<double, M>& c, double y, std::size_t terms = M) {
    double b1 = 0, b2 = 0;
    for (std::size_t k = terms - 1; k >= 1; --k) {
        const double b0 = c[k] + 2 * y * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    return c[0] + y * b1 - b2;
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
    panel.length = clenshaw(b, 1.0);
    panel.terms = trimmed(b);
    fit_inverse(panel);
    panels_.push_back(panel);
}

// Chebyshev interpolant of y(sigma), sigma = 2 (s - s0) / length - 1, from exact inverses at
// the Chebyshev points: a start for Newton that depends only on s, so that an answer does not
// depend on what was asked before it, and that is usually within 1e-12 so one step finishes.
void ArcLength::fit_inverse(Panel& panel) const {
    const auto& t = tables<kM>();
    std::array<double, kM + 1> f{};
    for (int k = 0; k <= kM; ++k) {
        const double target = (t.node[k] + 1) / 2 * panel.length;
        f[k] = solve(panel, target, t.node[k]);
    }
    panel.inverse = chebyshev_coefficients<kM>(f);
    panel.inverse_terms = trimmed(panel.inverse);
}

// Solves panel_length_to(y) = target by Newton's method from y, kept inside the bracket
// (bisection fallback). The iterates depend only on (target, y).
double ArcLength::solve(const Panel& panel, double target, double y) const {
    const auto& poly = path_.pieces[panel.piece];
    const double half_width = (panel.x1 - panel.x0) / 2;
    if (!(y > -1 && y < 1)) y = std::clamp(y, -1.0, 1.0);
    double lo = -1, hi = 1;
    for (int iteration = 0; iteration < 200; ++iteration) {
        const double residual = panel_length_to(panel, y) - target;
        if (residual > 0) hi = y; else if (residual < 0) lo = y; else break;
        const double slope = speed(poly, panel.x0 + half_width * (y + 1)) * half_width;
        const double newton = y - residual / slope;
        if (newton == y) break;  // converged to rounding
        const bool inside = newton > lo && newton < hi;  // false also for slope == 0
        const double next = inside ? newton : (lo + hi) / 2;
        const double step = next - y;
        y = next;
        // Quadratic convergence: after a Newton step this small the error is below rounding.
        if ((inside && std::abs(step) < 1e-10) || hi - lo < 4e-16) break;
    }
    return y;
}

double ArcLength::panel_length_to(const Panel& panel, double y) const {
    return clenshaw(panel.antiderivative, y, panel.terms);
}

double ArcLength::at(const PathLocation& where) const {
    const auto first = panels_.begin() + static_cast<std::ptrdiff_t>(piece_first_panel_[where.piece]);
    const auto last = panels_.begin() + static_cast<std::ptrdiff_t>(piece_first_panel_[where.piece + 1]);
    auto it = std::upper_bound(first, last, where.x, [](double x, const Panel& p) { return x < p.x0; });
    const Panel& panel = it == first ? *first : *(it - 1);
    const double y = std::clamp(2 * (where.x - panel.x0) / (panel.x1 - panel.x0) - 1, -1.0, 1.0);
    return panel.s0 + panel_length_to(panel, y);
}

std::size_t ArcLength::find_panel(double s, const ArcLengthHint& hint, bool left) const {
    const std::size_t n = panels_.size();
    auto contains = [&](std::size_t k) {
        const double lo = panel_start_[k];
        const double hi = k + 1 < n ? panel_start_[k + 1] : total_;
        return left ? (lo < s && s <= hi) || (k == 0 && s <= hi) : (lo <= s && s < hi) || (k + 1 == n && s >= lo);
    };
    if (hint.panel < n) {
        if (contains(hint.panel)) return hint.panel;
        if (hint.panel + 1 < n && contains(hint.panel + 1)) return hint.panel + 1;
        if (hint.panel > 0 && contains(hint.panel - 1)) return hint.panel - 1;
    }
    auto it = left ? std::lower_bound(panel_start_.begin(), panel_start_.end(), s)
                   : std::upper_bound(panel_start_.begin(), panel_start_.end(), s);
    const auto k = static_cast<std::size_t>(it - panel_start_.begin());
    return k == 0 ? 0 : std::min(k - 1, n - 1);
}

PathLocation ArcLength::locate(double s, ArcLengthHint& hint, bool left) const {
    // The ends exactly, so that the body starts and stops on the path's end points.
    if (!(s > 0)) return {panels_.front().piece, panels_.front().x0};
    if (!(s < total_)) return {panels_.back().piece, panels_.back().x1};
    const std::size_t k = find_panel(s, hint, left);
    const Panel& panel = panels_[k];
    const double half_width = (panel.x1 - panel.x0) / 2;
    const double target = s - panel.s0;
    const double y = solve(panel, target, clenshaw(panel.inverse, 2 * target / panel.length - 1, panel.inverse_terms));
    hint.panel = k;
    return {panel.piece, std::clamp(panel.x0 + half_width * (y + 1), 0.0, 1.0)};
}

}  // namespace scriptmotion
