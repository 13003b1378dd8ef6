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

Spec load_spec_argument(const std::string& path) {
    return path == "-" ? read_spec(std::cin, "<stdin>") : load_spec(path);
}

Motion load_motion(const std::string& path) { return build_motion(load_spec_argument(path)); }

SceneSpec load_scene_argument(const std::string& path) {
    return path == "-" ? read_scene(std::cin, "<stdin>") : load_scene(path);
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
