#pragma once
// Arc length S(u) of a 3-D piecewise polynomial path and its inverse U(s).
//
// S is integrated once, at build time, on adaptive panels: each polynomial piece is split
// until the Chebyshev interpolant of the speed |C'| on a panel has a tail below 1e-15 of its
// magnitude, and the panel stores the Chebyshev series of the antiderivative (the article's
// eq. 1.4.16, corrected per the errata: the integral runs per segment in the local variable).
// U(s) = S^-1(s) is found by Newton's method on the panel, kept inside the panel's bracket
// with a bisection fallback (article 1.4.22; errata 1.4.31: dU/ds = 1 / |C'(U(s))|).
// Sequential lookups pass an ArcLengthHint, so that the first Newton step is taken from the
// previous answer at no cost.

#include <scriptmotion/piecewise.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace scriptmotion {

/// Degree of the Chebyshev interpolant of the speed on a panel.
inline constexpr int kPanelDegree = 20;
/// Degree of the Chebyshev interpolant of the inverse y(s) on a panel (the Newton start).
inline constexpr int kInverseDegree = 16;

/// Where the arc length s falls on the path: a piece and its local variable.
struct PathLocation {
    std::size_t piece = 0;  ///< index into PiecewisePolynomial::pieces
    double x = 0;           ///< local variable of the piece, in [0, 1]
};

/// The panel of the last inversion, so that sequential lookups skip the binary search. The
/// answer itself never depends on the hint: the same s gives the same bits in any order.
struct ArcLengthHint {
    std::size_t panel = static_cast<std::size_t>(-1);  ///< panel of the last answer, or -1 for none
};

/// S(u) and U(s) for one path.
class ArcLength {
public:
    ArcLength() = default;
    /// Integrates the path. Precondition: the path has at least one piece.
    explicit ArcLength(const PiecewisePolynomial<3>& path);

    /// Total length of the path [L].
    double length() const { return total_; }
    /// Arc length from the start of the path to (piece, x) [L].
    double at(const PathLocation& where) const;
    /// The location at arc length s, s in [0, length()] (clamped). `left` chooses, where s is
    /// exactly at a piece boundary, the piece that ends there rather than the one that starts.
    PathLocation locate(double s, ArcLengthHint& hint, bool left = false) const;
    /// The path this arc length belongs to.
    const PiecewisePolynomial<3>& path() const { return path_; }
    /// Number of quadrature panels (for diagnostics and benchmarks).
    std::size_t panel_count() const { return panels_.size(); }
    /// Arc length at the start of each piece, and the total at the end (size pieces + 1).
    const std::vector<double>& piece_starts() const { return piece_start_; }

private:
    struct Panel {
        std::size_t piece = 0;
        double x0 = 0, x1 = 1;  // the panel's range in the piece's local variable
        double s0 = 0;          // arc length at x0
        double length = 0;      // arc length of the panel
        std::array<double, kPanelDegree + 2> antiderivative{};  // Chebyshev series in y, zero at y = -1
        std::array<double, kInverseDegree + 1> inverse{};       // y as a Chebyshev series in the panel's s
        std::uint8_t terms = kPanelDegree + 2;                  // coefficients of antiderivative that matter
        std::uint8_t inverse_terms = kInverseDegree + 1;        // coefficients of inverse that matter
    };

    void add_panels(std::size_t piece, double x0, double x1, int depth, double scale, std::size_t& budget);
    void fit_inverse(Panel& panel) const;
    double solve(const Panel& panel, double target, double y) const;
    double panel_length_to(const Panel& panel, double y) const;
    std::size_t find_panel(double s, const ArcLengthHint& hint, bool left) const;

    PiecewisePolynomial<3> path_;
    std::vector<Panel> panels_;
    std::vector<double> panel_start_;  // s0 of each panel, for binary search
    std::vector<double> piece_start_;
    std::vector<std::size_t> piece_first_panel_;
    double total_ = 0;
};

}  // namespace scriptmotion
