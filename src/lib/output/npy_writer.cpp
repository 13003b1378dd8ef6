// NumPy's .npy format, version 1.0 (numpy.lib.format): the magic string, a little-endian
// uint16 header length, a Python dict literal naming a structured dtype with one little-endian
// float64 field per column and the row count, padded with spaces to a multiple of 64 bytes and
// ended by '\n'; then the rows, packed. The count is in the header, so it must be known before
// the first row: the writer streams with constant memory and checks the count at finish().

#include <scriptmotion/output/writers.hpp>

#include "output/row_formatter.hpp"

#include <bit>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <stdexcept>
#include <string>

namespace scriptmotion {
namespace {

static_assert(std::endian::native == std::endian::little, "the .npy rows are written as the machine's doubles");

std::string npy_header(const std::vector<Column>& columns, std::size_t rows) {
    std::string dict = "{'descr': [";
    for (std::size_t i = 0; i < columns.size(); ++i) {
        if (i > 0) dict += ", ";
        dict += "('" + std::string(column_name(columns[i])) + "', '<f8')";
    }
    dict += "], 'fortran_order': False, 'shape': (" + std::to_string(rows) + ",), }";
    const std::size_t preamble = 6 + 2 + 2;  // magic, version, header length
    const std::size_t total = (preamble + dict.size() + 1 + 63) / 64 * 64;
    dict.append(total - preamble - dict.size() - 1, ' ');
    dict += '\n';
    const auto length = static_cast<std::uint16_t>(dict.size());  // < 65536: at most 23 columns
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
        const std::string header = npy_header(options.columns, rows);  // holds '\0': not append()
        char* at = buffer_.room(header.size());
        std::memcpy(at, header.data(), header.size());
        buffer_.commit(at + header.size());
    }
    void write(const State& state) override {
        const auto& values = row_.values(state);
        const std::size_t bytes = values.size() * sizeof(double);
        char* out = buffer_.room(bytes);
        std::memcpy(out, values.data(), bytes);
        buffer_.commit(out + bytes);
        ++written_;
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
    std::ostream& out_;
    OutputBuffer buffer_;
    RowFormatter row_;
    std::size_t rows_, written_ = 0;
};

}  // namespace

std::unique_ptr<Writer> make_npy_writer(std::ostream& out, const WriterOptions& options, std::size_t rows) {
    return std::make_unique<NpyWriter>(out, options, rows);
}

}  // namespace scriptmotion
