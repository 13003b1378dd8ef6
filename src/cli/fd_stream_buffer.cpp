#include "fd_stream_buffer.hpp"

#include "signal_cleanup.hpp"

#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace scriptmotion::cli {

FdStreamBuffer::FdStreamBuffer(int fd, std::size_t buffer_size) : fd_(fd), buffer_(buffer_size) {
    setp(buffer_.data(), buffer_.data() + buffer_.size());
}

bool FdStreamBuffer::write_all(const char* data, std::size_t size) {
    while (size > 0 && error_ == 0) {
        const ssize_t written = ::write(fd_, data, size);
        if (written < 0 && errno == EINTR) continue;
        if (written <= 0) {
            error_ = written < 0 ? errno : EIO;
            if (error_ == EPIPE) end_as_closed_pipe();
            break;
        }
        data += written;
        size -= static_cast<std::size_t>(written);
    }
    return error_ == 0;
}

bool FdStreamBuffer::drain() {
    const bool ok = write_all(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(buffer_.data(), buffer_.data() + buffer_.size());  // after a failure the rest is dropped
    return ok;
}

FdStreamBuffer::int_type FdStreamBuffer::overflow(int_type c) {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
        *pptr() = traits_type::to_char_type(c);
        pbump(1);
    }
    return traits_type::not_eof(c);
}

std::streamsize FdStreamBuffer::xsputn(const char* data, std::streamsize size) {
    if (error_ != 0) return 0;
    const auto n = static_cast<std::size_t>(size);
    if (n <= static_cast<std::size_t>(epptr() - pptr())) {
        std::memcpy(pptr(), data, n);
        pbump(static_cast<int>(n));
        return size;
    }
    if (!drain()) return 0;
    if (n >= buffer_.size()) return write_all(data, n) ? size : 0;
    std::memcpy(pptr(), data, n);
    pbump(static_cast<int>(n));
    return size;
}

int FdStreamBuffer::sync() { return drain() ? 0 : -1; }

}  // namespace scriptmotion::cli
