#pragma once
// Errors and warnings about a spec, and the error for a value a function cannot use. The
// library throws them and never prints; the CLI prints them and maps them to exit statuses.
// Warnings are returned as Diagnostics.

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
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

/// A value a library function cannot use (a window outside the motion's time range, an unknown
/// column). The message is made of parts, some of which name the function's parameters ("from",
/// "dt"): what() names them so, message(name_of) as the caller does (the CLI: "--from"). Text
/// quoted from the user is a part of its own, so it is never taken for a parameter's name.
class ArgumentError : public std::invalid_argument {
public:
    /// Text, or the name of a parameter.
    struct Part {
        Part(std::string text_, bool parameter_ = false) : text(std::move(text_)), parameter(parameter_) {}
        Part(const char* text_) : text(text_) {}
        std::string text;
        bool parameter = false;
    };
    explicit ArgumentError(std::vector<Part> parts);
    const std::vector<Part>& parts() const { return parts_; }
    /// The message with each parameter written as name_of(its name).
    std::string message(const std::function<std::string(std::string_view)>& name_of) const;

private:
    std::vector<Part> parts_;
};

/// The part of an ArgumentError that names the parameter `name`.
inline ArgumentError::Part parameter(std::string name) { return {std::move(name), true}; }

}  // namespace scriptmotion
