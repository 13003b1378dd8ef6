#pragma once
// Arc length S(u) of a 3-D piecewise polynomial path and its inverse U(s).
//
// S is integrated once, at build time, to 1e-15 of its magnitude (the article's eq. 1.4.16, as
// corrected in its errata: per segment, in the local variable). U(s) = S^-1(s) (article 1.4.22;
// dU/ds = 1 / |C'(U(s))|) is evaluated from fits verified to be within rounding of the roots of
// S(u) = s, so S(U(s)) = s to rounding for the S the library reports. The fits cost nearly all
// of the set-up, so a panel's are built on its first lookup (safe from any number of threads:
// the built fits are the same bits whoever builds them), or all at once by prepare().
// Sequential lookups pass an ArcLengthHint, so that the segment is found without a search.

#include <scriptmotion/curve/piecewise.hpp>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace scriptmotion {

namespace arc_length_detail {
struct Layout;
struct Segment;
}  // namespace arc_length_detail
struct ArcLengthCounts;

/// Where the arc length s falls on the path: a piece and its local variable.
struct PathLocation {
    std::size_t piece = 0;  ///< index into PiecewisePolynomial::pieces
    double x = 0;           ///< local variable of the piece, in [0, 1]
};

/// The segment of the last inversion, so that sequential lookups skip the binary search. The
/// answer itself never depends on the hint: the same s gives the same bits in any order.
struct ArcLengthHint {
    std::uint64_t arc_length = 0;                         ///< the ArcLength (its copies) that answered, 0 for none
    std::size_t panel = 0;                                ///< the panel of its answer
    const arc_length_detail::Segment* segment = nullptr;  ///< and the segment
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
    /// The first lookup on a panel builds that panel's fits, unless prepare() has run; after
    /// prepare() locate() never allocates.
    PathLocation locate(double s, ArcLengthHint& hint, bool left = false) const;
    /// Builds the fits of every panel not yet built (on all cores): locate() then costs one
    /// polynomial everywhere, and allocates nothing. Calling it again costs nothing.
    void prepare() const;
    /// The path this arc length belongs to.
    const PiecewisePolynomial<3>& path() const { return path_; }
    /// Arc length at the start of each piece, and the total at the end (size pieces + 1).
    const std::vector<double>& piece_starts() const { return piece_start_; }

private:
    friend ArcLengthCounts arc_length_counts(const ArcLength& arc_length);

    PiecewisePolynomial<3> path_;
    std::shared_ptr<const arc_length_detail::Layout> layout_;  // shared by copies
    std::uint64_t id_ = 0;  // names layout_ in hints: unique to this ArcLength and its copies
    std::vector<double> piece_start_;
    double total_ = 0;
};

}  // namespace scriptmotion
