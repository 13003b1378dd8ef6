#pragma once
// Loading a spec for a command, and strict parsing of numbers typed on the command line.

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace scriptmotion::cli {

/// Adds --set KEY.PATH=VALUE (repeatable) to a command that reads a spec, collected in overrides.
void add_override_option(CLI::App& app, std::vector<std::string>& overrides);

/// The spec named on the command line: "-" is standard input (named "<stdin>"), anything else
/// a file, with the --set overrides put into it. Lets SpecError and InputError through for main to map.
Spec load_spec_argument(const std::string& path, const std::vector<std::string>& overrides = {});

/// load_spec_argument + build_motion.
Motion load_motion(const std::string& path);

/// The spec named on the command line in either form (a single-body spec or a scene), read as
/// load_spec_argument reads it.
SceneSpec load_scene_argument(const std::string& path, const std::vector<std::string>& overrides = {});

/// The whole of `text` as a finite number, or nothing.
std::optional<double> parse_time(const std::string& text);

}  // namespace scriptmotion::cli
