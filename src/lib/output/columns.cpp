#include <scriptmotion/output/writers.hpp>

#include <scriptmotion/base/text_quote.hpp>

#include <algorithm>
#include <array>
#include <stdexcept>

namespace scriptmotion {
namespace {

constexpr std::array<const char*, 23> kNames = {
    "t",  "px", "py", "pz", "vx", "vy", "vz", "ax", "ay", "az", "qw", "qx",
    "qy", "qz", "wx", "wy", "wz", "alphax", "alphay", "alphaz", "s", "u", "speed",
};

}  // namespace

const char* column_name(Column column) { return kNames[static_cast<std::size_t>(column)]; }

std::vector<Column> default_columns() {
    std::vector<Column> columns;
    for (int i = 0; i <= static_cast<int>(Column::alphaz); ++i) columns.push_back(static_cast<Column>(i));
    return columns;
}

std::vector<Column> parse_columns(const std::string& list) {
    std::vector<Column> columns;
    std::size_t begin = 0;
    while (true) {
        const std::size_t end = std::min(list.find(',', begin), list.size());
        const std::string name = list.substr(begin, end - begin);
        const auto it = std::find_if(kNames.begin(), kNames.end(), [&](const char* n) { return name == n; });
        if (it == kNames.end()) {
            std::string known;
            for (const char* n : kNames) known += std::string(known.empty() ? "" : ", ") + n;
            throw std::invalid_argument("unknown column " + quote_text(name) + " (columns: " + known + ")");
        }
        const auto column = static_cast<Column>(it - kNames.begin());
        if (std::find(columns.begin(), columns.end(), column) != columns.end()) {
            throw std::invalid_argument("column '" + name + "' is given twice");
        }
        columns.push_back(column);
        if (end == list.size()) break;
        begin = end + 1;
    }
    return columns;
}

}  // namespace scriptmotion
