#include "output_file.hpp"

#include "exit_codes.hpp"
#include "signal_cleanup.hpp"
#include "standard_output.hpp"

#include <cerrno>
#include <chrono>
#include <climits>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iostream>
#include <unistd.h>

namespace scriptmotion::cli {
namespace {

constexpr int kMaxLinks = 40;  // as the kernel's ELOOP limit
const char* const kTemporaryName = ".scriptmotion-";  // + 6 characters: short, whatever NAME_MAX allows for FILE

struct Target {
    std::string path;
    bool exists = false;
    struct stat info {};
};

std::string folder_of(const std::string& path) {
    const auto slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

IoFailure write_failure(const std::string& path, int error) {
    return IoFailure(path + ": cannot write: " + std::strerror(error));
}

// The end of path's chain of symbolic links, as open() follows it: a relative link from the
// folder of the link. Only the last name is followed here; the kernel follows the folders.
Target resolve_links(const std::string& path) {
    Target target{path};
    for (int hops = 0;; ++hops) {
        if (::lstat(target.path.c_str(), &target.info) != 0) {
            if (errno != ENOENT) throw write_failure(path, errno);
            return target;  // a new file, or a dangling link's target
        }
        if (!S_ISLNK(target.info.st_mode)) {
            target.exists = true;
            return target;
        }
        if (hops == kMaxLinks) throw write_failure(path, ELOOP);
        std::string link(PATH_MAX, '\0');
        const ssize_t size = ::readlink(target.path.c_str(), link.data(), link.size());
        if (size < 0) throw write_failure(path, errno);
        if (static_cast<std::size_t>(size) >= link.size()) throw write_failure(path, ENAMETOOLONG);
        link.resize(static_cast<std::size_t>(size));
        target.path = !link.empty() && link.front() == '/' ? link : folder_of(target.path) + link;
    }
}

bool same_file(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

// Replacing a file the command reads would lose it: the spec, or the --times file.
void refuse_inputs(const std::string& path, const struct stat& target, const std::vector<OutputFile::Input>& inputs) {
    for (const auto& input : inputs) {
        struct stat info {};
        const int status = input.path == "-" ? ::fstat(STDIN_FILENO, &info) : ::stat(input.path.c_str(), &info);
        if (status == 0 && same_file(info, target)) {
            throw UsageError("-o " + path + " is the " + input.role + " being read (" +
                             (input.path == "-" ? std::string("standard input") : input.path) + ")");
        }
    }
}

// A temporary file in `folder`: a short name, so that any FILE that NAME_MAX allows works.
std::string temporary_name(const std::string& folder, const std::string& suffix, const std::string& path) {
    std::string name = folder + kTemporaryName + suffix;
    if (name.size() >= PATH_MAX) throw write_failure(path, ENAMETOOLONG);
    return name;
}

mode_t new_file_mode() {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return 0666 & ~mask;
}

std::string random_suffix() {
    static unsigned long long state =
        static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count()) ^
        (static_cast<unsigned long long>(::getpid()) << 32);
    const char* const letters = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
    std::string suffix;
    for (int i = 0; i < 6; ++i) {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;  // Knuth's MMIX LCG
        suffix += letters[(state >> 33) % 62];
    }
    return suffix;
}

}  // namespace

OutputFile::OutputFile(const std::string& path, const std::vector<Input>& inputs)
    : path_(path == "-" ? std::string() : path) {
    if (path_.empty()) return;
    // What the name leads to, all links followed as open() follows them, /proc's too
    // (/dev/stdout, whose link text names no file when it is a pipe).
    struct stat followed {};
    if (::stat(path_.c_str(), &followed) != 0) {
        if (errno != ENOENT) fail(errno);
        const Target target = resolve_links(path_);  // path_ itself, or where a dangling link leads
        if (target.exists) fail(ENOENT);             // a link that leads nowhere open() can reach
        target_ = target.path;
        folder_ = folder_of(target_);
        open_temporary(nullptr);
    } else if (struct stat out {}; ::fstat(STDOUT_FILENO, &out) == 0 && same_file(followed, out)) {
        return;  // standard output itself (/dev/stdout, or FILE > FILE): written as without -o
    } else if (S_ISDIR(followed.st_mode)) {
        fail(EISDIR);
    } else if (!S_ISREG(followed.st_mode)) {
        // A device, a FIFO: written in place as a shell's > would, never replaced. Without
        // O_CREAT a name removed meanwhile is an error rather than a new, non-atomic file.
        fd_ = ::open(path_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
        if (fd_ < 0) fail(errno);
        struct stat opened {};
        if (::fstat(fd_, &opened) != 0 || S_ISREG(opened.st_mode)) {  // replaced by a file meanwhile
            ::close(fd_);
            fd_ = -1;
            fail(EAGAIN);
        }
        kind_ = Kind::in_place;
    } else {
        const Target target = resolve_links(path_);
        if (!target.exists || !same_file(target.info, followed)) fail(ENOENT);  // changed meanwhile
        target_ = target.path;
        folder_ = folder_of(target_);
        refuse_inputs(path_, followed, inputs);
        // As a shell's > would: a file that may not be written is not replaced either.
        if (::faccessat(AT_FDCWD, target_.c_str(), W_OK, AT_EACCESS) != 0) fail(errno);
        replacing_ = true;
        open_temporary(&followed);
    }
    buffer_ = std::make_unique<FdStreamBuffer>(fd_);
    file_.rdbuf(buffer_.get());
}

// Unnamed (O_TMPFILE) where the file system and /proc allow: nothing to remove, even after
// SIGKILL. Else a named temporary file, removed on failure and by the signals of signal_cleanup.
void OutputFile::open_temporary(const struct stat* replaced) {
    const std::string folder = folder_.empty() ? std::string(".") : folder_;
    if (::access("/proc/self/fd", X_OK) == 0) {
        fd_ = ::open(folder.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0666);
        if (fd_ >= 0) {
            kind_ = Kind::unnamed_temporary;
        } else if (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL) {
            fail(errno);
        }
    }
    if (fd_ < 0) {
        std::string name = temporary_name(folder_, "XXXXXX", path_);
        const CleanupSignalsBlocked blocked;
        fd_ = ::mkostemp(name.data(), O_CLOEXEC);
        if (fd_ < 0) fail(errno);
        temporary_ = name;
        remove_on_signal(temporary_);
        kind_ = Kind::named_temporary;
        if (!replaced) ::fchmod(fd_, new_file_mode());  // mkstemp makes it 0600
    }
    if (replaced) {
        if (replaced->st_uid != ::geteuid() || replaced->st_gid != ::getegid()) {
            [[maybe_unused]] const int ignored = ::fchown(fd_, replaced->st_uid, replaced->st_gid);  // where allowed
        }
        ::fchmod(fd_, replaced->st_mode & 07777);
    }
}

OutputFile::~OutputFile() {
    if (fd_ >= 0) ::close(fd_);  // an unnamed temporary file vanishes with it
    if (!temporary_.empty()) {
        const CleanupSignalsBlocked blocked;
        ::unlink(temporary_.c_str());
        nothing_to_remove_on_signal();
    }
}

std::ostream& OutputFile::stream() { return kind_ == Kind::standard_output ? std::cout : file_; }

void OutputFile::fail(int error) const { throw write_failure(path_, error); }

void OutputFile::check() {
    if (kind_ == Kind::standard_output) return check_standard_output();
    file_.flush();
    if (buffer_->error() != 0) fail(buffer_->error());
}

void OutputFile::commit() {
    check();
    if (kind_ == Kind::standard_output) return;
    if (kind_ == Kind::unnamed_temporary) link_unnamed_temporary();
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) fail(errno);  // NFS reports some write errors only here
    if (kind_ == Kind::named_temporary) {
        const CleanupSignalsBlocked blocked;
        if (std::rename(temporary_.c_str(), target_.c_str()) != 0) fail(errno);  // the destructor removes it
        nothing_to_remove_on_signal();
        temporary_.clear();
    }
}

// linkat() cannot replace a file: a new target is linked directly; an existing one through a
// named temporary file renamed over it, with the signals held back for that short while.
void OutputFile::link_unnamed_temporary() {
    const std::string descriptor = "/proc/self/fd/" + std::to_string(fd_);
    const CleanupSignalsBlocked blocked;
    if (!replacing_) {
        if (::linkat(AT_FDCWD, descriptor.c_str(), AT_FDCWD, target_.c_str(), AT_SYMLINK_FOLLOW) == 0) return;
        if (errno != EEXIST) fail(errno);  // EEXIST: created meanwhile, replace it
    }
    std::string name;
    for (int attempt = 0;; ++attempt) {
        name = temporary_name(folder_, random_suffix(), path_);
        if (::linkat(AT_FDCWD, descriptor.c_str(), AT_FDCWD, name.c_str(), AT_SYMLINK_FOLLOW) == 0) break;
        if (errno != EEXIST || attempt == 100) fail(errno);
    }
    remove_on_signal(name);
    if (std::rename(name.c_str(), target_.c_str()) != 0) {
        const int error = errno;
        ::unlink(name.c_str());
        nothing_to_remove_on_signal();
        fail(error);
    }
    nothing_to_remove_on_signal();
}

}  // namespace scriptmotion::cli
