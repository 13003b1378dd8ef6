#include <scriptmotion/output/writers.hpp>

#include <scriptmotion/base/text_quote.hpp>

#include "output/row_formatter.hpp"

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

const std::vector<double>& RowFormatter::values(const State& state) {
    Vec3 w = state.angular_velocity, alpha = state.angular_acceleration;
    if (body_frame_) {  // omega_b = q* omega q
        const Quat inverse = conjugate(state.orientation);
        w = rotate(inverse, w);
        alpha = rotate(inverse, alpha);
    }
    for (std::size_t i = 0; i < columns_.size(); ++i) {
        double v = 0;
        switch (columns_[i]) {
            case Column::t: v = state.time; break;
            case Column::px: v = state.position.x; break;
            case Column::py: v = state.position.y; break;
            case Column::pz: v = state.position.z; break;
            case Column::vx: v = state.velocity.x; break;
            case Column::vy: v = state.velocity.y; break;
            case Column::vz: v = state.velocity.z; break;
            case Column::ax: v = state.acceleration.x; break;
            case Column::ay: v = state.acceleration.y; break;
            case Column::az: v = state.acceleration.z; break;
            case Column::qw: v = state.orientation.w; break;
            case Column::qx: v = state.orientation.x; break;
            case Column::qy: v = state.orientation.y; break;
            case Column::qz: v = state.orientation.z; break;
            case Column::wx: v = w.x; break;
            case Column::wy: v = w.y; break;
            case Column::wz: v = w.z; break;
            case Column::alphax: v = alpha.x; break;
            case Column::alphay: v = alpha.y; break;
            case Column::alphaz: v = alpha.z; break;
            case Column::s: v = state.distance; break;
            case Column::u: v = state.path_parameter; break;
            case Column::speed: v = state.speed(); break;
        }
        values_[i] = v;
    }
    return values_;
}

}  // namespace scriptmotion
