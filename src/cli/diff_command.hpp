#pragma once
// `scriptmotion diff A B`: compare two outputs of eval column by column (scriptmotion(1) diff).

#include <CLI/CLI.hpp>

#include <string>

namespace scriptmotion::cli {

struct DiffOptions {
    std::string a, b;
    double abs = 0;  ///< absolute tolerance; with rel = 0 too, values must be identical
    double rel = 0;  ///< relative tolerance, of max(|a|, |b|)
    std::string columns;
};

void setup_diff(CLI::App& app, DiffOptions& options);
/// 0: within tolerance, 1: beyond (kExitDiffer). Throws UsageError when the files are not
/// outputs of eval or cannot be compared, InputError when one cannot be read.
int run_diff(const DiffOptions& options);

}  // namespace scriptmotion::cli
