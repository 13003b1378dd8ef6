#include "compare/npy_table.hpp"

#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/output/columns.hpp>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>

namespace scriptmotion {
namespace {

constexpr std::string_view kMagic = "\x93NUMPY";

// The header dict as numpy.lib.format writes it: {'descr': [('t', '<f8'), ...],
// 'fortran_order': False, 'shape': (N,), }. Read with a small cursor, not a Python parser.
class HeaderReader {
public:
    explicit HeaderReader(std::string_view text) : text_(text) {}
    [[noreturn]] static void refuse(const std::string& what) {
        throw NpyFormatError(what + " (eval writes one '<f8' field per column, after a scene's '<Un' body)");
    }
    void skip_space() {
        while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\n')) ++at_;
    }
    bool take(std::string_view token) {
        skip_space();
        if (text_.substr(at_, token.size()) != token) return false;
        at_ += token.size();
        return true;
    }
    void expect(std::string_view token) {
        if (!take(token)) refuse("expected " + quote_text(std::string(token)) + " in the header");
    }
    std::string_view quoted() {
        skip_space();
        const char quote = at_ < text_.size() ? text_[at_] : '\0';
        if (quote != '\'' && quote != '"') refuse("expected a quoted name in the header");
        const std::size_t end = text_.find(quote, at_ + 1);
        if (end == std::string_view::npos) refuse("unterminated name in the header");
        const std::string_view name = text_.substr(at_ + 1, end - at_ - 1);
        at_ = end + 1;
        return name;
    }
    std::size_t integer() {
        skip_space();
        std::size_t value = 0;
        const auto [end, error] = std::from_chars(text_.data() + at_, text_.data() + text_.size(), value);
        if (error != std::errc()) refuse("expected the row count in 'shape'");
        at_ = static_cast<std::size_t>(end - text_.data());
        return value;
    }

private:
    std::string_view text_;
    std::size_t at_ = 0;
};

std::uint32_t little_endian(std::string_view bytes) {
    std::uint32_t value = 0;
    for (std::size_t i = bytes.size(); i-- > 0;) value = value << 8 | static_cast<unsigned char>(bytes[i]);
    return value;
}

}  // namespace

bool is_npy(std::string_view bytes) { return bytes.substr(0, kMagic.size()) == kMagic; }

NpyColumns read_npy(std::string_view text) {
    NpyColumns table;
    const auto refuse = [](const std::string& what) { HeaderReader::refuse(what); };
    if (text.size() < kMagic.size() + 4) refuse("truncated header");
    const int major = static_cast<unsigned char>(text[kMagic.size()]);
    if (major < 1 || major > 3) refuse("format version " + std::to_string(major) + " (1 to 3 are read)");
    const std::size_t length_bytes = major == 1 ? 2 : 4;
    const std::size_t preamble = kMagic.size() + 2 + length_bytes;
    if (text.size() < preamble) refuse("truncated header");
    const std::size_t header_length = little_endian(text.substr(kMagic.size() + 2, length_bytes));
    if (text.size() < preamble + header_length) refuse("truncated header");

    HeaderReader header(text.substr(preamble, header_length));
    std::size_t rows = 0;
    bool have_descr = false, have_shape = false;
    std::size_t body_chars = 0, body_offset = 0;  // a scene's body field: its width, its place in a row
    header.expect("{");
    while (!header.take("}")) {
        const std::string_view key = header.quoted();
        header.expect(":");
        if (key == "descr") {
            header.expect("[");
            while (!header.take("]")) {
                header.expect("(");
                const std::string name(header.quoted());
                header.expect(",");
                const std::string_view type = header.quoted();
                if (name == kBodyColumn) {
                    if (table.body_column) header.refuse("field 'body' twice");
                    std::size_t width = 0;
                    const auto [end, error] = std::from_chars(type.data() + std::min<std::size_t>(2, type.size()),
                                                              type.data() + type.size(), width);
                    if (type.substr(0, 2) != "<U" || error != std::errc() || end != type.data() + type.size() ||
                        width == 0 || width > 1024) {
                        header.refuse("field 'body' is not '<Un' (n from 1 to 1024)");
                    }
                    table.body_column = true;
                    body_chars = width;
                    body_offset = table.columns.size() * sizeof(double);
                    header.expect(")");
                    header.take(",");
                    continue;
                }
                if (type != "<f8") header.refuse("field " + quote_text(name) + " is not '<f8'");
                header.expect(")");
                const auto column = find_column(name);
                if (!column) header.refuse("unknown column " + quote_text(name));
                if (std::count(table.columns.begin(), table.columns.end(), *column) > 0) {
                    header.refuse("column " + quote_text(name) + " twice");
                }
                table.columns.push_back(*column);
                header.take(",");
            }
            have_descr = true;
        } else if (key == "fortran_order") {
            if (!header.take("False")) header.refuse("'fortran_order' is not False");
        } else if (key == "shape") {
            header.expect("(");
            rows = header.integer();
            header.expect(",");
            header.expect(")");
            have_shape = true;
        } else {
            header.refuse("unknown header key " + quote_text(std::string(key)));
        }
        header.take(",");
    }
    if (!have_descr || table.columns.empty()) header.refuse("no 'descr' with the columns");
    if (!have_shape) header.refuse("no one-dimensional 'shape'");

    static_assert(std::endian::native == std::endian::little, "'<f8' values are read as the machine's doubles");
    const std::string_view data = text.substr(preamble + header_length);
    const std::size_t body_bytes = 4 * body_chars;
    const std::size_t row_bytes = table.columns.size() * sizeof(double) + body_bytes;
    if (rows > data.size() / row_bytes || data.size() != rows * row_bytes) {
        refuse(std::to_string(data.size()) + " bytes of data for " + std::to_string(rows) + " rows of " +
             std::to_string(row_bytes) + " bytes");
    }
    table.values.resize(rows * table.columns.size());
    if (!table.body_column) {
        std::memcpy(table.values.data(), data.data(), data.size());
        return table;
    }
    // Rows of doubles with the body's characters at body_offset: copied around them.
    const std::size_t before = body_offset, after = row_bytes - body_offset - body_bytes;
    table.bodies.reserve(rows);
    for (std::size_t row = 0; row < rows; ++row) {
        const char* at = data.data() + row * row_bytes;
        char* values = reinterpret_cast<char*>(table.values.data() + row * table.columns.size());
        std::memcpy(values, at, before);
        std::memcpy(values + before, at + before + body_bytes, after);
        std::string name;
        for (std::size_t i = 0; i < body_chars; ++i) {
            const std::uint32_t c = little_endian(std::string_view(at + before + 4 * i, 4));
            if (c == 0) break;  // numpy pads a shorter string with zeros
            if (c > 0x7f) {
                throw NpyFormatError("row " + std::to_string(row + 1) + ": the body's name is not ASCII");
            }
            name += static_cast<char>(c);
        }
        if (name.empty()) throw NpyFormatError("row " + std::to_string(row + 1) + ": the body's name is empty");
        table.bodies.push_back(std::move(name));
    }
    return table;
}

}  // namespace scriptmotion
