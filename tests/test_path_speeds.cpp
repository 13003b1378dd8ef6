// The extremes of |dC/dx| that the path checks find are handed on to the numeric range checks
// (build_motion computes them once): they must be what path_piece_speeds finds on the path
// that is kept, also when pieces of zero length are dropped.

#include "curve/path_builder.hpp"

#include <scriptmotion/spec/spec.hpp>

#include <doctest/doctest.h>

using namespace scriptmotion;

namespace {

void check_handed_on(const PathSpec& path, std::size_t dropped) {
    const SourceMap source;
    Diagnostics warnings;
    const CheckedPath checked = build_path(path, source, warnings);
    const std::vector<PieceSpeeds> again = path_piece_speeds(checked.path);
    REQUIRE(checked.speeds.size() == checked.path.pieces.size());
    REQUIRE(again.size() == checked.speeds.size());
    for (std::size_t i = 0; i < again.size(); ++i) {
        CHECK(checked.speeds[i].smallest == again[i].smallest);  // the same, not merely close
        CHECK(checked.speeds[i].largest == again[i].largest);
    }
    std::size_t skipped = 0;
    for (const auto& w : warnings) skipped += w.format().find("has zero length and is skipped") != std::string::npos;
    CHECK(skipped == dropped);
}

}  // namespace

TEST_CASE("path speeds: the checks hand on the extremes of |dC/dx| that path_piece_speeds finds") {
    PathSpec path;
    path.points = {{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {4, 1, 2}, {6, 0, 2}, {7, 3, 1}, {9, 2, 0}};
    check_handed_on(path, 0);
    // Four coincident control points of a cubic (at 0, so that the piece's coefficients are
    // exactly 0): the piece they alone shape has zero length. Speeds of very different sizes.
    path.points = {{-3, -1, 0}, {-2e-3, 1, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {2e5, 1, 0}, {3e5, -1, 1}};
    check_handed_on(path, 1);
    path.form = PathSpec::Form::through;
    path.points = {{0, 0, 0}, {1, 2, 0}, {3, 3, 1}, {1e-4, 1, 2}};
    check_handed_on(path, 0);
}
