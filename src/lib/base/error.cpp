#include <scriptmotion/base/error.hpp>

namespace scriptmotion {

std::string Diagnostic::format() const {
    std::string out = file.empty() ? std::string("<spec>") : file;
    if (where.line > 0) {
        out += ':' + std::to_string(where.line) + ':' + std::to_string(where.column);
    }
    out += severity == Severity::error ? ": error: " : ": warning: ";
    if (!key_path.empty()) out += key_path + ": ";
    out += message;
    return out;
}

SpecError::SpecError(Diagnostic diagnostic)
    : std::runtime_error(diagnostic.format()), diagnostic_(std::move(diagnostic)) {}

}  // namespace scriptmotion
