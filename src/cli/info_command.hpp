#pragma once
// `scriptmotion info SPEC`: time range, path length, spans and the extremes of the motion;
// with --max-* limits for CI (exit 1 and say where a limit is exceeded).

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace scriptmotion::cli {

struct InfoOptions {
    std::string spec;
    std::vector<std::string> overrides;  // --set KEY.PATH=VALUE
    bool json = false;
    std::optional<double> max_speed, max_accel, max_angular_speed, max_angular_accel;
    std::optional<bool> progress;  // --progress, --no-progress; none: when stderr is a terminal
};

void setup_info(CLI::App& app, InfoOptions& options);
int run_info(const InfoOptions& options, std::ostream& out);

}  // namespace scriptmotion::cli
