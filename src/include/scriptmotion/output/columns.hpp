#pragma once
// The column schema (scriptmotion(1) COLUMNS): the columns eval writes, their names, and the vector
// groups that JSON writes as one array ("p" for px, py, pz). Every writer and the reader of
// eval's outputs (compare/output_table.hpp) take names and groups from here.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace scriptmotion {

/// One output column, in the order of scriptmotion(1) COLUMNS.
enum class Column {
    t, px, py, pz, vx, vy, vz, ax, ay, az, qw, qx, qy, qz, wx, wy, wz, alphax, alphay, alphaz,
    s, u, speed,
};

/// How many columns there are.
inline constexpr std::size_t kColumnCount = static_cast<std::size_t>(Column::speed) + 1;

/// The name of the column of a scene's output that names each row's body (scriptmotion(1)
/// SCENES). It is not a Column: it holds text, and is written whenever a scene's bodies are.
inline constexpr std::string_view kBodyColumn = "body";

/// Components written as one JSON array under `key`: the columns first, first + 1, ...,
/// first + size - 1 (x, y, z; or w, x, y, z for "q").
struct ColumnGroup {
    const char* key;
    Column first;
    std::size_t size;

    /// Component k, 0 <= k < size.
    Column component(std::size_t k) const { return static_cast<Column>(static_cast<std::size_t>(first) + k); }
};

/// "p", "v", "a", "q", "w", "alpha", in column order.
std::span<const ColumnGroup> column_groups();
/// The group `column` is a component of, if any.
const ColumnGroup* group_of(Column column);

/// True for the columns that are lengths or their time derivatives, in the spec's length unit:
/// p, v, a, s and speed (not t, q, omega, alpha or u).
bool is_length(Column column);

/// The column's name in headers, e.g. "alphax".
const char* column_name(Column column);
/// The column named `name`, if there is one.
std::optional<Column> find_column(std::string_view name);
/// Every column name in order, joined by `separator`: "t, px, ..., speed" for ", ".
std::string column_names(std::string_view separator);
/// t through alphaz, eval's default.
std::vector<Column> default_columns();
/// "t,p,speed" -> columns, a group name ("p", "q", ...) standing for its components in order.
/// Throws ArgumentError (base/error.hpp) "columns: unknown column ..." (with a "did you mean"
/// when a name is close), "columns: column 'px' is given twice", or for "body", that it is not
/// chosen.
std::vector<Column> parse_columns(const std::string& list);

}  // namespace scriptmotion
