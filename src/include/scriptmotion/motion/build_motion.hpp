#pragma once
// From a spec to its motion: every rule of scriptmotion-spec(5) checked once, here.

#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/spec/spec.hpp>

namespace scriptmotion {

/// Checks every rule of the spec and builds its motion. Throws SpecError (with the file,
/// line, column and key path of the offending node) for the first rule broken. The rules:
/// path and timing degrees and counts, knot vectors, cusps of the path, t'(v) > 0 on every
/// piece, s within [0, path length], the rules of each form in scriptmotion-spec(5), and the numeric
/// range of scriptmotion-spec(5) (lengths, times and rates a double holds, so that every
/// number the motion gives is finite).
Motion build_motion(const Spec& spec);

}  // namespace scriptmotion
