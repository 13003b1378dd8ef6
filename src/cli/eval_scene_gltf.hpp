#pragma once
// eval SCENE --format gltf|glb: one node per body, the scene's hierarchy as glTF parent-child
// nodes (scriptmotion(1) SCENES). The eval command calls this once it has checked the options
// common to every format and the window.

#include "eval_command.hpp"

#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/scene/scene.hpp>

namespace scriptmotion::cli {

/// Writes the scene's glTF asset for --dt/--rate/--samples/--at (times) or --tolerance (times
/// null) over window, to -o or standard output, and reports as eval does for one body.
/// Returns the exit code.
int eval_scene_gltf(const EvalOptions& options, const Scene& scene, TimeWindow window, const SampleTimes* times);

}  // namespace scriptmotion::cli
