// LD_PRELOAD library for tests/test_output_files.cpp: open() with O_TMPFILE fails with
// EOPNOTSUPP, as on a file system without O_TMPFILE, so that the tests reach the named
// temporary file that scriptmotion falls back to. Everything else goes to the real open().

#include <cerrno>
#include <cstdarg>
#include <dlfcn.h>
#include <fcntl.h>

namespace {

using OpenFunction = int (*)(const char*, int, ...);

int open_unless_tmpfile(const char* name, const char* path, int flags, va_list arguments) {
    const mode_t mode = (flags & O_CREAT) || (flags & O_TMPFILE) == O_TMPFILE ? static_cast<mode_t>(va_arg(arguments, int)) : 0;
    if ((flags & O_TMPFILE) == O_TMPFILE) {
        errno = EOPNOTSUPP;
        return -1;
    }
    const auto real = reinterpret_cast<OpenFunction>(dlsym(RTLD_NEXT, name));
    return real(path, flags, mode);
}

}  // namespace

extern "C" int open(const char* path, int flags, ...) {
    va_list arguments;
    va_start(arguments, flags);
    const int fd = open_unless_tmpfile("open", path, flags, arguments);
    va_end(arguments);
    return fd;
}

extern "C" int open64(const char* path, int flags, ...) {
    va_list arguments;
    va_start(arguments, flags);
    const int fd = open_unless_tmpfile("open64", path, flags, arguments);
    va_end(arguments);
    return fd;
}
