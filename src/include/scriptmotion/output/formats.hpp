#pragma once
// The output formats of eval, one row each (scriptmotion(1) eval, --format): the name given to
// --format, the extensions of -o that choose it, how its writer is made, and which options
// apply. The CLI's help, its extension rule, its messages and its dispatch come from here;
// tests/test_formats.cpp checks the man page's table and the completion script against it.

#include <scriptmotion/output/gltf.hpp>
#include <scriptmotion/output/writers.hpp>

#include <array>
#include <iosfwd>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace scriptmotion {

/// What a format's writer may need; each format reads the part that applies to it.
struct WriterContext {
    const Motion& motion;       ///< formats with keyframes (a scene's text output passes any body's: they read none)
    const WriterOptions& text;  ///< columns, precision, body frame (formats without keyframes)
    const GltfOptions& gltf;    ///< formats with keyframes
    const DocumentInfo& info;
    std::optional<std::size_t> rows;  ///< how many states will be written, when known before the first
};

/// One output format.
struct OutputFormat {
    std::string_view name;                       ///< "csv", as given to --format
    std::array<std::string_view, 2> extensions;  ///< extensions of -o that choose it ("" for none)
    bool streams;    ///< each sample leaves when written (co-process answers); else all at finish()
    bool keyframes;  ///< the glTF options apply (GltfOptions); else the text ones (WriterOptions)
    bool needs_rows; ///< the writer needs WriterContext::rows (its header holds the count: npy)
    bool binary;     ///< numbers are stored as doubles: --precision does not apply
    std::unique_ptr<Writer> (*make)(std::ostream& out, const WriterContext& context);
};

/// Every format, the default (csv) first: csv, tsv, json, jsonl, npy, gltf, glb, usda.
std::span<const OutputFormat> output_formats();
/// The format used when neither a name nor an extension chooses one (csv).
const OutputFormat& default_output_format();
/// The format named `name`, or nullptr.
const OutputFormat* find_output_format(std::string_view name);
/// The format whose extension ends `path` (after its last '.', in its last path component),
/// else the default.
const OutputFormat& output_format_of_path(std::string_view path);
/// The names in order, joined by `separator` and the last by `last`: "csv, tsv, ... gltf or glb".
std::string output_format_names(std::string_view separator, std::string_view last);

}  // namespace scriptmotion
