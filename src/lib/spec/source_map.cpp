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

const SpecOverride* SourceMap::override_of(const std::string& key_path) const {
    const std::string path = full_path(key_path);
    for (auto it = overrides.rbegin(); it != overrides.rend(); ++it) {
        if (key_path_within(path, it->key_path)) return &*it;
    }
    return nullptr;
}

Diagnostic SourceMap::diagnose(Severity severity, const std::string& key_path, std::string message) const {
    if (const SpecOverride* o = override_of(key_path)) {
        // The value came from the command line, not the file: name the override, and the key
        // path inside its value when the problem is deeper than the key it sets.
        const std::string path = full_path(key_path);
        return Diagnostic{severity, file, {}, path == o->key_path ? o->origin : o->origin + ": " + path,
                          std::move(message)};
    }
    return Diagnostic{severity, file, find(key_path), full_path(key_path), std::move(message)};
}

void SourceMap::fail(const std::string& key_path, std::string message) const {
    throw SpecError(diagnose(Severity::error, key_path, std::move(message)));
}

}  // namespace scriptmotion
