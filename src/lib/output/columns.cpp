#include <scriptmotion/output/columns.hpp>

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/text_quote.hpp>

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
        const auto column = find_column(name);
        if (!column && name == kBodyColumn) {
            throw ArgumentError({parameter("columns"), ": 'body' is not chosen: a scene's output has it first whenever it "
                                                       "holds several bodies; list the numeric columns only"});
        }
        if (!column) {
            throw ArgumentError({parameter("columns"), ": unknown column " + quote_text(name) + " (columns: " +
                                                           column_names(", ") + ")"});
        }
        if (std::find(columns.begin(), columns.end(), *column) != columns.end()) {
            throw ArgumentError({parameter("columns"), ": column '" + name + "' is given twice"});
        }
        columns.push_back(*column);
        if (end == list.size()) break;
        begin = end + 1;
    }
    return columns;
}

}  // namespace scriptmotion
