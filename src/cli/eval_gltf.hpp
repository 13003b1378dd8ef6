#pragma once
// eval --format gltf or glb: the scene's keys (output/gltf_scene.hpp), planned before the file opens,
// and what --verbose says about them.

#include "eval_plan.hpp"
#include "eval_support.hpp"

#include <scriptmotion/scene/scene.hpp>

#include <cstddef>
#include <optional>

namespace scriptmotion::cli {

/// Writes the asset of every body, or of `only` (--body), over window; returns the exit status.
int eval_gltf(const EvalPlan& plan, const Scene& scene, std::optional<std::size_t> only, TimeWindow window,
              EvalTimes& times);

}  // namespace scriptmotion::cli
