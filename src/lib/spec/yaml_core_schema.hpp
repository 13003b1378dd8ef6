#pragma once
// What a plain scalar means under the YAML 1.2 core schema, shared by the tag checks of
// spec_yaml.cpp and the type checks of spec_reader.cpp.

#include <optional>
#include <string>

namespace scriptmotion {

/// The number forms of the core schema: [-+]?[0-9]+, 0o[0-7]+ and 0x[0-9a-fA-F]+ are integers;
/// [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)? is a real; .inf, -.inf and .nan (in
/// their three spellings) are not finite.
enum class NumberKind { none, integer, real, not_finite };

NumberKind classify_number(const std::string& text);

/// True for 0x... and 0o... (integers that !!float does not take).
bool is_hex_or_octal(const std::string& text);

/// True for the core schema's null: empty, ~, null, Null, NULL.
bool is_null_text(const std::string& text);

/// The core schema's booleans: true, True, TRUE, false, False, FALSE.
std::optional<bool> boolean_value(const std::string& text);

}  // namespace scriptmotion
