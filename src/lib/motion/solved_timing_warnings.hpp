#pragma once
// The warnings of a timing the library solved (timing.fastest), which the spec does not spell
// out: each is said of the solved timing at the key the spec does have, `timing.fastest`.

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/spec/source_map.hpp>

namespace scriptmotion {

/// Adds the warnings of building the solved timing (`solved`, whose key paths are those of the
/// timing.bspline it is) to `warnings`, located at timing.fastest. The multiplicities of its
/// knots are left out: the solver places them where its pieces join as smoothly as it built
/// them (scriptmotion-spec(5) TIMING), which the knot rule cannot see.
void add_solved_timing_warnings(const Diagnostics& solved, const SourceMap& source, Diagnostics& warnings);

}  // namespace scriptmotion
