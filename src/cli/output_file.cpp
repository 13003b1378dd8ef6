#include "output_file.hpp"

#include "exit_codes.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sys/stat.h>
#include <iostream>
#include <unistd.h>

namespace scriptmotion::cli {

OutputFile::OutputFile(const std::string& path) : path_(path == "-" ? std::string() : path) {
    if (path_.empty()) return;
    std::string pattern = path_ + ".tmp.XXXXXX";
    const int fd = mkstemp(pattern.data());
    if (fd < 0) throw IoFailure(path_ + ": cannot write: " + std::strerror(errno));
    // mkstemp creates the file 0600; the output should get the mode any new file gets (umask).
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    ::close(fd);
    temporary_ = pattern;
    file_.open(temporary_, std::ios::binary | std::ios::trunc);
    if (!file_) {
        std::remove(temporary_.c_str());
        throw IoFailure(path_ + ": cannot write: " + std::strerror(errno));
    }
}

OutputFile::~OutputFile() {
    if (!temporary_.empty() && !committed_) {
        file_.close();
        std::remove(temporary_.c_str());
    }
}

std::ostream& OutputFile::stream() { return path_.empty() ? std::cout : file_; }

void OutputFile::commit() {
    if (path_.empty()) {
        std::cout.flush();
        if (!std::cout) throw IoFailure("cannot write to standard output");
        committed_ = true;
        return;
    }
    file_.flush();
    file_.close();
    if (!file_) throw IoFailure(path_ + ": cannot write: " + std::strerror(errno));
    if (std::rename(temporary_.c_str(), path_.c_str()) != 0) {
        throw IoFailure(path_ + ": cannot write: " + std::strerror(errno));
    }
    committed_ = true;
}

}  // namespace scriptmotion::cli
