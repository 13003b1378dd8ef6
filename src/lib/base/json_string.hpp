#pragma once
// A string as a JSON string literal, the one way every JSON output of the library quotes text.

#include <nlohmann/json.hpp>

#include <string>

namespace scriptmotion {

/// "text" with JSON's escapes (\n, \", \u001f ...); bytes that are not UTF-8 become U+FFFD.
inline std::string json_string(const std::string& text) {
    return nlohmann::json(text).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace scriptmotion
