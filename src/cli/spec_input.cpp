#include "spec_input.hpp"

#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/scene/body_lookup.hpp>

#include "exit_codes.hpp"

#include <charconv>
#include <cmath>
#include <iostream>

namespace scriptmotion::cli {

void add_override_option(CLI::App& app, std::vector<std::string>& overrides) {
    app.add_option("--set", overrides, "put VALUE (YAML) at the spec's KEY.PATH, as if the file held it (repeatable)")
        ->type_name("KEY.PATH=VALUE")
        ->allow_extra_args(false);
}

Spec load_spec_argument(const std::string& path, const std::vector<std::string>& overrides) {
    const std::string name = path == "-" ? "<stdin>" : path;
    const SpecOverrides parsed = parse_overrides(overrides, name);
    return path == "-" ? read_spec(std::cin, name, parsed) : load_spec(path, parsed);
}

Motion load_motion(const std::string& path) { return build_motion(load_spec_argument(path)); }

SceneSpec load_scene_argument(const std::string& path, const std::vector<std::string>& overrides) {
    const std::string name = path == "-" ? "<stdin>" : path;
    const SpecOverrides parsed = parse_overrides(overrides, name);
    return path == "-" ? read_scene(std::cin, name, parsed) : load_scene(path, parsed);
}

std::optional<double> parse_time(const std::string& text) {
    const auto first = text.find_first_not_of(" \t");
    const auto last = text.find_last_not_of(" \t");
    if (first == std::string::npos) return std::nullopt;
    const char* begin = text.data() + first;
    const char* end = text.data() + last + 1;
    if (*begin == '+') ++begin;
    double value = 0;
    const auto result = std::from_chars(begin, end, value);
    if (result.ec != std::errc() || result.ptr != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

}  // namespace scriptmotion::cli
