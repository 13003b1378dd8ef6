#pragma once
// The two containers of a glTF asset (glTF 2.0 "GLB File Format Specification" and "Data URI"):
// each adds the document's "buffers" entry for the binary buffer and writes the file.

#include <nlohmann/json.hpp>

#include <iosfwd>
#include <string>

namespace scriptmotion::gltf {

/// One .gltf file: the document, indented, with `bin` as a base64 data URI.
void write_gltf_text(std::ostream& out, nlohmann::ordered_json doc, const std::string& bin);

/// One GLB file: a 12-byte header, the document as a JSON chunk padded with spaces, `bin` (4-aligned)
/// as a BIN chunk. Throws ArgumentError, writing nothing, past GLB's 4 GiB.
void write_glb(std::ostream& out, nlohmann::ordered_json doc, const std::string& bin);

}  // namespace scriptmotion::gltf
