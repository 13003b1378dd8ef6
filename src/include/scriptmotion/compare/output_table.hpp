#pragma once
// Outputs of `scriptmotion eval` read back, and compared column by column (scriptmotion(1)
// diff): what `diff` does, for a program that keeps its own golden trajectories.
//
// The format is told from the content: a first non-blank character `{` is JSON (a document
// whose first key is one of "scriptmotion", "name", "t0", "t1", "samples") or else JSON Lines;
// anything else is CSV, or TSV when the header line holds a tab. Column names are those of
// scriptmotion(1) COLUMNS; in JSON the arrays "p", "v", "a", "w", "alpha" (x, y, z) and "q" (w, x, y, z) stand
// for their components. Numbers are read exactly (a JSON null or a CSV "nan" reads as NaN).
// A scene's output has a `body` column (CSV/TSV header cell, JSON key, npy '<Un' field) naming
// each row's body: it is read as text, kept apart from the numeric columns.
// Lines may end with "\r\n"; blank lines are skipped. Memory is proportional to the input.

#include <scriptmotion/output/columns.hpp>

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace scriptmotion {

/// Text that is not an output of eval. what() reads "FILE:LINE:COL: message" for CSV and TSV (COL
/// in bytes, of the cell at fault), "FILE:LINE: message" for JSON Lines, "FILE: sample N: ..." for
/// JSON. Text from the file is quoted by quote_text (text_quote.hpp): escaped and cut short.
class OutputTableError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Two tables that cannot be compared (different columns, row counts or times). what() reads
/// "A and B cannot be compared: why", A and B being the tables' sources.
class NotComparableError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The formats eval writes that can be read back.
enum class TableFormat { csv, tsv, json, jsonl, npy };

/// "csv", "tsv", "json", "jsonl" or "npy".
const char* format_name(TableFormat format);

/// An eval output: named columns and rows of numbers.
struct OutputTable {
    std::string source;              ///< the name given to parse_output_table, used in messages
    TableFormat format = TableFormat::csv;
    std::vector<Column> columns;     ///< in the order of the file (JSON arrays expanded in place)
    std::vector<double> values;      ///< row after row, columns.size() values each
    bool body_column = false;        ///< a scene's output: every row names its body
    std::vector<std::string> body_names;  ///< the body column's distinct names, in order of first appearance
    std::vector<std::uint32_t> row_bodies; ///< per row, an index into body_names (with body_column)

    std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
    double at(std::size_t row, std::size_t column) const { return values[row * columns.size() + column]; }
    /// The body named in `row` (body_column only).
    const std::string& body(std::size_t row) const { return body_names[row_bodies[row]]; }
    /// The index of `column`, if the table has it.
    std::optional<std::size_t> find(Column column) const;
};

/// Reads an eval output from text; source_name (e.g. the file name) starts every message.
/// Throws OutputTableError for anything that is not one.
OutputTable parse_output_table(std::string_view text, const std::string& source_name);

/// Reads the file at path (a file named "-" too: standard input is the other overload). Throws
/// InputError (error.hpp) if it cannot be read, OutputTableError if it is not an eval output.
OutputTable read_output_table(const std::string& path);

/// Reads an eval output from `in` to its end; source_name starts every message. Throws
/// InputError "SOURCE: cannot read" if reading fails, OutputTableError as above.
OutputTable read_output_table(std::istream& in, const std::string& source_name);

/// When two values agree: |a - b| <= abs, or |a - b| <= rel * max(|a|, |b|). Both 0: exactly.
struct Tolerance {
    double abs = 0;
    double rel = 0;
};

/// True when a and b agree within tolerance (two NaNs, or equal infinities, agree).
bool within_tolerance(double a, double b, const Tolerance& tolerance);

/// How one column of two tables differs.
struct ColumnDifference {
    Column column = Column::t;
    double max_abs = 0;            ///< max |a - b| over the rows (infinity where only one is NaN)
    double max_rel = 0;            ///< max |a - b| / max(|a|, |b|)
    std::size_t row = 0;           ///< 0-based row of max_abs (the first such row)
    double a = 0, b = 0;           ///< the two values at `row`
    std::size_t beyond = 0;        ///< how many rows are beyond tolerance
    std::size_t first_beyond = 0;  ///< 0-based row of the first of them (when beyond > 0)
};

/// The comparison of two tables.
struct Comparison {
    std::vector<ColumnDifference> columns;  ///< in the order of the first table
    std::size_t rows = 0;
    std::optional<std::size_t> time_column; ///< the first table's t, when both have one (their times match)
    bool bodies = false;                     ///< both have a body column (their rows' bodies match)

    /// True when every value of every compared column is within tolerance.
    bool agree() const;
};

/// Compares a and b column by column; `only` (empty: all) restricts which columns. Columns are
/// matched by name, so their order may differ. Throws NotComparableError when a and b do not have
/// the same columns (or lack one of `only`; the body column is one of them whatever `only`),
/// the same number of rows, the same body in each row, or, when both have t, the same times
/// within tolerance.
/// Messages name the tables by their `source`. A table with no columns (a JSON document with no
/// samples) and one with no rows are comparable.
Comparison compare_tables(const OutputTable& a, const OutputTable& b, const Tolerance& tolerance,
                          const std::vector<Column>& only = {});

}  // namespace scriptmotion
