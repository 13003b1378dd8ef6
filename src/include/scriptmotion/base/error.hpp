#pragma once
// Errors and warnings about a spec. The library throws SpecError and never prints; the CLI
// prints what() and maps it to exit status 2. Warnings are returned as Diagnostics.

#include <stdexcept>
#include <string>
#include <vector>

namespace scriptmotion {

/// Where a YAML node starts: 1-based line and column; line 0 means unknown.
struct SourceLocation {
    int line = 0;
    int column = 0;
};

/// How serious a diagnostic is.
enum class Severity { warning, error };

/// One problem found in a spec, e.g. spec.yaml:12:7: error: timing.bspline.points[3]: ...
struct Diagnostic {
    Severity severity = Severity::error;
    std::string file;      ///< spec file name as given, or "<stdin>"
    SourceLocation where;  ///< position of the offending node (or of the mapping that lacks a key)
    std::string key_path;  ///< e.g. "timing.bspline.points[3]"; empty for document-level problems
    std::string message;   ///< lower-case, no final period

    /// "FILE:LINE:COL: error: KEY.PATH: message" (":LINE:COL" and "KEY.PATH: " left out when unknown).
    std::string format() const;
};

/// The warnings of a build, in the order found.
using Diagnostics = std::vector<Diagnostic>;

/// A spec that cannot be loaded or built. what() is Diagnostic::format().
class SpecError : public std::runtime_error {
public:
    explicit SpecError(Diagnostic diagnostic);
    const Diagnostic& diagnostic() const { return diagnostic_; }

private:
    Diagnostic diagnostic_;
};

/// A spec file that cannot be read at all (missing, a directory, unreadable): exit status 3.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace scriptmotion
