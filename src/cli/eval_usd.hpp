#pragma once
// eval --format usda: the scene's USD stage (output/usd.hpp), planned before the file opens.

#include "eval_plan.hpp"
#include "eval_support.hpp"

#include <scriptmotion/scene/scene.hpp>

#include <cstddef>
#include <optional>

namespace scriptmotion::cli {

/// Writes the stage of every body, or of `only` (--body), over window; returns the exit status.
int eval_usd(const EvalPlan& plan, const Scene& scene, std::optional<std::size_t> only, TimeWindow window,
             EvalTimes& times);

}  // namespace scriptmotion::cli
