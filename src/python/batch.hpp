#pragma once
// Sampling into caller-owned Samples (sample(out=...)) and many motions at once on every core
// (sample_many), on the library's state_columns.hpp. Works on the Python objects' arrays only,
// so it needs none of module.cpp's types.

#include <scriptmotion/motion/motion.hpp>

#include <nanobind/nanobind.h>

#include <optional>
#include <vector>

namespace scriptmotion::python {

/// Fills the arrays of the Samples `out` (rows = len(times), float64, C-contiguous, writable,
/// body_frame as asked) with the states at times, the GIL released; returns out. Throws
/// ValueError for arrays of another shape or kind.
nanobind::object sample_into_samples(const Motion& motion, nanobind::handle times, bool body_frame,
                                     std::optional<double> step, nanobind::handle out);

/// The states of each motion at the same times: a dict of arrays shaped (motions, times, ...),
/// "t" shaped (times,), on `threads` threads (0: every core) with the GIL released.
nanobind::dict sample_many(const std::vector<const Motion*>& motions, nanobind::handle times, bool body_frame,
                           std::optional<double> step, unsigned threads);

}  // namespace scriptmotion::python
