#pragma once
// Exit statuses (scriptmotion(1) EXIT STATUS) and the failures the commands map to them.

#include <stdexcept>

namespace scriptmotion::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitDiffer = 1;     ///< diff only: beyond tolerance
inline constexpr int kExitBadInput = 2;   ///< bad usage, bad spec, bad input file
inline constexpr int kExitIo = 3;         ///< cannot read or write a file

/// Bad command-line values (exit 2).
class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A file that cannot be read or written (exit 3).
class IoFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace scriptmotion::cli
