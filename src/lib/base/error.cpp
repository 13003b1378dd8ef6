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

namespace {

std::string joined(const std::vector<ArgumentError::Part>& parts,
                   const std::function<std::string(std::string_view)>& name_of) {
    std::string text;
    for (const auto& part : parts) text += part.parameter && name_of ? name_of(part.text) : part.text;
    return text;
}

}  // namespace

ArgumentError::ArgumentError(std::vector<Part> parts)
    : std::invalid_argument(joined(parts, nullptr)), parts_(std::move(parts)) {}

std::string ArgumentError::message(const std::function<std::string(std::string_view)>& name_of) const {
    return joined(parts_, name_of);
}

}  // namespace scriptmotion
