#include "diff_command.hpp"

#include "exit_codes.hpp"
#include "option_checks.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/compare/output_table.hpp>

#include <array>
#include <iostream>
#include <vector>

namespace scriptmotion::cli {
namespace {

// "-" is standard input.
OutputTable read_table(const std::string& path) {
    return path == "-" ? read_output_table(std::cin, "<stdin>") : read_output_table(path);
}

// Writes rows of cells with each column padded to its widest cell.
void print_aligned(std::ostream& out, const std::vector<std::vector<std::string>>& rows) {
    std::vector<std::size_t> width;
    for (const auto& row : rows) {
        width.resize(std::max(width.size(), row.size()));
        for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
    }
    for (const auto& row : rows) {
        std::string line;
        for (std::size_t i = 0; i < row.size(); ++i) {
            line += row[i];
            if (i + 1 < row.size()) line += std::string(width[i] - row[i].size() + 2, ' ');
        }
        out << line << '\n';
    }
}

}  // namespace

void setup_diff(CLI::App& app, DiffOptions& o) {
    app.add_option("A", o.a, "first output of eval (csv, tsv, json, jsonl or npy; - for standard input)")->required();
    app.add_option("B", o.b, "second output of eval")->required();
    add_number_option(app, "--abs", o.abs, kNotNegative, "absolute tolerance (default 0)");
    add_number_option(app, "--rel", o.rel, kNotNegative, "relative tolerance, of the larger magnitude (default 0)");
    app.add_option("--columns", o.columns, "comma-separated columns to compare (default all)");
}

int run_diff(const DiffOptions& o) {
    if (o.a == "-" && o.b == "-") throw UsageError("A and B cannot both be standard input");
    const std::vector<Column> only = o.columns.empty() ? std::vector<Column>{} : parse_columns(o.columns);
    const OutputTable a = read_table(o.a);
    const OutputTable b = read_table(o.b);
    const Tolerance tolerance{o.abs, o.rel};
    const Comparison comparison = compare_tables(a, b, tolerance, only);

    std::ostream& out = std::cout;
    out << "A: " << a.source << " (" << format_name(a.format) << ")\n"
        << "B: " << b.source << " (" << format_name(b.format) << ")\n"
        << "tolerance: abs " << number_text(o.abs) << ", rel " << number_text(o.rel) << "\n";
    const auto time_at = [&](std::size_t row) {
        return comparison.time_column ? number_text(a.at(row, *comparison.time_column)) : std::string("-");
    };
    // A scene's outputs: the row's body after its number (the rows' bodies match).
    const bool bodies = comparison.bodies;
    std::vector<std::vector<std::string>> table = {
        {"column", "max_abs_diff", "row", "t", "A", "B", "max_rel_diff", "beyond"}};
    if (bodies) table.front().insert(table.front().begin() + 3, "body");
    std::size_t beyond = 0, failing = 0;
    const ColumnDifference* first = nullptr;
    for (const ColumnDifference& d : comparison.columns) {
        const bool located = comparison.rows > 0 && d.max_abs > 0;
        table.push_back({column_name(d.column), number_text(d.max_abs),
                         located ? std::to_string(d.row + 1) : "-", located ? time_at(d.row) : "-",
                         located ? number_text(d.a) : "-", located ? number_text(d.b) : "-",
                         number_text(d.max_rel), std::to_string(d.beyond)});
        if (bodies) table.back().insert(table.back().begin() + 3, located ? escape_text(a.body(d.row)) : "-");
        if (d.beyond > 0) {
            beyond += d.beyond;
            ++failing;
            if (first == nullptr || d.first_beyond < first->first_beyond) first = &d;
        }
    }
    print_aligned(out, table);
    const std::size_t values = comparison.rows * comparison.columns.size();
    if (first == nullptr) {
        out << "agree: " << comparison.rows << " rows, " << comparison.columns.size()
            << (comparison.columns.size() == 1 ? " column" : " columns") << ", all "
            << values << " values within tolerance\n";
        return kExitOk;
    }
    out << "differ: " << beyond << " of " << values << " values beyond tolerance, in " << failing
        << (failing == 1 ? " column" : " columns") << "; the first at row " << first->first_beyond + 1;
    if (comparison.time_column) out << ", t = " << time_at(first->first_beyond);
    if (bodies) out << ", body " << quote_text(a.body(first->first_beyond));
    out << " (" << column_name(first->column) << ")\n";
    return kExitDiffer;
}

}  // namespace scriptmotion::cli
