#include <scriptmotion/spec/spec_override.hpp>

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/text_quote.hpp>

namespace scriptmotion {

SpecOverride parse_override(const std::string& text, const std::string& file) {
    const std::string origin = "--set " + escape_text(text, kQuoteLimit, 0);
    const auto equals = text.find('=');
    if (equals == std::string::npos) {
        throw SpecError(Diagnostic{Severity::error, file, {}, origin, "expected KEY.PATH=VALUE (no '=' found)"});
    }
    if (equals == 0) throw SpecError(Diagnostic{Severity::error, file, {}, origin, "expected KEY.PATH=VALUE (the key path is empty)"});
    return SpecOverride{text.substr(0, equals), text.substr(equals + 1), origin};
}

SpecOverrides parse_overrides(const std::vector<std::string>& texts, const std::string& file) {
    SpecOverrides out;
    for (const std::string& text : texts) out.push_back(parse_override(text, file));
    return out;
}

bool key_path_within(const std::string& full_path, const std::string& key_path) {
    if (full_path.compare(0, key_path.size(), key_path) != 0) return false;
    if (full_path.size() == key_path.size()) return true;
    const char next = full_path[key_path.size()];
    return next == '.' || next == '[';
}

}  // namespace scriptmotion
