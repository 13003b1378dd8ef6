#pragma once
// A stream buffer writing to a file descriptor with write(2), which keeps the errno of the first
// failed write so that the message can give the system's reason (std::filebuf loses it). After
// a failure it writes nothing more, and the stream that uses it goes bad. A write into a closed
// pipe (EPIPE, when SIGPIPE is ignored) ends the process quietly as SIGPIPE would.

#include <cstddef>
#include <streambuf>
#include <vector>

namespace scriptmotion::cli {

class FdStreamBuffer : public std::streambuf {
public:
    /// Does not own fd. Writes of a buffer's size or more go straight to fd.
    explicit FdStreamBuffer(int fd, std::size_t buffer_size = 1 << 16);

    /// errno of the first failed write, 0 while every write succeeded.
    int error() const { return error_; }

protected:
    int_type overflow(int_type c) override;
    std::streamsize xsputn(const char* data, std::streamsize size) override;
    int sync() override;

private:
    bool write_all(const char* data, std::size_t size);
    bool drain();

    int fd_;
    int error_ = 0;
    std::vector<char> buffer_;
};

}  // namespace scriptmotion::cli
