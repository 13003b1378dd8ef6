#pragma once
// The JSON document of a glTF asset (cli.md "glTF"): scene, nodes, meshes, materials, the
// animation and the accessors over the binary buffer.

#include "output/gltf/gltf_buffer.hpp"

#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/output/gltf.hpp>

#include <nlohmann/json.hpp>

namespace scriptmotion::gltf {

/// The document of one animated body moving by `keys` (at least two), its data added to
/// `buffer`; everything but "buffers", which the container adds. Throws ArgumentError
/// when a value is beyond float32's range.
nlohmann::ordered_json gltf_document(const Motion& motion, const GltfKeys& keys, const GltfOptions& options,
                                     const DocumentInfo& info, Buffer& buffer);

}  // namespace scriptmotion::gltf
