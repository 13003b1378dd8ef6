#pragma once
// `scriptmotion eval SPEC`: sample Y(t) and write it (cli.md).

#include <CLI/CLI.hpp>

#include <cstddef>
#include <optional>
#include <string>

namespace scriptmotion::cli {

struct EvalOptions {
    std::string spec;
    std::optional<double> dt, rate;
    std::optional<std::size_t> samples;
    std::string at, times;
    std::optional<double> from, to;
    std::string format, columns, output;
    int precision = 0;
    bool body_frame = false;
    double max_samples = 1e8;  ///< refuse larger requests (they would run for hours)
};

void setup_eval(CLI::App& app, EvalOptions& options);
int run_eval(const EvalOptions& options);

}  // namespace scriptmotion::cli
