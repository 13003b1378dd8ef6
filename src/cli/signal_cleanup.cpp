#include "signal_cleanup.hpp"

#include <climits>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <unistd.h>

namespace scriptmotion::cli {
namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGXFSZ};

// What the handler reads: a fixed buffer and a flag, nothing that allocates (async-signal-safe).
char armed_path[PATH_MAX + 1];
volatile std::sig_atomic_t armed = 0;
bool installed = false;

void remove_armed_file() {
    if (armed) ::unlink(armed_path);
    armed = 0;
}

// Removes the temporary file, then lets the signal do what it would have done: the signal is
// blocked while the handler runs, so the raised one ends the process once the handler returns.
void on_signal(int number) {
    remove_armed_file();
    struct sigaction default_action {};
    default_action.sa_handler = SIG_DFL;
    sigemptyset(&default_action.sa_mask);
    ::sigaction(number, &default_action, nullptr);
    ::raise(number);
}

sigset_t cleanup_signals() {
    sigset_t set;
    sigemptyset(&set);
    for (const int number : kSignals) sigaddset(&set, number);
    return set;
}

void install_handlers() {
    if (installed) return;
    installed = true;
    struct sigaction action {};
    action.sa_handler = on_signal;
    action.sa_mask = cleanup_signals();  // one handler at a time
    action.sa_flags = SA_RESTART;
    for (const int number : kSignals) {
        struct sigaction previous {};
        if (::sigaction(number, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN) continue;
        ::sigaction(number, &action, nullptr);
    }
}

}  // namespace

CleanupSignalsBlocked::CleanupSignalsBlocked() {
    const sigset_t set = cleanup_signals();
    ::sigprocmask(SIG_BLOCK, &set, &previous_);
}

CleanupSignalsBlocked::~CleanupSignalsBlocked() { ::sigprocmask(SIG_SETMASK, &previous_, nullptr); }

void remove_on_signal(const std::string& path) {
    if (path.size() >= sizeof armed_path) throw std::length_error("temporary file name longer than PATH_MAX");
    install_handlers();
    std::memcpy(armed_path, path.c_str(), path.size() + 1);
    armed = 1;
}

void nothing_to_remove_on_signal() { armed = 0; }

void end_as_closed_pipe() {
    remove_armed_file();
    ::signal(SIGPIPE, SIG_DFL);
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGPIPE);
    ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
    ::raise(SIGPIPE);
    ::_exit(128 + SIGPIPE);  // not reached
}

}  // namespace scriptmotion::cli
