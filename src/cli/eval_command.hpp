#pragma once
// `scriptmotion eval SPEC`: sample Y(t) and write it (scriptmotion(1) eval).

#include <CLI/CLI.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace scriptmotion::cli {

struct EvalOptions {
    std::string spec;
    std::vector<std::string> overrides;  // --set KEY.PATH=VALUE
    std::optional<double> dt, rate;
    std::optional<std::size_t> samples;
    std::string at, times;
    std::optional<double> from, to;
    std::string format, columns, output;
    int precision = 0;
    bool body_frame = false;
    std::string velocity = "exact";  ///< exact, or step (scriptmotion(1) STEP VELOCITIES)
    std::optional<double> step;      ///< the step of --velocity step (default --dt, 1/--rate)
    std::string outside = "error";   ///< a time outside the motion's range: error or clamp
    std::string length_unit;   ///< convert lengths on output to this unit (m, cm, mm, in, ft); empty: the spec's
    std::string body;          ///< a scene: only this body (scriptmotion(1) SCENES); empty: every body
    std::string frame;         ///< a scene: world or parent; empty: world (refused for one body when given)
    double max_samples = 1e8;  ///< refuse larger requests (they would run for hours)
    // glTF and GLB only (scriptmotion(1) "glTF options")
    std::optional<double> tolerance;    ///< choose the keys adaptively instead of a sampling option
    std::optional<double> mesh_size;    ///< longest edge of the body's box
    bool no_mesh = false, path_line = false, verbose = false;
    std::string interpolation = "cubic";  ///< cubic or linear
    std::string up = "y";                 ///< y, or z for a parent node turning Z-up into Y-up
    std::optional<bool> progress;         ///< --progress, --no-progress; none: when stderr is a terminal
};

void setup_eval(CLI::App& app, EvalOptions& options);
int run_eval(const EvalOptions& options);

}  // namespace scriptmotion::cli
