#pragma once
// glTF 2.0 and GLB output of a scene (scriptmotion(1) "glTF options", scenes): one node per
// body, the scene's hierarchy as glTF parent-child nodes, all in one animation.
//
// A body with a parent and no look_at is a child node of its parent's node, its translation
// and rotation channels its own motion (SceneBody::motion, in the parent's frame). A look_at
// body is a root node, its channels its world motion (Scene::at: the position composed through
// its parents, the rotation aimed); its children stay its children. A body with neither is a
// root node whose own motion is its world motion. A viewer composes the nodes' interpolated
// transforms, so a body's world curve in the viewer is the product of its chain's curves.

#include <scriptmotion/base/progress.hpp>
#include <scriptmotion/output/gltf.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/scene/scene_sampling.hpp>
#include <scriptmotion/scene/scene.hpp>

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <vector>

namespace scriptmotion {

/// What one node of a scene's asset follows.
enum class GltfChannels {
    own,    ///< the body's own motion, in its parent node's frame
    world,  ///< the body's world motion (a root node)
    parent, ///< the body's state in its parent's frame (Scene::at's `own`), as a root node (--body --frame parent)
};

/// One animated node: the body it carries, its keys and the node it is a child of.
struct GltfSceneNode {
    std::size_t body = 0;                ///< index into Scene::bodies()
    std::optional<std::size_t> parent;   ///< index into GltfSceneKeys::nodes; none: a root node
    GltfChannels channels = GltfChannels::own;
    GltfKeys keys;                       ///< keys.report: the node's channels against what they follow
    /// The body's world curve as a viewer composes it (this node's and its ancestors'
    /// interpolated transforms), against the exact world state (Scene::at; for
    /// GltfChannels::parent, the state in the parent's frame), at 1/4, 1/2 and 3/4 of every
    /// interval between consecutive key times of the chain. keys and hold_key are this node's.
    GltfReport world;
};

/// The nodes of a scene's asset, a parent before its children, and the tolerance each
/// node's keys were planned for (0: keys at given times).
struct GltfSceneKeys {
    std::vector<GltfSceneNode> nodes;
    std::vector<double> local_tolerance;  ///< per node (gltf_scene_keys_within)
    std::size_t rounds = 0;               ///< how many times the tolerances were tightened
};

/// Which bodies the asset carries: every body in the hierarchy, or one body alone as a root
/// node with its world motion (or, with SceneFrame::parent, its state in its parent's frame).
struct GltfSceneSelection {
    std::optional<std::size_t> body;  ///< none: every body
    SceneFrame frame = SceneFrame::world;
};

/// The keys of every node at `times` (within the scene's range, increasing in float32): the
/// same key times for every node. Throws ArgumentError as make_gltf_writer's write() does
/// (float32 times not increasing, past kMaxGltfKeys) or when there are fewer than two times.
/// `progress`, when given, is told the nodes done (keys_at then the measure, as one node).
GltfSceneKeys gltf_scene_keys_at(const Scene& scene, const SampleTimes& times, GltfInterpolation interpolation,
                                 const GltfSceneSelection& selection = {}, Progress* progress = nullptr);

/// The keys in [t0, t1] (within the scene's range) for which every body's world curve, as a
/// viewer composes it, stays within `tolerance` of its exact world state (length units for
/// position, radians for rotation) at 1/4, 1/2 and 3/4 of the intervals between the chain's
/// key times, or within float32 resolution. Each node's keys are planned on what its channels
/// follow (gltf_keys_within, its breakpoints from Scene::breakpoints for a world node) with a
/// local tolerance, first `tolerance`, halved for every node of a body's chain while that
/// body's world error is over it. Throws ArgumentError past max_keys keys in all. `progress`,
/// when given, is told the first planning of the nodes (a lone motion's: its time planned);
/// the rounds of tightening after it are not counted.
GltfSceneKeys gltf_scene_keys_within(const Scene& scene, double t0, double t1, double tolerance,
                                     GltfInterpolation interpolation, std::size_t max_keys,
                                     const GltfSceneSelection& selection = {}, Progress* progress = nullptr);

/// Writes the asset of `keys`: node i is keys.nodes[i], named after its body, carrying a box
/// (options.mesh_size, default 5% of the bounding-box diagonal of every body's world
/// positions at 257 times evenly over the keys' span; with one body alone, of its path as for
/// one body); with options.path_line each body's own path as a line in its parent's node (a
/// root line for a body without a parent; with one body alone, its world path at 257 times);
/// the scene and the animation named info.name. Throws ArgumentError as write_gltf does.
void write_gltf_scene(std::ostream& out, const Scene& scene, const GltfSceneKeys& keys, const GltfOptions& options,
                      const DocumentInfo& info);

}  // namespace scriptmotion
