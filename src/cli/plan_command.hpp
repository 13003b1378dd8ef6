#pragma once
// `scriptmotion plan SPEC [-o OUT]`: the spec with its timing.fastest replaced by the solved
// timing as an explicit velocity spline (timing.bspline), which evaluates bit for bit as the
// fastest form does (scriptmotion(1) PLAN, scriptmotion-spec(5) TIMING).

#include <CLI/CLI.hpp>

#include <string>

namespace scriptmotion::cli {

struct PlanOptions {
    std::string spec;
    std::string output;  ///< -o: empty for standard output
};

void setup_plan(CLI::App& app, PlanOptions& options);
int run_plan(const PlanOptions& options);

}  // namespace scriptmotion::cli
