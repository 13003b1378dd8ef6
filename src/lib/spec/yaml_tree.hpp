#pragma once
// A parsed YAML document as a flat tree of nodes with their positions, independent of the
// YAML library (spec_yaml.cpp fills it; spec_reader.cpp walks it). Aliases stay references
// to their anchored node, so an alias bomb costs memory only in proportion to its text;
// the expanded size is bounded when the tree is built (scriptmotion-spec(5) YAML RULES).

#include <scriptmotion/base/error.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace scriptmotion {

/// One node of a YAML document.
struct YamlNode {
    enum class Kind { null, scalar, sequence, mapping, alias };
    Kind kind = Kind::null;
    SourceLocation where;            ///< 1-based position of the node (of the alias, for an alias)
    bool quoted = false;             ///< scalar written in quotes (or tagged !!str): always a string
    std::string tag;                 ///< the node's tag: !!int, !!float, !!str, ..., "!"; empty when it has none
    std::string value;               ///< scalar text
    std::vector<std::uint32_t> items;  ///< sequence: items; mapping: key, value, key, value, ...
    std::uint32_t target = 0;        ///< alias: the anchored node it stands for
};

/// A whole document; nodes[root] is its top node.
struct YamlTree {
    std::string file;
    std::vector<YamlNode> nodes;
    std::uint32_t root = 0;

    /// The node index stands for: follows an alias to its anchored node.
    const YamlNode& resolve(std::uint32_t index) const {
        const YamlNode* node = &nodes[index];
        return node->kind == YamlNode::Kind::alias ? nodes[node->target] : *node;
    }
};

/// Limits that keep hostile input from costing time or memory out of proportion.
inline constexpr std::size_t kMaxSpecBytes = 16u << 20;        ///< 16 MiB of YAML text
inline constexpr std::uint64_t kMaxExpandedNodes = 1000000;    ///< nodes after alias expansion

/// Parses exactly one YAML document. Throws SpecError for text that is not UTF-8
/// (spec_encoding.hpp), syntax errors, several documents, tags other than YAML's own or that
/// do not fit their node (naming its key path), recursive aliases and documents above the limits.
YamlTree parse_yaml(const std::string& text, const std::string& file);

}  // namespace scriptmotion
