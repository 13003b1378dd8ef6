#pragma once
// Where a command writes: standard output, or the FILE of -o, by the rules of scriptmotion(1)
// "OUTPUT FILES":
// - a regular file, or a name that does not exist: the output goes to a temporary file in the
//   same folder (unnamed, O_TMPFILE, where the file system allows; else .scriptmotion-XXXXXX),
//   put in place by commit() only, so a failed or interrupted run leaves FILE as it was and
//   creates none. A replaced file keeps its permission bits (and, where allowed, its owner);
// - anything else (a device, a FIFO): opened and written in place, never replaced;
// - a symbolic link stays: the file at the end of its chain gets the output, as above (a
//   dangling link's target is created);
// - standard output itself (/dev/stdout, or FILE > FILE): written as standard output;
// - a file the command reads (the spec, the --times file) is refused, by device and inode.

#include "fd_stream_buffer.hpp"

#include <sys/stat.h>

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace scriptmotion::cli {

class OutputFile {
public:
    /// A file the command reads ("-": standard input) and what it is, for the message.
    struct Input {
        std::string path, role;
    };

    /// path empty or "-": standard output. Throws UsageError if path names one of `inputs`,
    /// IoFailure if it cannot be written; nothing is written or created then.
    explicit OutputFile(const std::string& path, const std::vector<Input>& inputs = {});
    /// An output not committed is dropped: its temporary file is removed.
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    std::ostream& stream();
    /// Flushes; throws IoFailure with the system's reason if a write has failed.
    void check();
    /// Flushes and, for a temporary file, puts it in place of the target. Throws IoFailure.
    void commit();

private:
    enum class Kind { standard_output, in_place, unnamed_temporary, named_temporary };

    void open_temporary(const struct stat* replaced);
    void link_unnamed_temporary();
    [[noreturn]] void fail(int error) const;

    std::string path_;      ///< as given, for messages
    std::string target_;    ///< the end of path_'s symbolic-link chain
    std::string folder_;    ///< target_'s folder with its final '/', empty for the working folder
    std::string temporary_; ///< the named temporary file while it exists
    Kind kind_ = Kind::standard_output;
    bool replacing_ = false;  ///< target_ existed when the output was opened
    int fd_ = -1;
    std::unique_ptr<FdStreamBuffer> buffer_;
    std::ostream file_{nullptr};
};

}  // namespace scriptmotion::cli
