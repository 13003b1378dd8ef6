#include <scriptmotion/compare/output_table.hpp>

#include "compare/npy_table.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/base/text_quote.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <iterator>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace scriptmotion {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::size_t index_of(Column c) { return static_cast<std::size_t>(c); }


// Splits text into lines (without "\n" or "\r\n"), numbered from 1.
class Lines {
public:
    explicit Lines(std::string_view text) : text_(text) {}
    bool next(std::string_view& line) {
        if (position_ >= text_.size()) return false;
        const std::size_t end = std::min(text_.find('\n', position_), text_.size());
        line = text_.substr(position_, end - position_);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        position_ = end + 1;
        ++number_;
        return true;
    }
    std::size_t number() const { return number_; }

private:
    std::string_view text_;
    std::size_t position_ = 0;
    std::size_t number_ = 0;
};

bool blank(std::string_view line) { return line.find_first_not_of(" \t") == std::string_view::npos; }

// Appends each row's body to a table, each distinct name stored once.
class BodyIndex {
public:
    explicit BodyIndex(OutputTable& table) : table_(table) {}
    void add(std::string_view name) {
        const auto [it, added] = index_.try_emplace(std::string(name), static_cast<std::uint32_t>(table_.body_names.size()));
        if (added) table_.body_names.emplace_back(name);
        table_.row_bodies.push_back(it->second);
    }

private:
    OutputTable& table_;
    std::unordered_map<std::string, std::uint32_t> index_;
};

// ---- CSV and TSV -------------------------------------------------------------------------

void parse_delimited(std::string_view text, OutputTable& table) {
    Lines lines(text);
    std::string_view line;
    while (lines.next(line) && blank(line)) {
    }
    // FILE:LINE:COL, the column (in bytes, from 1) of the cell that starts at `begin`.
    auto fail = [&](std::size_t begin, const std::string& message) -> OutputTableError {
        return OutputTableError(table.source + ":" + std::to_string(lines.number()) + ":" + std::to_string(begin + 1) +
                                ": " + message);
    };
    const char separator = line.find('\t') != std::string_view::npos ? '\t' : ',';
    table.format = separator == '\t' ? TableFormat::tsv : TableFormat::csv;
    std::array<bool, kColumnCount> seen{};
    std::size_t body_field = 0;  // the header cell of a scene's body column, when table.body_column
    for (std::size_t begin = 0, field = 0;; ++field) {
        const std::size_t end = std::min(line.find(separator, begin), line.size());
        const std::string_view name = line.substr(begin, end - begin);
        if (name == kBodyColumn) {
            if (table.body_column) throw fail(begin, "column 'body' is given twice in the header");
            table.body_column = true;
            body_field = field;
            if (end == line.size()) break;
            begin = end + 1;
            continue;
        }
        const auto column = find_column(name);
        if (!column) {
            throw fail(begin, "unknown column " + quote_text(name) + " in the header (columns: " + column_names(", ") + ")");
        }
        if (seen[index_of(*column)]) throw fail(begin, "column '" + std::string(name) + "' is given twice in the header");
        seen[index_of(*column)] = true;
        table.columns.push_back(*column);
        if (end == line.size()) break;
        begin = end + 1;
    }
    if (table.columns.empty()) throw fail(0, "no column in the header but 'body'");
    const std::size_t width = table.columns.size() + (table.body_column ? 1 : 0);
    BodyIndex bodies(table);
    while (lines.next(line)) {
        if (blank(line)) continue;
        std::size_t field = 0;
        for (std::size_t begin = 0;; ++field) {
            const std::size_t end = std::min(line.find(separator, begin), line.size());
            if (field >= width) {
                throw fail(begin, "more values than the " + std::to_string(width) + " columns of the header");
            }
            const std::string_view item = line.substr(begin, end - begin);
            if (table.body_column && field == body_field) {
                if (item.empty()) throw fail(begin, "body: an empty name");
                bodies.add(item);
                if (end == line.size()) break;
                begin = end + 1;
                continue;
            }
            const Column column = table.columns[field - (table.body_column && field > body_field ? 1 : 0)];
            double value = 0;
            const auto result = std::from_chars(item.data(), item.data() + item.size(), value);
            if (item.empty() || result.ec != std::errc() || result.ptr != item.data() + item.size()) {
                throw fail(begin, std::string(column_name(column)) + ": " + quote_text(item) + " is not a number");
            }
            table.values.push_back(value);
            if (end == line.size()) break;
            begin = end + 1;
        }
        if (field + 1 < width) {
            throw fail(line.size(), std::to_string(field + 1) + " values, but the header has " + std::to_string(width) +
                                        " columns");
        }
    }
}

// ---- JSON and JSON Lines ------------------------------------------------------------------

struct KeyMeaning {
    Column first = Column::t;
    std::size_t size = 0;  // 0: a number; otherwise an array of this many numbers
};

std::optional<KeyMeaning> sample_key(std::string_view key) {
    for (const ColumnGroup& group : column_groups())
        if (key == group.key) return KeyMeaning{group.first, group.size};
    if (const auto column = find_column(key)) return KeyMeaning{*column, 0};
    return std::nullopt;
}

// The keys of a sample object, in column order: "t, p, v, a, q, w, alpha, s, u, speed".
std::string sample_keys() {
    std::string keys;
    for (std::size_t i = 0; i < kColumnCount; ++i) {
        const auto column = static_cast<Column>(i);
        const ColumnGroup* group = group_of(column);
        if (group != nullptr && group->first != column) continue;
        keys += std::string(keys.empty() ? "" : ", ") + (group != nullptr ? group->key : column_name(column));
    }
    return keys;
}

constexpr const char* kBodyNotString = "'body' must be a string (the name of the row's body)";

// Builds the table from SAX events, with no DOM: memory stays at 8 bytes per number. In a
// document the samples are the objects of the top-level "samples" array; in JSON Lines each
// line is one sample object.
class SampleHandler final : public nlohmann::json_sax<nlohmann::json> {
public:
    SampleHandler(OutputTable& table, bool document) : table_(table), document_(document), bodies_(table) {
        slot_.fill(-1);
        sample_depth_ = document ? 3 : 1;
    }

    const std::string& error() const { return error_; }
    std::size_t samples() const { return samples_; }
    bool found_samples() const { return found_samples_; }

    // An integer converts to the same double as the decimal text would (both round to nearest).
    bool null() override { return value(kNaN, "null"); }
    bool boolean(bool) override { return value(0, "a boolean"); }
    bool number_integer(number_integer_t v) override { return value(static_cast<double>(v), nullptr); }
    bool number_unsigned(number_unsigned_t v) override { return value(static_cast<double>(v), nullptr); }
    bool number_float(number_float_t v, const string_t&) override { return value(v, nullptr); }
    bool string(string_t& text) override {
        if (body_key_ && !skipping() && depth_ == sample_depth_ && in_sample()) return assign_body(text);
        return value(0, "a string");
    }
    bool binary(binary_t&) override { return value(0, "binary data"); }

    bool start_object(std::size_t) override {
        if (skipping()) return enter();
        if (document_ && depth_ == 0) return enter();  // the document itself
        if (document_ && depth_ == 1) return fail("\"samples\" must be an array");
        if (depth_ + 1 == sample_depth_) {
            ++samples_;
            sample_open_ = true;
            std::fill(filled_.begin(), filled_.end(), false);
            filled_count_ = 0;
            body_filled_ = false;
            return enter();
        }
        return fail("a sample holds only numbers and arrays of numbers");
    }
    bool end_object() override {
        --depth_;
        if (depth_ + 1 == sample_depth_ && sample_open_) return end_sample();
        return true;
    }
    bool start_array(std::size_t) override {
        if (skipping()) return enter();
        if (depth_ == 0) return fail("not a JSON object");
        if (document_ && depth_ == 1) {
            if (found_samples_) return fail("\"samples\" is given twice");
            found_samples_ = true;
            return enter();
        }
        if (depth_ == sample_depth_ && in_sample()) {
            if (body_key_) return fail(kBodyNotString);
            if (key_.size == 0) return fail("'" + key_name_ + "' must be a number");
            component_ = 0;
            return enter();
        }
        if (document_ && depth_ == 2 && in_samples()) return fail("\"samples\" must hold objects");
        return fail("a sample holds only numbers and arrays of numbers");
    }
    bool end_array() override {
        --depth_;
        if (depth_ == sample_depth_ && in_sample() && component_ != key_.size) {
            return fail("'" + key_name_ + "' must be an array of " + std::to_string(key_.size) + " numbers");
        }
        return true;
    }
    bool key(string_t& name) override {
        if (document_ && depth_ == 1) {
            top_key_ = name;
            return true;
        }
        if (skipping() || depth_ != sample_depth_) return true;
        body_key_ = name == kBodyColumn;
        if (body_key_) return true;
        const auto meaning = sample_key(name);
        if (!meaning) return fail("unknown key " + quote_text(name) + " (keys: " + sample_keys() + ", or a column name: " +
                                  column_names(", ") + ")");
        key_ = *meaning;
        key_name_ = name;
        return true;
    }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
        std::string message = e.what();
        const auto bracket = message.find("] ");
        if (message.rfind("[json.exception", 0) == 0 && bracket != std::string::npos) message.erase(0, bracket + 2);
        // nlohmann quotes the token it stopped in whole and raw (a 10 MB string, bytes that are not UTF-8).
        error_ = "invalid JSON: " + quote_text(message, 0, 4 * kQuoteLimit);
        return false;
    }

private:
    bool enter() {
        if (++depth_ > 64) return fail("nested too deeply");
        return true;
    }
    bool fail(std::string message) {
        if (error_.empty()) {
            error_ = document_ && sample_open_ ? "sample " + std::to_string(samples_) + ": " + message : message;
        }
        return false;
    }
    bool in_samples() const { return document_ && top_key_ == "samples"; }
    bool in_sample() const { return sample_open_ && depth_ >= sample_depth_; }
    // Inside a top-level value of the document other than "samples" (skipped, but well-formed).
    bool skipping() const { return document_ && depth_ >= 1 && top_key_ != "samples"; }

    bool value(double v, const char* wrong_type) {
        if (document_ && depth_ == 1) {
            if (top_key_ == "samples") return fail("\"samples\" must be an array");
            if (top_key_ == "scriptmotion" && !(wrong_type == nullptr && v == 1)) {
                return fail("\"scriptmotion\" must be 1 (the only version of the output format)");
            }
            return true;
        }
        if (skipping()) return true;
        if (depth_ == 0) return fail("not a JSON object");
        if (document_ && depth_ == 2) return fail("\"samples\" must hold objects");
        if (body_key_ && depth_ == sample_depth_) return fail(kBodyNotString);
        if (wrong_type != nullptr && !std::isnan(v)) {  // null reads as NaN; anything else is not a number
            return fail("'" + key_name_ + "' must be " + (key_.size == 0 ? "a number" : "an array of numbers") +
                        ", not " + wrong_type);
        }
        if (depth_ == sample_depth_) {
            if (key_.size != 0) {
                return fail("'" + key_name_ + "' must be an array of " + std::to_string(key_.size) + " numbers");
            }
            return assign(key_.first, v);
        }
        if (component_ >= key_.size) {
            return fail("'" + key_name_ + "' must be an array of " + std::to_string(key_.size) + " numbers");
        }
        return assign(static_cast<Column>(index_of(key_.first) + component_++), v);
    }

    bool assign(Column column, double v) {
        int& slot = slot_[index_of(column)];
        if (samples_ == 1 && slot < 0) {
            slot = static_cast<int>(table_.columns.size());
            table_.columns.push_back(column);
            row_.push_back(0);
            filled_.push_back(false);
        }
        if (slot < 0) return fail(std::string("'") + column_name(column) + "' is not in the first sample");
        const auto k = static_cast<std::size_t>(slot);
        if (filled_[k]) return fail(std::string("'") + column_name(column) + "' is given twice");
        filled_[k] = true;
        ++filled_count_;
        row_[k] = v;
        return true;
    }

    // A scene's "body":"NAME": the first sample says whether every sample has one.
    bool assign_body(const std::string& name) {
        if (samples_ == 1 && !table_.body_column) table_.body_column = true;
        if (!table_.body_column) return fail("'body' is not in the first sample");
        if (body_filled_) return fail("'body' is given twice");
        if (name.empty()) return fail("'body' is an empty name");
        body_filled_ = true;
        body_ = name;
        return true;
    }

    bool end_sample() {
        if (table_.columns.empty()) return fail("a sample with no values");
        if (table_.body_column && !body_filled_) return fail("'body' is missing");
        if (filled_count_ != table_.columns.size()) {
            for (std::size_t k = 0; k < filled_.size(); ++k)
                if (!filled_[k]) return fail(std::string("'") + column_name(table_.columns[k]) + "' is missing");
        }
        table_.values.insert(table_.values.end(), row_.begin(), row_.end());
        if (table_.body_column) bodies_.add(body_);
        sample_open_ = false;
        return true;
    }

    OutputTable& table_;
    bool document_;
    int sample_depth_ = 1;
    int depth_ = 0;
    std::string top_key_;
    bool found_samples_ = false;
    std::size_t samples_ = 0;
    bool sample_open_ = false;
    KeyMeaning key_;
    std::string key_name_;
    std::size_t component_ = 0;
    std::array<int, kColumnCount> slot_{};
    std::vector<double> row_;
    std::vector<bool> filled_;
    std::size_t filled_count_ = 0;
    bool body_key_ = false;     // the current key is a scene's "body"
    bool body_filled_ = false;  // this sample's body is given
    std::string body_;
    BodyIndex bodies_;
    std::string error_;
};

// The first key of the object that text starts with (the leading '{' already found).
std::string_view first_key(std::string_view text) {
    const std::size_t open = text.find_first_not_of(" \t\r\n", text.find('{') + 1);
    if (open == std::string_view::npos || text[open] != '"') return {};
    const std::size_t close = text.find('"', open + 1);
    if (close == std::string_view::npos) return {};
    return text.substr(open + 1, close - open - 1);
}

void parse_json_document(std::string_view text, OutputTable& table) {
    table.format = TableFormat::json;
    SampleHandler handler(table, true);
    if (!nlohmann::json::sax_parse(text.begin(), text.end(), &handler)) {
        throw OutputTableError(table.source + ": " + handler.error());
    }
    if (!handler.found_samples()) throw OutputTableError(table.source + ": a JSON document without \"samples\"");
}

void parse_json_lines(std::string_view text, OutputTable& table) {
    table.format = TableFormat::jsonl;
    SampleHandler handler(table, false);
    Lines lines(text);
    std::string_view line;
    while (lines.next(line)) {
        if (blank(line)) continue;
        if (!nlohmann::json::sax_parse(line.begin(), line.end(), &handler)) {
            throw OutputTableError(table.source + ":" + std::to_string(lines.number()) + ": " + handler.error());
        }
    }
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

std::string join(const std::vector<Column>& columns) {
    std::string text;
    for (const Column c : columns) text += std::string(text.empty() ? "" : ", ") + column_name(c);
    return text;
}

std::vector<Column> missing_from(const OutputTable& table, const std::vector<Column>& columns) {
    std::vector<Column> missing;
    for (const Column c : columns)
        if (!table.find(c)) missing.push_back(c);
    return missing;
}

}  // namespace

const char* format_name(TableFormat format) {
    switch (format) {
        case TableFormat::csv: return "csv";
        case TableFormat::tsv: return "tsv";
        case TableFormat::json: return "json";
        case TableFormat::jsonl: return "jsonl";
        case TableFormat::npy: return "npy";
    }
    return "csv";
}

std::optional<std::size_t> OutputTable::find(Column column) const {
    const auto it = std::find(columns.begin(), columns.end(), column);
    if (it == columns.end()) return std::nullopt;
    return static_cast<std::size_t>(it - columns.begin());
}

OutputTable parse_output_table(std::string_view text, const std::string& source_name) {
    OutputTable table;
    table.source = source_name;
    if (is_npy(text)) {
        try {
            NpyColumns npy = read_npy(text);
            table.format = TableFormat::npy;
            table.columns = std::move(npy.columns);
            table.values = std::move(npy.values);
            table.body_column = npy.body_column;
            BodyIndex bodies(table);
            for (const std::string& name : npy.bodies) bodies.add(name);
        } catch (const NpyFormatError& e) {
            throw OutputTableError(source_name + ": npy: " + e.what());
        }
        return table;
    }
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // a byte order mark
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos) throw OutputTableError(source_name + ": empty (not an output of eval)");
    if (text[first] == '{') {
        const std::string_view key = first_key(text.substr(first));
        const bool document = key.empty() || key == "scriptmotion" || key == "name" || key == "t0" || key == "t1" ||
                              key == "samples";
        if (document) {
            parse_json_document(text, table);
        } else {
            parse_json_lines(text, table);
        }
    } else {
        parse_delimited(text, table);
    }
    return table;
}

OutputTable read_output_table(std::istream& in, const std::string& source_name) {
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (in.bad()) throw InputError(source_name + ": cannot read");
    return parse_output_table(text, source_name);
}

OutputTable read_output_table(const std::string& path) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error)) throw InputError(path + ": cannot read: is a directory");
    std::ifstream file(path, std::ios::binary);
    if (!file) throw InputError(path + ": cannot read: " + std::strerror(errno));
    std::ostringstream contents;
    contents << file.rdbuf();
    if (file.bad() || contents.bad()) throw InputError(path + ": cannot read");
    return parse_output_table(std::move(contents).str(), path);
}

bool within_tolerance(double a, double b, const Tolerance& tolerance) {
    if (same(a, b)) return true;
    const double d = std::abs(a - b);
    if (!std::isfinite(d)) return false;  // a NaN or an infinity against anything else
    return d <= tolerance.abs || d <= tolerance.rel * std::max(std::abs(a), std::abs(b));
}

bool Comparison::agree() const {
    return std::all_of(columns.begin(), columns.end(), [](const ColumnDifference& c) { return c.beyond == 0; });
}

Comparison compare_tables(const OutputTable& a, const OutputTable& b, const Tolerance& tolerance,
                          const std::vector<Column>& only) {
    Comparison result;
    if ((a.columns.empty() && b.rows() == 0) || (b.columns.empty() && a.rows() == 0)) return result;
    const std::string& na = a.source;
    const std::string& nb = b.source;
    const auto not_comparable = [&](const std::string& why) {
        return NotComparableError(na + " and " + nb + " cannot be compared: " + why);
    };
    std::vector<Column> chosen = only.empty() ? a.columns : only;
    if (only.empty()) {
        const auto not_in_b = missing_from(b, a.columns);
        const auto not_in_a = missing_from(a, b.columns);
        if (!not_in_a.empty() || !not_in_b.empty()) {
            std::string message = "different columns:";
            if (!not_in_b.empty()) message += " " + join(not_in_b) + " only in " + na;
            if (!not_in_a.empty()) message += std::string(not_in_b.empty() ? " " : "; ") + join(not_in_a) + " only in " + nb;
            throw not_comparable(message);
        }
    } else {
        for (const OutputTable* table : {&a, &b}) {
            const auto missing = missing_from(*table, only);
            if (!missing.empty()) {
                throw not_comparable("different columns: " + table->source + " has no " + join(missing));
            }
        }
    }
    if (a.body_column != b.body_column) {
        throw not_comparable("different columns: body only in " + (a.body_column ? na : nb) +
                             " (a scene's output and one body's)");
    }
    if (a.rows() != b.rows()) {
        throw not_comparable("different row counts: " + na + " has " + std::to_string(a.rows()) + " rows, " + nb +
                                 " has " + std::to_string(b.rows()));
    }
    result.rows = a.rows();
    if (a.body_column) {
        result.bodies = true;
        for (std::size_t row = 0; row < result.rows; ++row) {
            if (a.body(row) != b.body(row)) {
                throw not_comparable("different bodies: row " + std::to_string(row + 1) + " is body " +
                                     quote_text(a.body(row)) + " in " + na + ", " + quote_text(b.body(row)) + " in " + nb);
            }
        }
    }
    const auto ta = a.find(Column::t), tb = b.find(Column::t);
    if (ta && tb) {
        result.time_column = ta;
        for (std::size_t row = 0; row < result.rows; ++row) {
            const double x = a.at(row, *ta), y = b.at(row, *tb);
            if (!within_tolerance(x, y, tolerance)) {
                throw not_comparable("different times: row " + std::to_string(row + 1) + " has t = " +
                                         number_text(x) + " in " + na + ", t = " + number_text(y) + " in " + nb);
            }
        }
    }
    for (const Column column : chosen) {
        ColumnDifference d;
        d.column = column;
        const std::size_t ia = *a.find(column), ib = *b.find(column);
        for (std::size_t row = 0; row < result.rows; ++row) {
            const double x = a.at(row, ia), y = b.at(row, ib);
            double diff = same(x, y) ? 0 : std::abs(x - y);
            if (std::isnan(diff)) diff = std::numeric_limits<double>::infinity();
            const double scale = std::max(std::abs(x), std::abs(y));
            const double rel = diff == 0 ? 0 : (std::isfinite(diff) && scale > 0 ? diff / scale : diff);
            if (row == 0 || diff > d.max_abs) {
                d.max_abs = diff;
                d.row = row;
                d.a = x;
                d.b = y;
            }
            d.max_rel = std::max(d.max_rel, rel);
            if (!within_tolerance(x, y, tolerance)) {
                if (d.beyond == 0) d.first_beyond = row;
                ++d.beyond;
            }
        }
        result.columns.push_back(d);
    }
    return result;
}

}  // namespace scriptmotion
