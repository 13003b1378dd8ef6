#pragma once
// Where each key path of a spec stands in its file: what turns a rule broken at a key path
// into "FILE:LINE:COL: error: KEY.PATH: message".

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/spec/spec_override.hpp>

#include <map>
#include <string>

namespace scriptmotion {

/// Where each key path of a spec stands in its file, for error messages.
struct SourceMap {
    std::string file = "<spec>";                       ///< file name as given, "<stdin>" for standard input
    std::map<std::string, SourceLocation> locations;   ///< full key path -> position of its node
    /// Prepended to every key path given to find(), diagnose() and fail(): "bodies.slider" for
    /// a body of a scene, so that the rules of one body name the body's keys in the file.
    std::string prefix;
    /// The overrides the spec was read with: a problem at or under an override's key path is
    /// reported as the override's ("--set KEY.PATH=VALUE: ..."), without a line of the file.
    SpecOverrides overrides;

    /// key_path under the prefix: "bodies.slider.path" for "path", "bodies.slider" for "".
    std::string full_path(const std::string& key_path) const;

    /// The last override whose key path holds full_path(key_path), or null.
    const SpecOverride* override_of(const std::string& key_path) const;

    /// The location of full_path(key_path), or of its nearest recorded parent ("a.b[2].c" -> "a.b[2]" -> "a.b" -> "a").
    SourceLocation find(const std::string& key_path) const;
    /// A Diagnostic about key_path, located by find().
    Diagnostic diagnose(Severity severity, const std::string& key_path, std::string message) const;
    /// Throws SpecError about key_path.
    [[noreturn]] void fail(const std::string& key_path, std::string message) const;
};

}  // namespace scriptmotion
