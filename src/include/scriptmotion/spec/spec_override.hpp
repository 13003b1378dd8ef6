#pragma once
// `KEY.PATH=VALUE` overrides of a spec (scriptmotion(1), --set): a value, written in YAML, put
// at a key path of the parsed document before the spec is read, so that it is checked as if the
// file held it, and every error about it names the override instead of a line of the file.

#include <string>
#include <vector>

namespace scriptmotion {

/// One override: the YAML text `value` put at `key_path` ("timing.ease_in_out.duration",
/// "path.through[2]", "bodies.tray.timing.repeat.count").
struct SpecOverride {
    std::string key_path;  ///< the key path, as the spec's error messages name it
    std::string value;     ///< YAML text: a number, a list, a mapping, ...
    std::string origin;    ///< how messages name the override: "--set KEY.PATH=VALUE"
};

/// Overrides in the order given: a later one applies after (and so over) an earlier one.
using SpecOverrides = std::vector<SpecOverride>;

/// "KEY.PATH=VALUE" split at its first '=', named "--set KEY.PATH=VALUE" in messages. Throws
/// SpecError (file: the spec it applies to) for text without '=' or with an empty key path.
SpecOverride parse_override(const std::string& text, const std::string& file);

/// parse_override for each of texts.
SpecOverrides parse_overrides(const std::vector<std::string>& texts, const std::string& file);

/// Whether full_path is key_path or a key path under it ("a.b[1].c" is under "a.b").
bool key_path_within(const std::string& full_path, const std::string& key_path);

}  // namespace scriptmotion
