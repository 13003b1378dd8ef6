#pragma once
// eval SPEC --format usda: a stage of kinematic rigid bodies (scriptmotion(1) USD), a
// single-body spec as a scene of one body.

#include "eval_command.hpp"

#include <scriptmotion/scene/scene.hpp>

namespace scriptmotion::cli {

/// Checks the options that apply to USD, builds the stage for --dt/--rate/--samples/--at or
/// --tolerance, writes it to -o or standard output and returns the exit code.
int eval_usd(const EvalOptions& options, const Scene& scene);

}  // namespace scriptmotion::cli
