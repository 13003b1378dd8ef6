#include <scriptmotion/output/writers.hpp>

#include "output/row_formatter.hpp"

#include <algorithm>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace scriptmotion {
namespace {

class DelimitedWriter final : public Writer {
public:
    DelimitedWriter(std::ostream& out, const WriterOptions& options, char separator)
        : out_(out), buffer_(out), row_(options), separator_(separator) {
        if (!options.bodies.empty()) {
            buffer_.append(std::string(kBodyColumn).c_str());
            buffer_.put(separator_);
        }
        for (const BodyInfo& body : options.bodies) body_cells_.push_back(body.name + separator_);
        for (std::size_t i = 0; i < options.columns.size(); ++i) {
            if (i > 0) buffer_.put(separator_);
            buffer_.append(column_name(options.columns[i]));
        }
        buffer_.put('\n');
    }
    void write(const State& state, std::size_t body) override {
        if (body_cells_.empty()) return row(state, nullptr);
        check_body_index(body, body_cells_.size());
        row(state, &body_cells_[body]);
    }
    void finish() override { buffer_.drain(); out_.flush(); }
    void flush() override { buffer_.drain(); out_.flush(); }

private:
    // The row straight into the buffer: one check for room per row, not per character.
    void row(const State& state, const std::string* body_cell) {
        const auto& values = row_.values(state);
        const std::size_t lead = body_cell != nullptr ? body_cell->size() : 0;
        char* out = buffer_.room(lead + values.size() * (kMaxNumberChars + 1) + 1);
        if (lead > 0) out = std::copy(body_cell->begin(), body_cell->end(), out);
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (i > 0) *out++ = separator_;
            out = write_number(out, values[i], row_.precision());
        }
        *out++ = '\n';
        buffer_.commit(out);
    }

    std::ostream& out_;
    OutputBuffer buffer_;
    RowFormatter row_;
    char separator_;
    std::vector<std::string> body_cells_;  // "NAME," per body: a scene's leading column
};

}  // namespace

std::unique_ptr<Writer> make_delimited_writer(std::ostream& out, const WriterOptions& options, char separator) {
    return std::make_unique<DelimitedWriter>(out, options, separator);
}

}  // namespace scriptmotion
