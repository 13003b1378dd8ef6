#pragma once
// `scriptmotion validate SPEC`: check a spec without sampling it; print warnings and errors.

#include <CLI/CLI.hpp>

#include <string>

namespace scriptmotion::cli {

struct ValidateOptions {
    std::string spec;
};

void setup_validate(CLI::App& app, ValidateOptions& options);
int run_validate(const ValidateOptions& options);

}  // namespace scriptmotion::cli
