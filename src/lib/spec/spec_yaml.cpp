// YAML text -> YamlTree, the only file that includes yaml-cpp. The tree is built from the
// parser's events rather than from YAML::Node, because the events keep what the spec rules
// need and YAML::Node loses: whether a scalar was quoted, every key of a mapping (duplicates
// too), and aliases as references whose expanded size can be counted before anything walks it.

#include "spec/yaml_tree.hpp"

#include "spec/spec_encoding.hpp"
#include "spec/yaml_core_schema.hpp"

#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/version.hpp>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <map>
#include <sstream>
#include <string_view>

namespace scriptmotion {
namespace {

constexpr std::string_view kYamlTag = "tag:yaml.org,2002:";
constexpr const char* kAllowedTags = "!!str, !!int, !!float, !!bool, !!null, !!seq and !!map";

// tag:yaml.org,2002:int is written !!int.
std::string short_tag(const std::string& tag) {
    if (tag.rfind(kYamlTag, 0) == 0) return "!!" + tag.substr(kYamlTag.size());
    return tag;
}

SourceLocation location_of(const YAML::Mark& mark) {
    if (mark.is_null()) return {};
    return {mark.line + 1, mark.column + 1};
}

class TreeBuilder : public YAML::EventHandler {
public:
    explicit TreeBuilder(YamlTree& tree) : tree_(tree) {}

    void OnDocumentStart(const YAML::Mark&) override {}
    void OnDocumentEnd() override {}

    void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        finish(add(YamlNode::Kind::null, mark, anchor));
    }

    void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
        const auto it = anchors_.find(anchor);
        if (it == anchors_.end()) fail(mark, "alias to an unknown anchor");
        const std::uint32_t target = it->second;
        if (std::find(open_.begin(), open_.end(), target) != open_.end()) {
            fail(mark, "alias refers to a node that contains it (a recursive document)");
        }
        const std::uint32_t index = add(YamlNode::Kind::alias, mark, 0);
        tree_.nodes[index].target = target;
        expanded_[index] = expanded_[target];
        finish(index);
    }

    void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                  const std::string& value) override {
        // yaml-cpp tags plain scalars "?" and quoted ones "!" (YAML's non-specific tags).
        const std::string t = tag == "?" ? "" : short_tag(tag);
        if (t == "!!null") {
            if (!is_null_text(value)) mismatch(mark, t, value, "a null (~, null, or nothing)");
            finish(add(YamlNode::Kind::null, mark, anchor));
            return;
        }
        if (t == "!!int" && classify_number(value) != NumberKind::integer) {
            mismatch(mark, t, value, "an integer (such as 4, -7, 0x1f or 0o17)");
        }
        if (t == "!!float") {
            const NumberKind kind = classify_number(value);
            if (kind == NumberKind::none || (kind == NumberKind::integer && is_hex_or_octal(value))) {
                mismatch(mark, t, value, "a number (such as 4.5, 1e-3 or 4)");
            }
        }
        if (t == "!!bool" && !boolean_value(value)) mismatch(mark, t, value, "true or false");
        if (t == "!!seq" || t == "!!map") mismatch(mark, t, value, t == "!!seq" ? "a list" : "a mapping");
        if (!(t.empty() || t == "!" || t == "!!str" || t == "!!int" || t == "!!float" || t == "!!bool")) {
            unsupported(mark, t);
        }
        const std::uint32_t index = add(YamlNode::Kind::scalar, mark, anchor);
        YamlNode& node = tree_.nodes[index];
        node.value = value;
        node.tag = t;
        node.quoted = t == "!" || t == "!!str";
        finish(index);
    }

    void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        check_collection_tag(mark, tag, "!!seq", "a list");
        open_.push_back(add(YamlNode::Kind::sequence, mark, anchor));
    }
    void OnSequenceEnd() override { close(); }

    void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value) override {
        check_collection_tag(mark, tag, "!!map", "a mapping");
        open_.push_back(add(YamlNode::Kind::mapping, mark, anchor));
    }
    void OnMapEnd() override { close(); }

    bool has_root() const { return has_root_; }

private:
    [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
        throw SpecError(Diagnostic{Severity::error, tree_.file, location_of(mark), "", message});
    }

    [[noreturn]] void fail_at_next(const YAML::Mark& mark, const std::string& message) const {
        throw SpecError(Diagnostic{Severity::error, tree_.file, location_of(mark), next_path(), message});
    }

    [[noreturn]] void mismatch(const YAML::Mark& mark, const std::string& tag, const std::string& value,
                               const std::string& fits) const {
        const std::string found = value.empty() ? "an empty value" : quote_text(value);
        fail_at_next(mark, "the tag " + tag + " does not fit " + found + ": " + tag + " is for " + fits);
    }

    [[noreturn]] void unsupported(const YAML::Mark& mark, const std::string& tag) const {
        fail_at_next(mark, "unsupported tag " + quote_text(tag) + " (the tags allowed are YAML's own " + kAllowedTags +
                               ", where they fit the value)");
    }

    void check_collection_tag(const YAML::Mark& mark, const std::string& tag, const char* own, const char* what) const {
        const std::string t = tag == "?" ? "" : short_tag(tag);
        if (t.empty() || t == "!" || t == own) return;
        if (t == "!!str" || t == "!!int" || t == "!!float" || t == "!!bool" || t == "!!null" || t == "!!seq" ||
            t == "!!map") {
            fail_at_next(mark, "the tag " + t + " does not fit " + what + ": " + t + " is for " +
                                   (t == "!!seq" ? "a list" : t == "!!map" ? "a mapping" : "a scalar"));
        }
        unsupported(mark, t);
    }

    // The key path of the node about to be added, as spec_reader.cpp names it: a mapping's value
    // by its key, a list's item by its index, a key by the mapping that holds it.
    std::string next_path() const {
        std::string path;
        for (const std::uint32_t open : open_) {
            const YamlNode& parent = tree_.nodes[open];
            if (parent.kind == YamlNode::Kind::sequence) {
                path += "[" + std::to_string(parent.items.size()) + "]";
                continue;
            }
            if (parent.items.size() % 2 == 0) break;  // inside a key
            const YamlNode& key = tree_.resolve(parent.items.back());
            path += (path.empty() ? "" : ".") + (key.kind == YamlNode::Kind::scalar ? escape_text(key.value, 40, 0) : "?");
        }
        // Deep nesting: the innermost part of the path says the most.
        constexpr std::size_t kLongest = 200;
        if (path.size() > kLongest) {
            std::size_t cut = path.size() - kLongest;
            while (cut < path.size() && (static_cast<unsigned char>(path[cut]) & 0xC0) == 0x80) ++cut;
            path = "..." + path.substr(cut);
        }
        return path;
    }

    std::uint32_t add(YamlNode::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
        if (tree_.nodes.size() >= kMaxExpandedNodes) {
            fail(mark, "the document has more than " + std::to_string(kMaxExpandedNodes) + " nodes");
        }
        const auto index = static_cast<std::uint32_t>(tree_.nodes.size());
        YamlNode node;
        node.kind = kind;
        node.where = location_of(mark);
        tree_.nodes.push_back(std::move(node));
        expanded_.push_back(1);
        marks_.push_back(mark);
        if (anchor != YAML::NullAnchor) anchors_[anchor] = index;
        return index;
    }

    // A node is complete: attach it to its parent and add its expanded size to the parent's.
    void finish(std::uint32_t index) {
        if (open_.empty()) {
            tree_.root = index;
            has_root_ = true;
        } else {
            const std::uint32_t parent = open_.back();
            tree_.nodes[parent].items.push_back(index);
            expanded_[parent] += expanded_[index];
            if (expanded_[parent] > kMaxExpandedNodes) {
                fail(marks_[index], "the document expands to more than " +
                                        std::to_string(kMaxExpandedNodes) +
                                        " nodes through its aliases (an alias bomb?)");
            }
        }
    }

    void close() {
        const std::uint32_t index = open_.back();
        open_.pop_back();
        finish(index);
    }

    YamlTree& tree_;
    std::vector<std::uint64_t> expanded_;    // per node: its size once aliases are expanded
    std::vector<YAML::Mark> marks_;
    std::vector<std::uint32_t> open_;        // collections not yet ended, outermost first
    std::map<YAML::anchor_t, std::uint32_t> anchors_;
    bool has_root_ = false;
};

}  // namespace

YamlTree parse_yaml(const std::string& text, const std::string& file) {
    YamlTree tree;
    tree.file = file;
    if (text.size() > kMaxSpecBytes) {
        throw SpecError(Diagnostic{Severity::error, file, {}, "",
                                   "the spec is larger than " + std::to_string(kMaxSpecBytes >> 20) +
                                       " MiB, the limit for a spec"});
    }
    std::istringstream stream(checked_spec_text(text, file));
    try {
        YAML::Parser parser(stream);
        TreeBuilder builder(tree);
        if (!parser.HandleNextDocument(builder) || !builder.has_root()) {
            throw SpecError(Diagnostic{Severity::error, file, {1, 1}, "",
                                       "the spec is empty: expected a mapping starting with 'scriptmotion: " +
                                           std::to_string(kSpecFormatVersion) + "'"});
        }
        YamlTree rest;
        rest.file = file;
        TreeBuilder second(rest);
        if (parser.HandleNextDocument(second)) {
            const SourceLocation where = rest.nodes.empty() ? SourceLocation{} : rest.nodes.front().where;
            throw SpecError(Diagnostic{Severity::error, file, where, "",
                                       "a spec is one YAML document, found a second one"});
        }
    } catch (const YAML::DeepRecursion& e) {
        throw SpecError(Diagnostic{Severity::error, file, location_of(e.mark), "",
                                   "the document is nested too deeply (more than " +
                                       std::to_string(e.depth()) + " levels)"});
    } catch (const YAML::Exception& e) {
        throw SpecError(Diagnostic{Severity::error, file, location_of(e.mark), "",
                                   "YAML syntax error: " + quote_text(e.msg, 0, 200)});
    }
    return tree;
}

}  // namespace scriptmotion
