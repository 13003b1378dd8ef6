// YAML text -> YamlTree, the only file that includes yaml-cpp. The tree is built from the
// parser's events rather than from YAML::Node, because the events keep what the spec rules
// need and YAML::Node loses: whether a scalar was quoted, every key of a mapping (duplicates
// too), and aliases as references whose expanded size can be counted before anything walks it.

#include "yaml_tree.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <map>
#include <sstream>

namespace scriptmotion {
namespace {

constexpr const char* kYamlTag = "tag:yaml.org,2002:";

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
        const std::uint32_t index = add(YamlNode::Kind::scalar, mark, anchor);
        YamlNode& node = tree_.nodes[index];
        node.value = value;
        // yaml-cpp tags plain scalars "?" and quoted ones "!" (YAML's non-specific tags).
        if (tag == "!" || tag == std::string(kYamlTag) + "str") {
            node.quoted = true;
        } else if (!(tag.empty() || tag == "?" || tag == std::string(kYamlTag) + "int" ||
                     tag == std::string(kYamlTag) + "float")) {
            fail(mark, "unsupported tag '" + tag + "'");
        }
        finish(index);
    }

    void OnSequenceStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                         YAML::EmitterStyle::value) override {
        check_collection_tag(mark, tag, "seq");
        open_.push_back(add(YamlNode::Kind::sequence, mark, anchor));
    }
    void OnSequenceEnd() override { close(); }

    void OnMapStart(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                    YAML::EmitterStyle::value) override {
        check_collection_tag(mark, tag, "map");
        open_.push_back(add(YamlNode::Kind::mapping, mark, anchor));
    }
    void OnMapEnd() override { close(); }

    bool has_root() const { return has_root_; }

private:
    [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
        throw SpecError(Diagnostic{Severity::error, tree_.file, location_of(mark), "", message});
    }

    void check_collection_tag(const YAML::Mark& mark, const std::string& tag, const char* kind) const {
        if (!(tag.empty() || tag == "?" || tag == "!" || tag == std::string(kYamlTag) + kind)) {
            fail(mark, "unsupported tag '" + tag + "'");
        }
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
    if (text.find('\0') != std::string::npos) {
        throw SpecError(Diagnostic{Severity::error, file, {}, "", "the spec is not text (it contains NUL bytes)"});
    }
    std::istringstream stream(text);
    try {
        YAML::Parser parser(stream);
        TreeBuilder builder(tree);
        if (!parser.HandleNextDocument(builder) || !builder.has_root()) {
            throw SpecError(Diagnostic{Severity::error, file, {1, 1}, "",
                                       "the spec is empty: expected a mapping starting with 'scriptmotion: 1'"});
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
                                   "YAML syntax error: " + e.msg});
    }
    return tree;
}

}  // namespace scriptmotion
