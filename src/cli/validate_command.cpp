#include "validate_command.hpp"

#include "exit_codes.hpp"
#include "spec_input.hpp"

#include <iostream>

namespace scriptmotion::cli {

void setup_validate(CLI::App& app, ValidateOptions& o) {
    app.add_option("SPEC", o.spec, "spec file (YAML), - for standard input")->required();
}

int run_validate(const ValidateOptions& o) {
    const Motion motion = load_motion(o.spec);  // errors go to main, which prints them
    for (const Diagnostic& warning : motion.warnings()) std::cerr << warning.format() << '\n';
    return kExitOk;
}

}  // namespace scriptmotion::cli
