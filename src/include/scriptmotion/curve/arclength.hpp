#pragma once
// Arc length S(u) of a 3-D piecewise polynomial path and its inverse U(s).
//
// S is integrated once, at build time, on adaptive panels: each polynomial piece is split
// until the Chebyshev interpolant of the speed |C'| on a panel has a tail below 1e-15 of its
// magnitude, and the panel stores the Chebyshev series of the antiderivative (the article's
// eq. 1.4.16, corrected per the errata: the integral runs per segment in the local variable).
// U(s) = S^-1(s) is the root of S(u) = s (article 1.4.22; errata 1.4.31: dU/ds = 1 / |C'(U(s))|).
// At build time each panel's s range is cut into segments, on each of which a polynomial of
// degree kInverseDegree in s is fitted to roots of the panel's series found to double-double
// precision (Newton's method in double, kept inside a bracket by bisection, then one Newton
// step in double-double) and verified against such roots at 3 kInverseDegree points between
// its nodes to be within rounding of U (ArcLength::fit_segment); a segment is halved until it
// is. locate() then costs one polynomial (Estrin's scheme) and no root finding. Where no fit
// is good enough the polynomial is the start of Newton's method instead. The roots are those
// of the series that at() evaluates, so S(U(s)) = s to rounding for the S the library reports.
// Sequential lookups pass an ArcLengthHint, so that the segment is found without a search.

#include <scriptmotion/curve/piecewise.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace scriptmotion {

struct DoubleDouble;

/// Degree of the Chebyshev interpolant of the speed on a panel.
inline constexpr int kPanelDegree = 20;
/// Degree of the polynomial approximation of U(s) on a segment.
inline constexpr int kInverseDegree = 13;  // 14 coefficients: four levels of Estrin's tree

/// Where the arc length s falls on the path: a piece and its local variable.
struct PathLocation {
    std::size_t piece = 0;  ///< index into PiecewisePolynomial::pieces
    double x = 0;           ///< local variable of the piece, in [0, 1]
};

/// The segment of the last inversion, so that sequential lookups skip the binary search. The
/// answer itself never depends on the hint: the same s gives the same bits in any order.
struct ArcLengthHint {
    std::size_t segment = static_cast<std::size_t>(-1);  ///< segment of the last answer, or -1 for none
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
    /// Number of segments of the inverse, and how many of them need Newton's method.
    std::size_t segment_count() const { return segments_.size(); }
    std::size_t newton_segment_count() const;
    /// Arc length at the start of each piece, and the total at the end (size pieces + 1).
    const std::vector<double>& piece_starts() const { return piece_start_; }

private:
    struct Panel {
        std::size_t piece = 0;
        double x0 = 0, x1 = 1;  // the panel's range in the piece's local variable
        double s0 = 0;          // arc length at x0
        double length = 0;      // arc length of the panel
        std::array<double, kPanelDegree + 2> antiderivative{};  // Chebyshev series in y, zero at y = -1
        std::uint8_t terms = kPanelDegree + 2;                  // coefficients of antiderivative that matter
    };
    // x = U(s) on [s_begin, s_end] within one panel: sum x_k sigma^k, sigma = (s - center) * inverse_half.
    struct Segment {
        double s_begin = 0, s_end = 0;  // absolute arc lengths
        double center = 0, inverse_half = 0;
        std::array<double, kInverseDegree + 1> x{};  // monomial coefficients, in the piece's local variable
        double x_begin = 0, x_end = 0;               // the exact roots at s_begin and s_end
        std::uint32_t piece = 0, panel = 0;
        bool newton = false;  // the fit is not within rounding: polish it by Newton's method
    };

    void add_panels(std::size_t piece, double x0, double x1, int depth, double scale, std::size_t& budget);
    void add_segments(std::size_t panel, double s_begin, double s_end, int depth);
    enum class Fit { within_rounding, too_coarse, rounding };  // rounding: fails, but halving would not help
    Fit fit_segment(const Panel& panel, Segment& segment) const;
    DoubleDouble root_y(const Panel& panel, const DoubleDouble& s) const;  // the root at absolute s, in the panel's y
    double root(const Panel& panel, double s) const;              // the same in the piece's x
    template <class Real>
    static Real x_of(const Panel& panel, Real y);
    static double evaluate(const Segment& segment, double s);
    template <class Real>
    Real solve(const Panel& panel, Real target, Real y) const;
    template <class Real>
    Real panel_length_to(const Panel& panel, Real y) const;
    double panel_end(std::size_t k) const;
    std::size_t find_segment(double s, const ArcLengthHint& hint, bool left) const;

    PiecewisePolynomial<3> path_;
    std::vector<Panel> panels_;
    std::vector<double> panel_start_;  // s0 of each panel
    std::vector<Segment> segments_;
    std::vector<double> segment_start_;  // s_begin of each segment, for binary search
    std::vector<double> piece_start_;
    std::vector<std::size_t> piece_first_panel_;
    double total_ = 0;
};

}  // namespace scriptmotion
