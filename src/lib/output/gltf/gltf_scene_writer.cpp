// The glTF asset of a scene (output/gltf_scene.hpp): the nodes' keys planned elsewhere, the
// hierarchy, the shared box and the path lines, in the containers of one body's asset.

#include "output/gltf/gltf_buffer.hpp"
#include "output/gltf/gltf_container.hpp"
#include "output/gltf/gltf_document.hpp"
#include "output/gltf/viewer_curve.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/output/gltf_scene.hpp>

#include <ostream>
#include <vector>

namespace scriptmotion {
namespace {

constexpr int kWorldSamples = 257;  // times evenly over the keys' span, for world outlines

// World positions (in metres) of the bodies in `bodies`, at kWorldSamples times over [t0, t1].
std::vector<Vec3> world_outline(const Scene& scene, const std::vector<std::size_t>& bodies, double t0, double t1) {
    const LengthConversion to_metres(scene.length_unit(), LengthUnit::m);
    std::vector<State> world(scene.size());
    std::vector<SampleHint> hints(scene.size());
    std::vector<Vec3> points;
    for (int k = 0; k < kWorldSamples; ++k) {
        const double t = k + 1 == kWorldSamples ? t1 : t0 + (t1 - t0) * k / (kWorldSamples - 1);
        scene.at(t, world, hints);
        for (std::size_t b : bodies) points.push_back(gltf::converted(to_metres, world[b].position));
    }
    return points;
}

}  // namespace

void write_gltf_scene(std::ostream& out, const Scene& scene, const GltfSceneKeys& keys, const GltfOptions& options,
                      const DocumentInfo& info) {
    if (keys.nodes.empty()) throw ArgumentError({"a scene's glTF asset needs at least one node"});
    for (const GltfSceneNode& node : keys.nodes) {
        if (node.keys.keys.size() < 2) throw ArgumentError({"glTF animation needs at least two sample times"});
    }
    const double offset = keys.nodes.front().keys.report.time_offset;
    const double t0 = offset + keys.nodes.front().keys.keys.front().time;
    const double t1 = offset + keys.nodes.front().keys.keys.back().time;
    const LengthConversion to_metres(scene.length_unit(), LengthUnit::m);

    std::vector<gltf::AnimatedNode> nodes;
    for (const GltfSceneNode& node : keys.nodes) nodes.push_back({scene.body(node.body).name, &node.keys.keys, node.parent});
    std::vector<gltf::PathLine> lines;
    std::vector<Vec3> outline;
    if (keys.nodes.size() == 1 && !keys.nodes.front().parent) {
        // One body alone, as one body's asset: its own path, or its world path when that is
        // not its own motion's (carried by a parent).
        const GltfSceneNode& node = keys.nodes.front();
        const SceneBody& body = scene.body(node.body);
        if (node.channels == GltfChannels::world && body.parent) outline = world_outline(scene, {node.body}, t0, t1);
        else outline = gltf::path_points(body.motion, options.path_line ? 32 : 8);
        if (options.path_line) lines.push_back({body.name + " path", outline, std::nullopt});
    } else {
        std::vector<std::size_t> bodies;
        for (const GltfSceneNode& node : keys.nodes) bodies.push_back(node.body);
        outline = world_outline(scene, bodies, t0, t1);
        if (options.path_line) {
            // A body's own path is in its parent's frame: the line rides on the parent's node.
            for (std::size_t n = 0; n < keys.nodes.size(); ++n) {
                const SceneBody& body = scene.body(keys.nodes[n].body);
                std::optional<std::size_t> parent;
                for (std::size_t p = 0; p < keys.nodes.size() && body.parent; ++p) {
                    if (keys.nodes[p].body == *body.parent) parent = p;
                }
                lines.push_back({body.name + " path", gltf::path_points(body.motion, 32), parent});
            }
        }
    }
    std::optional<double> box;
    if (options.mesh) box = gltf::box_size(to_metres(options.mesh_size), outline);

    gltf::Buffer buffer;
    nlohmann::ordered_json doc = gltf::gltf_document(nodes, lines, box, options, offset, info, buffer);
    if (options.binary) {
        gltf::write_glb(out, std::move(doc), buffer.bytes());
    } else {
        gltf::write_gltf_text(out, std::move(doc), buffer.bytes());
    }
    out.flush();
}

}  // namespace scriptmotion
