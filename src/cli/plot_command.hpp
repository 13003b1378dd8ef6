#pragma once
// `scriptmotion plot SPEC -o FILE.svg`: draw the motion as an SVG figure (output/svg_plot.hpp);
// for a scene, the world motion of the body --body names.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace scriptmotion::cli {

struct PlotCommandOptions {
    std::string spec;
    std::vector<std::string> overrides;  // --set KEY.PATH=VALUE
    std::optional<std::string> body;   ///< a scene's body to draw (required for a scene, refused otherwise)
    std::string output;                ///< FILE.svg, or - / empty for standard output
    std::optional<double> dt;          ///< time between balls; default (to - from) / 24
    std::optional<double> from, to;
    std::string view = "auto";         ///< auto, xy, xz, yz or iso
    double scale_v = 1.0 / 12, scale_a = 1.0 / 12;
    std::optional<double> max_speed, max_accel;  ///< limits drawn in the limit panels
};

void setup_plot(CLI::App& app, PlotCommandOptions& options);
int run_plot(const PlotCommandOptions& options);

}  // namespace scriptmotion::cli
