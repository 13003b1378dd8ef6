#pragma once
// The rotation step of build_motion(): the `rotation` section (or the orientations of `keys`)
// checked against scriptmotion-spec(5) ROTATION and turned into the curve that Motion::at() evaluates.

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/curve/arclength.hpp>
#include <scriptmotion/rotation/rotation.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/timing/timing.hpp>

#include <vector>

namespace scriptmotion {

/// Checks the rotation rules of scriptmotion-spec(5) ROTATION and builds the rotation, one case per form. The linear motion is
/// needed for the time range (through) and for the tangent along the travelled path
/// (follow_path). Orientations on every key of `keys` define rotation.through at the key times
/// (the keys part of build_motion has already rejected partial or doubled orientations).
/// Throws SpecError; appends warnings.
Rotation build_rotation(const Spec& spec, const ArcLength& arc_length, const Timing& timing, bool closed_path,
                        std::vector<Diagnostic>& warnings);

/// The aim frame of rotation.look_at: forward and up checked as follow_path's. Throws SpecError.
LookAtFrame look_at_frame(const RotationSpec& rotation, const SourceMap& source);

/// follow_path's exact check (scriptmotion-spec(5) ROTATION): over the part of the path travelled in the time
/// range, the first time the tangent comes within 1e-6 rad of +-up is an error and within 5
/// degrees a warning. The set where it does is found per piece from the roots of the
/// polynomial |up x C'|^2 - sin^2(theta) |C'|^2, and the first time the body reaches it from
/// the roots of s(v) - s_boundary on the timing's pieces: no sampling.
void check_follow_path(const FollowPathFrame& frame, const ArcLength& arc_length, const Timing& timing,
                       bool closed_path, const SourceMap& source, std::vector<Diagnostic>& warnings);

}  // namespace scriptmotion
