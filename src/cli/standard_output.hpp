#pragma once
// Every command's writes to standard output are checked (scriptmotion(1) "OUTPUT FILES"): while
// a StandardOutput lives (main holds one), std::cout writes to file descriptor 1 through an
// FdStreamBuffer, which keeps the reason of a failed write for the message.

namespace scriptmotion::cli {

class StandardOutput {
public:
    StandardOutput();
    /// Gives std::cout its own buffer back.
    ~StandardOutput();
    StandardOutput(const StandardOutput&) = delete;
    StandardOutput& operator=(const StandardOutput&) = delete;

    /// Flushes std::cout. Returns `status`, or 3 after printing the reason when a write to
    /// standard output failed and the command did not already fail with a message (status 2, 3).
    int finish(int status);
};

/// Flushes std::cout; throws IoFailure "cannot write to standard output: REASON" if a write failed.
void check_standard_output();

}  // namespace scriptmotion::cli
