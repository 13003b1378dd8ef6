#pragma once
// The JSON document of a glTF asset (scriptmotion(1) "glTF options"): scene, nodes, meshes, materials, the
// animation and the accessors over the binary buffer.

#include "output/gltf/gltf_buffer.hpp"

#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/output/gltf.hpp>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace scriptmotion::gltf {

/// An animated node: its name, its keys (at least two), the node it is a child of (an index
/// into the document's animated nodes; none: a root of the scene).
struct AnimatedNode {
    std::string name;
    const std::vector<GltfKey>* keys = nullptr;
    std::optional<std::size_t> parent;
};

/// A LINE_STRIP mesh on a node of its own, a child of an animated node or a root, in metres.
struct PathLine {
    std::string name;
    std::vector<Vec3> points;
    std::optional<std::size_t> parent;  ///< an animated node's index; none: a root
};

/// The document of animated nodes (node i of the document is nodes[i]), then the path lines'
/// nodes, each animated node carrying the box of longest edge `box` [m] when there is one, its
/// data added to `buffer`; everything but "buffers", which the container adds. Throws
/// ArgumentError when a value is beyond float32's range.
nlohmann::ordered_json gltf_document(std::span<const AnimatedNode> nodes, std::span<const PathLine> lines,
                                     std::optional<double> box, const GltfOptions& options, double time_offset,
                                     const DocumentInfo& info, Buffer& buffer);

/// The document of one animated body moving by `keys` (at least two): the node named after the
/// spec, the motion's path as its line.
nlohmann::ordered_json gltf_document(const Motion& motion, const GltfKeys& keys, const GltfOptions& options,
                                     const DocumentInfo& info, Buffer& buffer);

/// Points along the whole path of `motion`, `per_piece` segments per polynomial piece, in metres.
std::vector<Vec3> path_points(const Motion& motion, int per_piece);

/// The box's longest edge [m]: mesh_size [m] when positive, else 5% of the bounding-box
/// diagonal of `outline` (1 when that is 0).
double box_size(double mesh_size, const std::vector<Vec3>& outline);

}  // namespace scriptmotion::gltf
