#include <scriptmotion/output/columns.hpp>

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/text_quote.hpp>

#include "spec/edit_distance.hpp"

#include <algorithm>
#include <array>

namespace scriptmotion {
namespace {

constexpr std::array<const char*, kColumnCount> kNames = {
    "t",  "px", "py", "pz", "vx", "vy", "vz", "ax", "ay", "az", "qw", "qx",
    "qy", "qz", "wx", "wy", "wz", "alphax", "alphay", "alphaz", "s", "u", "speed",
};

constexpr std::array<ColumnGroup, 6> kGroups = {{
    {"p", Column::px, 3},
    {"v", Column::vx, 3},
    {"a", Column::ax, 3},
    {"q", Column::qw, 4},
    {"w", Column::wx, 3},
    {"alpha", Column::alphax, 3},
}};

std::size_t index_of(Column column) { return static_cast<std::size_t>(column); }

// "p, v, a, q, w, alpha".
std::string group_names() {
    std::string names;
    for (const ColumnGroup& group : kGroups) names.append(names.empty() ? "" : ", ").append(group.key);
    return names;
}

}  // namespace

std::span<const ColumnGroup> column_groups() { return kGroups; }

const ColumnGroup* group_of(Column column) {
    for (const ColumnGroup& group : kGroups)
        if (index_of(column) >= index_of(group.first) && index_of(column) < index_of(group.first) + group.size)
            return &group;
    return nullptr;
}

bool is_length(Column column) {
    const std::size_t i = index_of(column);
    return (i >= index_of(Column::px) && i <= index_of(Column::az)) || column == Column::s || column == Column::speed;
}

const char* column_name(Column column) { return kNames[index_of(column)]; }

std::optional<Column> find_column(std::string_view name) {
    const auto it = std::find(kNames.begin(), kNames.end(), name);
    if (it == kNames.end()) return std::nullopt;
    return static_cast<Column>(it - kNames.begin());
}

std::string column_names(std::string_view separator) {
    std::string names;
    for (const char* name : kNames) names.append(names.empty() ? "" : separator).append(name);
    return names;
}

std::vector<Column> default_columns() {
    std::vector<Column> columns;
    for (std::size_t i = 0; i <= index_of(Column::alphaz); ++i) columns.push_back(static_cast<Column>(i));
    return columns;
}

std::vector<Column> parse_columns(const std::string& list) {
    std::vector<Column> columns;
    std::size_t begin = 0;
    while (true) {
        const std::size_t end = std::min(list.find(',', begin), list.size());
        const std::string name = list.substr(begin, end - begin);
        std::vector<Column> named;
        if (const auto column = find_column(name)) named.push_back(*column);
        for (const ColumnGroup& group : kGroups)
            if (name == group.key)
                for (std::size_t k = 0; k < group.size; ++k) named.push_back(group.component(k));
        if (named.empty() && name == kBodyColumn) {
            throw ArgumentError({parameter("columns"), ": 'body' is not chosen: a scene's output has it first whenever it "
                                                       "holds several bodies; list the numeric columns only"});
        }
        if (named.empty()) {
            std::vector<std::string> candidates;  // groups first: a short typo is more likely one of them
            for (const ColumnGroup& group : kGroups) candidates.emplace_back(group.key);
            candidates.insert(candidates.end(), kNames.begin(), kNames.end());
            const auto suggestion = name.empty() ? std::nullopt : closest_name(name, candidates);
            throw ArgumentError({parameter("columns"), ": unknown column " + quote_text(name) + " (columns: " +
                                                           column_names(", ") + "; groups: " + group_names() + ")" +
                                                           (suggestion ? ", did you mean '" + *suggestion + "'?" : "")});
        }
        for (const Column column : named) {
            if (std::find(columns.begin(), columns.end(), column) != columns.end()) {
                throw ArgumentError({parameter("columns"), ": column '" + std::string(column_name(column)) + "' is given twice"});
            }
            columns.push_back(column);
        }
        if (end == list.size()) break;
        begin = end + 1;
    }
    return columns;
}

}  // namespace scriptmotion
