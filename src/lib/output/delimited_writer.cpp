#include <scriptmotion/output/writers.hpp>

#include "output/row_formatter.hpp"

#include <ostream>

namespace scriptmotion {
namespace {

class DelimitedWriter final : public Writer {
public:
    DelimitedWriter(std::ostream& out, const WriterOptions& options, char separator)
        : out_(out), buffer_(out), row_(options), separator_(separator) {
        for (std::size_t i = 0; i < options.columns.size(); ++i) {
            if (i > 0) buffer_.put(separator_);
            buffer_.append(column_name(options.columns[i]));
        }
        buffer_.put('\n');
    }
    void write(const State& state) override {
        // The row straight into the buffer: one check for room per row, not per character.
        const auto& values = row_.values(state);
        char* out = buffer_.room(values.size() * (kMaxNumberChars + 1) + 1);
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (i > 0) *out++ = separator_;
            out = write_number(out, values[i], row_.precision());
        }
        *out++ = '\n';
        buffer_.commit(out);
    }
    void finish() override { buffer_.drain(); out_.flush(); }
    void flush() override { buffer_.drain(); out_.flush(); }

private:
    std::ostream& out_;
    OutputBuffer buffer_;
    RowFormatter row_;
    char separator_;
};

}  // namespace

std::unique_ptr<Writer> make_delimited_writer(std::ostream& out, const WriterOptions& options, char separator) {
    return std::make_unique<DelimitedWriter>(out, options, separator);
}

}  // namespace scriptmotion
