#include "standard_output.hpp"

#include "exit_codes.hpp"
#include "fd_stream_buffer.hpp"

#include <cstring>
#include <iostream>
#include <optional>
#include <string>
#include <unistd.h>

namespace scriptmotion::cli {
namespace {

std::optional<FdStreamBuffer> buffer;
std::streambuf* previous = nullptr;

// errno of the first failed write to standard output after flushing, 0 if none.
int flushed_error() {
    std::cout.flush();
    if (buffer) return buffer->error();
    return std::cout ? 0 : EIO;
}

std::string failure_message(int error) { return std::string("cannot write to standard output: ") + std::strerror(error); }

}  // namespace

StandardOutput::StandardOutput() {
    buffer.emplace(STDOUT_FILENO);
    previous = std::cout.rdbuf(&*buffer);
}

StandardOutput::~StandardOutput() {
    std::cout.flush();
    std::cout.rdbuf(previous);
    buffer.reset();
}

int StandardOutput::finish(int status) {
    const int error = flushed_error();
    if (error == 0 || status == kExitBadInput || status == kExitIo) return status;
    std::cerr << "scriptmotion: error: " << failure_message(error) << '\n';
    return kExitIo;
}

void check_standard_output() {
    if (const int error = flushed_error()) throw IoFailure(failure_message(error));
}

}  // namespace scriptmotion::cli
