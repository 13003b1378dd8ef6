#include "validate_command.hpp"

#include "exit_codes.hpp"
#include "spec_input.hpp"

#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <iostream>
#include <vector>

namespace scriptmotion::cli {

void setup_validate(CLI::App& app, ValidateOptions& o) {
    app.add_option("SPEC", o.spec, "spec file (YAML), - for standard input")->required();
    add_override_option(app, o.overrides);
}

int run_validate(const ValidateOptions& o) {
    // Errors go to main, which prints them; a scene's warnings name their bodies' key paths.
    const SceneSpec spec = load_scene_argument(o.spec, o.overrides);
    const std::vector<Diagnostic> warnings =
        spec.scene ? build_scene(spec).warnings() : build_motion(spec.bodies.front().motion).warnings();
    for (const Diagnostic& warning : warnings) std::cerr << warning.format() << '\n';
    return kExitOk;
}

}  // namespace scriptmotion::cli
