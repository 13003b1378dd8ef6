#pragma once
// Overrides applied to a parsed document (spec_override.hpp): each value parsed as YAML and put
// at its key path, the nodes on the way copied so that an alias elsewhere keeps the file's value.

#include <scriptmotion/spec/spec_override.hpp>

#include "spec/yaml_tree.hpp"

namespace scriptmotion {

/// Puts each override's value into tree, in order: an absent key of a mapping is added (and
/// absent mappings on the way, a null counting as an empty mapping), a list item must exist.
/// The reader then checks the result as any spec, so an unknown key is still an error. Throws
/// SpecError naming the override for a key path that does not fit the document or a value that
/// is not YAML.
void apply_overrides(YamlTree& tree, const SpecOverrides& overrides);

}  // namespace scriptmotion
