#pragma once
// The temporary file of an output in progress is removed when SIGINT, SIGTERM, SIGHUP, SIGPIPE
// or SIGXFSZ ends the process; the process then ends by that same signal, so the shell sees
// 128 + N and a script's loop stops on Ctrl-C as it would without the handler. Signals that were
// ignored when the process started (nohup, a background job) stay ignored.

#include <signal.h>

#include <string>

namespace scriptmotion::cli {

/// Holds the five signals back while it lives, so that creating or renaming a temporary file
/// and arming or disarming its removal happen as one step.
class CleanupSignalsBlocked {
public:
    CleanupSignalsBlocked();
    ~CleanupSignalsBlocked();
    CleanupSignalsBlocked(const CleanupSignalsBlocked&) = delete;
    CleanupSignalsBlocked& operator=(const CleanupSignalsBlocked&) = delete;

private:
    sigset_t previous_;
};

/// From now on the five signals remove `path` before ending the process (one path at a time).
/// Call it with the signals blocked. Throws std::length_error for a path longer than PATH_MAX.
void remove_on_signal(const std::string& path);

/// No file to remove any more. Call it with the signals blocked.
void nothing_to_remove_on_signal();

/// Ends the process as SIGPIPE does (status 141), after removing the file armed by
/// remove_on_signal: for a write into a closed pipe while SIGPIPE is ignored (EPIPE).
[[noreturn]] void end_as_closed_pipe();

}  // namespace scriptmotion::cli
