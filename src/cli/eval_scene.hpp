#pragma once
// eval of a scene (a spec with `bodies`): every body's rows with a leading body column, or one
// body's (--body) as one body's output; in the world frame or each body's parent's (--frame).
// scriptmotion(1) SCENES.

#include "eval_command.hpp"

#include <scriptmotion/scene/scene.hpp>

namespace scriptmotion::cli {

/// run_eval for a scene, once the options that need no spec are checked. Returns the exit code.
int eval_scene(const EvalOptions& options, const Scene& scene);

}  // namespace scriptmotion::cli
