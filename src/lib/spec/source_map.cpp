#include <scriptmotion/spec/source_map.hpp>

namespace scriptmotion {

std::string SourceMap::full_path(const std::string& key_path) const {
    if (prefix.empty()) return key_path;
    if (key_path.empty()) return prefix;
    return prefix + "." + key_path;
}

SourceLocation SourceMap::find(const std::string& key_path) const {
    std::string path = full_path(key_path);
    while (true) {
        if (auto it = locations.find(path); it != locations.end()) return it->second;
        if (path.empty()) return {};
        // Drop the last component: "a.b[2]" -> "a.b", "a.b" -> "a", "a" -> "".
        const auto cut = path.find_last_of(".[");
        path = cut == std::string::npos ? std::string() : path.substr(0, cut);
    }
}

Diagnostic SourceMap::diagnose(Severity severity, const std::string& key_path, std::string message) const {
    return Diagnostic{severity, file, find(key_path), full_path(key_path), std::move(message)};
}

void SourceMap::fail(const std::string& key_path, std::string message) const {
    throw SpecError(diagnose(Severity::error, key_path, std::move(message)));
}

}  // namespace scriptmotion
