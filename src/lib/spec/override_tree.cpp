#include "spec/override_tree.hpp"

#include <scriptmotion/base/text_quote.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace scriptmotion {
namespace {

using Kind = YamlNode::Kind;

// One step of a key path: a mapping's key or a list's index.
using Step = std::variant<std::string, std::size_t>;

std::string describe(const YamlNode& node) {
    switch (node.kind) {
        case Kind::null: return "nothing (null)";
        case Kind::scalar: return "a value (" + quote_text(node.value) + ")";
        case Kind::sequence: return "a list";
        case Kind::mapping: return "a mapping";
        case Kind::alias: return "an alias";
    }
    return "a node";
}

class OverrideApplier {
public:
    OverrideApplier(YamlTree& tree, const SpecOverride& o) : tree_(tree), o_(o) {}

    void apply() {
        const std::vector<Step> steps = parse_path();
        const std::uint32_t value = graft(parse_value());
        // Copy each node on the way (an alias is followed, then copied), and link the copies.
        Slot slot;
        std::string done;
        bool added = false;  // the node at `done` is a key this override added
        for (std::size_t i = 0; i < steps.size(); ++i) {
            if (added && std::holds_alternative<std::size_t>(steps[i])) {
                fail(done + " is not in the spec, so it has no item " + std::to_string(std::get<std::size_t>(steps[i])) +
                     ": set the whole list (" + done + "=[...])");
            }
            const std::uint32_t copy = copy_of(get(slot));
            set(slot, copy);
            if (const auto* name = std::get_if<std::string>(&steps[i])) {
                // A body's name may hold '.': the longest run of steps that is a key of this mapping.
                std::string key = *name;
                std::size_t last = i;
                if (tree_.nodes[copy].kind == Kind::null) tree_.nodes[copy].kind = Kind::mapping;
                if (tree_.nodes[copy].kind != Kind::mapping) not_a(done, copy, "a mapping");
                std::string joined = key;
                for (std::size_t j = i + 1; j < steps.size() && std::holds_alternative<std::string>(steps[j]); ++j) {
                    joined += "." + std::get<std::string>(steps[j]);
                    if (find_key(copy, joined)) key = joined, last = j;
                }
                i = last;
                done += (done.empty() ? "" : ".") + key;
                std::optional<std::size_t> item = find_key(copy, key);
                added = !item;
                if (!item) item = add_key(copy, key);
                slot = {copy, *item};
            } else {
                const std::size_t index = std::get<std::size_t>(steps[i]);
                if (tree_.nodes[copy].kind != Kind::sequence) not_a(done, copy, "a list");
                const std::size_t size = tree_.nodes[copy].items.size();
                if (index >= size) {
                    fail(done + " has " + std::to_string(size) + (size == 1 ? " item" : " items") +
                         (size == 0 ? "" : " (indices 0 to " + std::to_string(size - 1) + ")") + ", no item " +
                         std::to_string(index));
                }
                done += "[" + std::to_string(index) + "]";
                slot = {copy, index};
            }
        }
        set(slot, value);
    }

private:
    // Where a node is linked from: an item of a node, or (no node) the root. Indices, not
    // pointers, because copying a node grows the vector that holds them.
    struct Slot {
        std::optional<std::uint32_t> node;
        std::size_t item = 0;
    };
    std::uint32_t get(const Slot& s) const { return s.node ? tree_.nodes[*s.node].items[s.item] : tree_.root; }
    void set(const Slot& s, std::uint32_t index) { (s.node ? tree_.nodes[*s.node].items[s.item] : tree_.root) = index; }

    [[noreturn]] void fail(const std::string& message) const {
        throw SpecError(Diagnostic{Severity::error, tree_.file, {}, o_.origin, message});
    }

    [[noreturn]] void not_a(const std::string& path, std::uint32_t node, const char* expected) const {
        fail((path.empty() ? std::string("the document") : path) + " is " + describe(tree_.nodes[node]) +
             ", not " + expected + ": the key path goes through it");
    }

    // "a.b[2].c" -> a, b, 2, c.
    std::vector<Step> parse_path() const {
        const std::string& p = o_.key_path;
        std::vector<Step> steps;
        const auto bad = [&] {
            fail("the key path " + quote_text(p) + " is not one: write names joined by '.' and list items as [N] "
                 "(timing.ease_in_out.duration, path.through[2])");
        };
        std::size_t i = 0;
        while (i < p.size()) {
            if (p[i] == '[') {
                const auto close = p.find(']', i);
                if (close == std::string::npos || close == i + 1 || close - i > 10) bad();
                std::size_t index = 0;
                for (std::size_t k = i + 1; k < close; ++k) {
                    if (p[k] < '0' || p[k] > '9') bad();
                    index = index * 10 + static_cast<std::size_t>(p[k] - '0');
                }
                steps.emplace_back(index);
                i = close + 1;
                if (i < p.size() && p[i] != '.' && p[i] != '[') bad();
                if (i < p.size() && p[i] == '.') ++i;
                if (i == p.size() && p.back() == '.') bad();
                continue;
            }
            const auto end = p.find_first_of(".[]", i);
            const std::size_t stop = end == std::string::npos ? p.size() : end;
            if (stop == i || (stop < p.size() && p[stop] == ']')) bad();
            steps.emplace_back(p.substr(i, stop - i));
            i = stop;
            if (i < p.size() && p[i] == '.') {
                ++i;
                if (i == p.size()) bad();
            }
        }
        if (steps.empty()) bad();
        return steps;
    }

    YamlTree parse_value() const {
        YamlTree value;
        value.file = tree_.file;
        if (o_.value.find_first_not_of(" \t") == std::string::npos) {
            value.nodes.push_back(YamlNode{});  // nothing: a null, as "key:" in a file
            return value;
        }
        try {
            return parse_yaml(o_.value, tree_.file);
        } catch (const SpecError& e) {
            fail("the value is not valid YAML: " + e.diagnostic().message);
        }
    }

    // The value's nodes appended to the tree (without a position in the file); its root's index.
    std::uint32_t graft(const YamlTree& value) {
        const auto offset = static_cast<std::uint32_t>(tree_.nodes.size());
        if (tree_.nodes.size() + value.nodes.size() > kMaxExpandedNodes) fail("the spec would have too many nodes");
        for (YamlNode node : value.nodes) {
            node.where = {};
            for (std::uint32_t& item : node.items) item += offset;
            if (node.kind == Kind::alias) node.target += offset;
            tree_.nodes.push_back(std::move(node));
        }
        return offset + value.root;
    }

    std::uint32_t copy_of(std::uint32_t index) {
        YamlNode copy = tree_.resolve(index);
        tree_.nodes.push_back(std::move(copy));
        return static_cast<std::uint32_t>(tree_.nodes.size() - 1);
    }

    // The item of mapping's value for key, if it has the key.
    std::optional<std::size_t> find_key(std::uint32_t mapping, const std::string& key) const {
        const YamlNode& m = tree_.nodes[mapping];
        for (std::size_t i = 0; i + 1 < m.items.size(); i += 2) {
            const YamlNode& k = tree_.resolve(m.items[i]);
            if (k.kind == Kind::scalar && k.value == key) return i + 1;
        }
        return std::nullopt;
    }

    std::size_t add_key(std::uint32_t mapping, const std::string& key) {
        YamlNode name;
        name.kind = Kind::scalar;
        name.value = key;
        tree_.nodes.push_back(std::move(name));
        tree_.nodes.push_back(YamlNode{});
        const auto last = static_cast<std::uint32_t>(tree_.nodes.size() - 1);
        std::vector<std::uint32_t>& items = tree_.nodes[mapping].items;
        items.push_back(last - 1);
        items.push_back(last);
        return items.size() - 1;
    }

    YamlTree& tree_;
    const SpecOverride& o_;
};

}  // namespace

void apply_overrides(YamlTree& tree, const SpecOverrides& overrides) {
    for (const SpecOverride& o : overrides) OverrideApplier(tree, o).apply();
}

}  // namespace scriptmotion
