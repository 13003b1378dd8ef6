// NumPy's .npy format, version 1.0 (numpy.lib.format): the magic string, a little-endian
// uint16 header length, a Python dict literal naming a structured dtype with one little-endian
// float64 field per column (after a scene's fixed-width UTF-32 'body' field) and the row count, padded with spaces to a multiple of 64 bytes and
// ended by '\n'; then the rows, packed. The count is in the header, so it must be known before
// the first row: the writer streams with constant memory and checks the count at finish().

#include <scriptmotion/output/writers.hpp>

#include "output/row_formatter.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace scriptmotion {
namespace {

static_assert(std::endian::native == std::endian::little, "the .npy rows are written as the machine's doubles");

// The width of a scene's body field: its longest name, in characters (0: no body field).
std::size_t body_width(const std::vector<BodyInfo>& bodies) {
    std::size_t width = 0;
    for (const BodyInfo& body : bodies) width = std::max(width, body.name.size());
    return width;
}

std::string npy_header(const std::vector<Column>& columns, std::size_t body_width, std::size_t rows) {
    std::string dict = "{'descr': [";
    if (body_width > 0) dict += "('" + std::string(kBodyColumn) + "', '<U" + std::to_string(body_width) + "')";
    for (std::size_t i = 0; i < columns.size(); ++i) {
        if (i > 0 || body_width > 0) dict += ", ";
        dict += "('" + std::string(column_name(columns[i])) + "', '<f8')";
    }
    dict += "], 'fortran_order': False, 'shape': (" + std::to_string(rows) + ",), }";
    const std::size_t preamble = 6 + 2 + 2;  // magic, version, header length
    const std::size_t total = (preamble + dict.size() + 1 + 63) / 64 * 64;
    dict.append(total - preamble - dict.size() - 1, ' ');
    dict += '\n';
    const auto length = static_cast<std::uint16_t>(dict.size());  // < 65536: at most 24 fields
    std::string header = "\x93NUMPY";
    header += '\x01';
    header += '\x00';
    header += static_cast<char>(length & 0xff);
    header += static_cast<char>(length >> 8);
    return header + dict;
}

class NpyWriter final : public Writer {
public:
    NpyWriter(std::ostream& out, const WriterOptions& options, std::size_t rows)
        : out_(out), buffer_(out), row_(options), rows_(rows) {
        const std::size_t width = body_width(options.bodies);
        const std::string header = npy_header(options.columns, width, rows);  // holds '\0': not append()
        char* at = buffer_.room(header.size());
        std::memcpy(at, header.data(), header.size());
        buffer_.commit(at + header.size());
        // Each name as '<Un' stores it: UTF-32LE code units, padded with zeros (names are ASCII).
        for (const BodyInfo& body : options.bodies) {
            std::string field(4 * width, '\0');
            for (std::size_t i = 0; i < body.name.size(); ++i) field[4 * i] = body.name[i];
            body_fields_.push_back(std::move(field));
        }
    }
    void write(const State& state, std::size_t body) override {
        if (body_fields_.empty()) return row(state, nullptr);
        check_body_index(body, body_fields_.size());
        row(state, &body_fields_[body]);
    }
    void finish() override {
        if (written_ != rows_) {
            throw std::logic_error("npy writer: " + std::to_string(written_) + " rows written, " +
                                   std::to_string(rows_) + " announced");
        }
        buffer_.drain();
        out_.flush();
    }
    void flush() override { buffer_.drain(); out_.flush(); }

private:
    void row(const State& state, const std::string* body_field) {
        const auto& values = row_.values(state);
        const std::size_t lead = body_field != nullptr ? body_field->size() : 0;
        const std::size_t bytes = values.size() * sizeof(double);
        char* out = buffer_.room(lead + bytes);
        if (lead > 0) std::memcpy(out, body_field->data(), lead);
        std::memcpy(out + lead, values.data(), bytes);
        buffer_.commit(out + lead + bytes);
        ++written_;
    }

    std::ostream& out_;
    OutputBuffer buffer_;
    RowFormatter row_;
    std::size_t rows_, written_ = 0;
    std::vector<std::string> body_fields_;  // a scene's body field per body, as stored
};

}  // namespace

std::unique_ptr<Writer> make_npy_writer(std::ostream& out, const WriterOptions& options, std::size_t rows) {
    return std::make_unique<NpyWriter>(out, options, rows);
}

}  // namespace scriptmotion
