#pragma once
// Where a command writes: standard output, or a file replaced atomically. With a file the
// output goes to a temporary file in the same folder, renamed over FILE only by commit(), so
// a failed run leaves an existing FILE untouched and creates none.

#include <fstream>
#include <ostream>
#include <string>

namespace scriptmotion::cli {

class OutputFile {
public:
    /// path empty or "-": standard output. Throws IoFailure if the temporary file cannot be made.
    explicit OutputFile(const std::string& path);
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    std::ostream& stream();
    /// Flushes and, for a file, renames the temporary file over the target. Throws IoFailure.
    void commit();

private:
    std::string path_, temporary_;
    std::ofstream file_;
    bool committed_ = false;
};

}  // namespace scriptmotion::cli
