#pragma once
// `scriptmotion validate SPEC`: check a spec without sampling it; print warnings and errors.

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace scriptmotion::cli {

struct ValidateOptions {
    std::string spec;
    std::vector<std::string> overrides;  // --set KEY.PATH=VALUE
};

void setup_validate(CLI::App& app, ValidateOptions& options);
int run_validate(const ValidateOptions& options);

}  // namespace scriptmotion::cli
