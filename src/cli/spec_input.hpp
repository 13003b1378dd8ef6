#pragma once
// Loading a spec for a command, and strict parsing of numbers typed on the command line.

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/motion/motion.hpp>

#include <optional>
#include <string>

namespace scriptmotion::cli {

/// load_spec + build_motion; lets SpecError and InputError through for main to map.
Motion load_motion(const std::string& path);

/// The whole of `text` as a finite number, or nothing.
std::optional<double> parse_time(const std::string& text);

}  // namespace scriptmotion::cli
