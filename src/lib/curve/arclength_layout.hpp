#pragma once
// Private to the library and its tests: how ArcLength stores S(u) and U(s). S is a Chebyshev
// series per panel, built with the ArcLength; U is a polynomial per segment of a panel's s
// range, built per panel on the panel's first lookup (or by ArcLength::prepare()), because the
// fits cost nearly all of the set-up and a motion is often built without being sampled
// everywhere (validate, info, a short eval window). A panel's segments are a pure function of
// the panel, so whichever thread or copy builds them first, they are the same bits.

#include <scriptmotion/curve/arclength.hpp>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace scriptmotion::arc_length_detail {

/// Degree of the Chebyshev interpolant of the speed on a panel.
inline constexpr int kPanelDegree = 20;
/// Degree of the polynomial approximation of U(s) on a segment.
inline constexpr int kInverseDegree = 13;  // 14 coefficients: four levels of Estrin's tree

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

enum class Fit { within_rounding, too_coarse, rounding };  // rounding: fails, but halving would not help

/// The segments of U on one panel, in order of s; they cover [panel start, panel end].
struct PanelSegments {
    std::vector<Segment> segments;
};

/// Everything but the path: immutable once built, except that each panel's segments appear
/// (once, atomically) on first use. Shared by copies of the ArcLength.
struct Layout {
    std::vector<Panel> panels;
    std::vector<double> panel_start;  // s0 of each panel, for binary search
    std::vector<std::size_t> piece_first_panel;
    double total = 0;
    std::unique_ptr<std::atomic<const PanelSegments*>[]> segments;  // one per panel, null until built

    Layout() = default;
    Layout(const Layout&) = delete;
    Layout& operator=(const Layout&) = delete;
    ~Layout();
    double panel_end(std::size_t k) const { return k + 1 < panels.size() ? panel_start[k + 1] : total; }
};

}  // namespace scriptmotion::arc_length_detail

namespace scriptmotion {

/// Sizes of an ArcLength, for tests and benchmarks. Builds every segment first.
struct ArcLengthCounts {
    std::size_t panels = 0;          ///< quadrature panels
    std::size_t segments = 0;        ///< segments of the inverse
    std::size_t newton_segments = 0;  ///< of those, the ones that polish their fit by Newton's method
};
ArcLengthCounts arc_length_counts(const ArcLength& arc_length);

}  // namespace scriptmotion
