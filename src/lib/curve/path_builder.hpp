#pragma once
// The path step of build_motion(): the `path` section (or the points of `keys`) checked and
// turned into polynomial pieces. Throws SpecError through source.fail(); appends warnings.

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/math.hpp>
#include <scriptmotion/curve/piecewise.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <functional>
#include <string>
#include <vector>

namespace scriptmotion {

/// |dC/dx| on a piece of the path: its extremes, exact (curve/polynomial.hpp), in long double so that
/// their squares and cubes neither overflow nor underflow.
struct PieceSpeeds {
    long double smallest = 0, largest = 0;
};

/// A path checked by check_path_speed, with the extremes of |dC/dx| it found on each piece
/// (the numeric range checks need them again: scale_bounds.hpp).
struct CheckedPath {
    PiecewisePolynomial<3> path;
    std::vector<PieceSpeeds> speeds;  ///< one per piece of path
};

/// The path as polynomial pieces, checked (cusps are errors, near cusps warnings).
CheckedPath build_path(const PathSpec& spec, const SourceMap& source, Diagnostics& warnings);

/// The parameters u_i of a `through` path: u_0 = 0, u_{i+1} = u_i + |p_{i+1} - p_i|^alpha;
/// closed adds the parameter of the closing segment back to p_0 (size points + 1).
std::vector<double> through_parameters(const std::vector<Vec3>& points, Parameterization parameterization, bool closed);

/// The C2 cubic through `points` (natural ends, or a periodic loop when closed), checked:
/// enough points, no two consecutive equal. `key` names the list in messages ("path.through"),
/// point_key(i) its point i ("path.through[3]", "keys[3].p").
CheckedPath build_through_path(const std::vector<Vec3>& points, Parameterization parameterization, bool closed,
                               const std::string& key, const std::function<std::string(std::size_t)>& point_key,
                               const SourceMap& source, Diagnostics& warnings);

/// Cusps, near cusps and stops of the path: exact minimum of |C'| on every piece
/// (scriptmotion-spec(5) PATH).
/// Pieces of zero length are removed (with a warning). `key` names the list of points in
/// messages, e.g. "path.bspline.points". Returns the extremes of |dC/dx| on each piece kept,
/// the same as path_piece_speeds(path) afterwards.
std::vector<PieceSpeeds> check_path_speed(PiecewisePolynomial<3>& path, const std::string& key,
                                          const SourceMap& source, Diagnostics& warnings);

/// The extremes of |dC/dx| on each piece of the path.
std::vector<PieceSpeeds> path_piece_speeds(const PiecewisePolynomial<3>& path);

}  // namespace scriptmotion
