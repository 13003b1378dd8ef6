#include "eval_scene_gltf.hpp"

#include "exit_codes.hpp"

namespace scriptmotion::cli {

int eval_scene_gltf(const EvalOptions&, const Scene&, TimeWindow, const SampleTimes*) {
    throw UsageError("--format gltf and glb do not take a scene yet");
}

}  // namespace scriptmotion::cli
