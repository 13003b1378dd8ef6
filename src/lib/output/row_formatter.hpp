#pragma once
// What every writer shares: the values of the chosen columns for one state, and a block
// buffer that numbers are formatted into before they go to the stream in large writes.

#include <scriptmotion/output/writers.hpp>

#include <scriptmotion/base/number_format.hpp>

#include <cstddef>
#include <cstring>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace scriptmotion {

/// Throws std::invalid_argument unless body < bodies (Writer::write(state, body)).
inline void check_body_index(std::size_t body, std::size_t bodies) {
    if (body >= bodies) {
        throw std::invalid_argument("writer: body " + std::to_string(body) + " of " + std::to_string(bodies) + " bodies");
    }
}

/// The values of the chosen columns of a state, in column order.
class RowFormatter {
public:
    explicit RowFormatter(const WriterOptions& options)
        : columns_(options.columns), precision_(options.precision), body_frame_(options.body_frame),
          lengths_(options.lengths), values_(options.columns.size()) {}
    /// The column values of `state` (a reference to storage reused for every row).
    const std::vector<double>& values(const State& state);
    int precision() const { return precision_; }
    const std::vector<Column>& columns() const { return columns_; }

private:
    std::vector<Column> columns_;
    int precision_;
    bool body_frame_;
    LengthConversion lengths_;
    std::vector<double> values_;
};

/// Characters collected in a fixed block and written to the stream when it is nearly full.
class OutputBuffer {
public:
    explicit OutputBuffer(std::ostream& out) : out_(out), data_(kSize) {}
    ~OutputBuffer() = default;
    void put(char c) { reserve(1); data_[used_++] = c; }
    void append(const char* text) {
        const std::size_t n = std::strlen(text);
        reserve(n);
        std::memcpy(data_.data() + used_, text, n);
        used_ += n;
    }
    void number(double value, int precision) {
        reserve(kMaxNumberChars);
        used_ = static_cast<std::size_t>(write_number(data_.data() + used_, value, precision) - data_.data());
    }
    /// Room for n characters at the returned pointer; commit() the end of what was written.
    char* room(std::size_t n) {
        reserve(n);
        return data_.data() + used_;
    }
    void commit(const char* end) { used_ = static_cast<std::size_t>(end - data_.data()); }
    /// Writes what is buffered to the stream.
    void drain() {
        out_.write(data_.data(), static_cast<std::streamsize>(used_));
        used_ = 0;
    }

private:
    static constexpr std::size_t kSize = 1 << 16;
    void reserve(std::size_t n) {
        if (used_ + n > data_.size()) {
            drain();
            if (n > data_.size()) data_.resize(n);
        }
    }
    std::ostream& out_;
    std::vector<char> data_;
    std::size_t used_ = 0;
};

}  // namespace scriptmotion
