// The keys of a scene's glTF nodes (output/gltf_scene.hpp): each node planned on what its
// channels follow, then every body's world curve composed as a viewer composes the nodes'
// interpolated transforms and measured against the exact world state, the local tolerances
// of a chain halved while its body's world error is over the tolerance.

#include "output/gltf/key_planner.hpp"
#include "output/gltf/scene_sources.hpp"
#include "output/gltf/viewer_curve.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/output/gltf_scene.hpp>
#include <scriptmotion/rotation/rotation.hpp>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <optional>
#include <string>

namespace scriptmotion {
namespace {

using gltf::IntervalError;

// Every body in the hierarchy (node i carries body i), or one body alone as a root node.
std::vector<GltfSceneNode> layout(const Scene& scene, const GltfSceneSelection& selection) {
    std::vector<GltfSceneNode> nodes;
    if (selection.body) {
        if (*selection.body >= scene.size()) throw ArgumentError({"the scene has no body " + std::to_string(*selection.body)});
        GltfSceneNode node;
        node.body = *selection.body;
        node.channels = selection.frame == SceneFrame::parent ? GltfChannels::parent : GltfChannels::world;
        nodes.push_back(node);
        return nodes;
    }
    for (std::size_t i = 0; i < scene.size(); ++i) {
        const SceneBody& body = scene.body(i);
        GltfSceneNode node;
        node.body = i;
        // A look_at body's rotation is aimed in the world: it is a root node with its world motion.
        if (body.aim) node.channels = GltfChannels::world;
        else node.parent = body.parent;
        nodes.push_back(node);
    }
    return nodes;
}

// The viewer's pose of one node at t (clamped into its keys' span), in metres.
struct Pose {
    Vec3 position;
    Quat orientation;
};
Pose viewer_pose(const std::vector<GltfKey>& keys, double t, GltfInterpolation interpolation) {
    auto it = std::upper_bound(keys.begin(), keys.end(), t, [](double v, const GltfKey& k) { return v < k.time; });
    std::size_t k = it == keys.begin() ? 0 : static_cast<std::size_t>(it - keys.begin()) - 1;
    k = std::min(k, keys.size() - 2);
    return {gltf::viewer_translation(keys[k], keys[k + 1], t, interpolation),
            gltf::viewer_rotation(keys[k], keys[k + 1], t, interpolation)};
}

// Measures node n's world curve as a viewer composes its chain, against the exact states: the
// node's body and what it depends on alone, shared through `states` with the other nodes. A
// parent node's chain key times and its composed viewer poses are kept for its children, so
// that measuring a node costs its own samples, not its samples times its depth.
class WorldMeter {
public:
    WorldMeter(SceneStates& states, const std::vector<GltfSceneNode>& nodes, GltfInterpolation interpolation, double time_offset)
        : states_(&states), nodes_(&nodes), interpolation_(interpolation), time_offset_(time_offset),
          from_metres_(LengthUnit::m, states.scene().length_unit()), to_metres_(states.scene().length_unit(), LengthUnit::m),
          is_parent_(nodes.size(), false), chain_times_(nodes.size()), poses_(kPoseSlots) {
        for (const GltfSceneNode& node : nodes)
            if (node.parent) is_parent_[*node.parent] = true;
    }

    IntervalError measure(std::size_t n) {
        const std::vector<double>& times = chain_times(n);
        IntervalError worst;
        const GltfSceneNode& node = (*nodes_)[n];
        for (std::size_t k = 0; k + 1 < times.size(); ++k) {
            for (int i = 1; i <= 3; ++i) {
                const double t = times[k] + (times[k + 1] - times[k]) * i / 4;
                const SceneStates::Pair states = states_->at(node.body, time_offset_ + t);
                const State& exact = node.channels == GltfChannels::parent ? states.own : states.world;
                const Pose pose = world_pose(n, t);
                IntervalError e;
                e.position = from_metres_(norm(gltf::converted(to_metres_, exact.position) - pose.position));
                e.rotation = rotation_angle(exact.orientation, normalized(pose.orientation));
                e.position_time = e.rotation_time = time_offset_ + t;
                worst.merge(e);
            }
        }
        if (!is_parent_[n]) chain_times_[n].reset();
        return worst;
    }

private:
    static constexpr std::size_t kPoseSlots = 1 << 14;
    struct PoseSlot {
        std::size_t node = static_cast<std::size_t>(-1);
        double time = 0;
        Pose pose;
    };

    // The key times of node n and its ancestors, sorted, each once: its parent's merged with its own.
    const std::vector<double>& chain_times(std::size_t n) {
        if (chain_times_[n]) return *chain_times_[n];
        const std::vector<GltfKey>& keys = (*nodes_)[n].keys.keys;
        std::vector<double> own(keys.size());
        for (std::size_t k = 0; k < keys.size(); ++k) own[k] = keys[k].time;
        std::sort(own.begin(), own.end());
        own.erase(std::unique(own.begin(), own.end()), own.end());
        std::vector<double> out;
        if (const auto parent = (*nodes_)[n].parent) {
            const std::vector<double>& above = chain_times(*parent);
            out.reserve(above.size() + own.size());
            std::set_union(above.begin(), above.end(), own.begin(), own.end(), std::back_inserter(out));
        } else {
            out = std::move(own);
        }
        chain_times_[n] = std::move(out);
        return *chain_times_[n];
    }

    // The viewer's composition of node n's chain at t, from the root down.
    Pose world_pose(std::size_t n, double t) {
        PoseSlot* slot = nullptr;
        if (is_parent_[n]) {
            slot = &poses_[slot_hash(n, t) & (kPoseSlots - 1)];
            if (slot->node == n && slot->time == t) return slot->pose;
        }
        const GltfSceneNode& node = (*nodes_)[n];
        const Pose above = node.parent ? world_pose(*node.parent, t) : Pose{{0, 0, 0}, Quat{}};
        const Pose local = viewer_pose(node.keys.keys, t, interpolation_);
        const Pose out{above.position + rotate(above.orientation, local.position), above.orientation * local.orientation};
        if (slot) *slot = {n, t, out};
        return out;
    }

    SceneStates* states_;
    const std::vector<GltfSceneNode>* nodes_;
    GltfInterpolation interpolation_;
    double time_offset_;
    LengthConversion from_metres_, to_metres_;
    std::vector<bool> is_parent_;
    std::vector<std::optional<std::vector<double>>> chain_times_;  // while a child may need them
    std::vector<PoseSlot> poses_;
};

// Measures the nodes n with measured[n] false (all of them when it is empty), and marks them.
void measure_nodes(SceneStates& states, GltfSceneKeys& out, GltfInterpolation interpolation, double time_offset,
                   std::vector<bool>& measured) {
    WorldMeter meter(states, out.nodes, interpolation, time_offset);
    measured.resize(out.nodes.size(), false);
    for (std::size_t n = 0; n < out.nodes.size(); ++n) {
        if (measured[n]) continue;
        measured[n] = true;
        const IntervalError e = meter.measure(n);
        GltfReport& r = out.nodes[n].world;
        r = out.nodes[n].keys.report;
        r.position_error = e.position;
        r.position_error_time = e.position_time;
        r.rotation_error = e.rotation;
        r.rotation_error_time = e.rotation_time;
    }
}

// A scene of one body not aimed by look_at (a single-body spec): its node follows its own
// motion as a root, so the node's curve is its world curve and the planner's report is the
// world report; no tolerance needs tightening.
bool lone_motion(const Scene& scene) { return scene.size() == 1 && !scene.body(0).aim; }

std::size_t key_count(const GltfSceneKeys& keys) {
    std::size_t total = 0;
    for (const GltfSceneNode& node : keys.nodes) total += node.keys.keys.size();
    return total;
}

// The largest |translation| of a node's keys, in the scene's length unit.
double reach(const GltfSceneNode& node, const LengthConversion& from_metres) {
    double r = 0;
    for (const GltfKey& key : node.keys.keys)
        r = std::max(r, norm(Vec3{key.translation[0], key.translation[1], key.translation[2]}));
    return from_metres(r);
}

}  // namespace

GltfSceneKeys gltf_scene_keys_at(const Scene& scene, const SampleTimes& times, GltfInterpolation interpolation,
                                 const GltfSceneSelection& selection, Progress* progress) {
    GltfSceneKeys out;
    out.nodes = layout(scene, selection);
    // Every node has a key at every time: the limit counts keys, before any is made.
    check_gltf_key_count(times.size() * out.nodes.size());  // (both are far below 2^32)
    std::vector<double> key_times;
    key_times.reserve(times.size());
    double offset = 0;
    for (std::size_t k = 0; k < times.size(); ++k) gltf::append_key_time(key_times, offset, times[k]);
    if (key_times.size() < 2) throw ArgumentError({"glTF animation needs at least two sample times"});
    out.local_tolerance.assign(out.nodes.size(), 0);
    SceneStates states(scene);
    for (GltfSceneNode& node : out.nodes) {
        const auto source = gltf::node_source(states, node.body, node.channels);
        node.keys = gltf::keys_at(*source, key_times, offset, interpolation);
        if (lone_motion(scene)) node.world = node.keys.report;
        advance(progress, double(&node - out.nodes.data() + 1), double(out.nodes.size() + 1));
    }
    std::vector<bool> measured;
    if (!lone_motion(scene)) measure_nodes(states, out, interpolation, offset, measured);
    advance(progress, 1, 1);
    return out;
}

GltfSceneKeys gltf_scene_keys_within(const Scene& scene, double t0, double t1, double tolerance,
                                     GltfInterpolation interpolation, std::size_t max_keys,
                                     const GltfSceneSelection& selection, Progress* progress) {
    if (!(tolerance > 0) || !std::isfinite(tolerance)) throw ArgumentError({"the tolerance must be a positive number"});
    GltfSceneKeys out;
    out.nodes = layout(scene, selection);
    const std::size_t n = out.nodes.size();
    SceneStates states(scene);
    std::vector<std::unique_ptr<gltf::KeySource>> sources;
    for (const GltfSceneNode& node : out.nodes) sources.push_back(gltf::node_source(states, node.body, node.channels));
    const auto too_many = [&] {
        return ArgumentError({parameter("tolerance"), " " + number_text(tolerance) + " needs more than " +
                                  std::to_string(max_keys) + " keys in all the scene's nodes (raise the tolerance, or ",
                              parameter("max_keys"), " up to glTF's limit of " + std::to_string(kMaxGltfKeys) + " keys)"});
    };
    // Each node is planned within what the others leave of max_keys, so that the keys in
    // memory never pass it, whatever the number of nodes. A node whose last plan is known to
    // give the same keys at its new tolerance and budget keeps them (a deep chain's nodes at
    // float32 resolution are tightened round after round to no effect); plan() says whether
    // the keys were planned anew.
    std::size_t total = 0;
    std::vector<std::optional<gltf::PlanStability>> stable(n);
    std::vector<std::size_t> breakpoint_budget(n, static_cast<std::size_t>(-1));  // the least that took them
    const auto plan = [&](std::size_t i) {
        total -= out.nodes[i].keys.keys.size();
        const std::size_t budget = max_keys - std::min(max_keys, total);
        if (budget < 2) throw too_many();
        bool planned = true;
        try {
            if (stable[i] && out.local_tolerance[i] >= stable[i]->lowest_tolerance && stable[i]->peak_keys <= budget) {
                // The breakpoints, as the plan would take them (and throw), unless a budget as
                // large already took them.
                if (budget < breakpoint_budget[i]) gltf::breakpoints(*sources[i], t0, t1, budget);
                breakpoint_budget[i] = std::min(breakpoint_budget[i], budget);
                planned = false;
            } else {
                gltf::PlanStability stability;
                out.nodes[i].keys = gltf::keys_within(*sources[i], t0, t1, out.local_tolerance[i], interpolation, budget,
                                                      nullptr, &stability);
                stable[i] = stability;
                breakpoint_budget[i] = budget;
            }
        } catch (const ArgumentError&) {
            if (budget < max_keys) throw too_many();
            throw;
        }
        total += out.nodes[i].keys.keys.size();
        return planned;
    };
    out.local_tolerance.assign(n, tolerance);
    if (lone_motion(scene)) {
        out.nodes.front().keys = gltf::keys_within(*sources.front(), t0, t1, tolerance, interpolation, max_keys, progress);
        out.nodes.front().world = out.nodes.front().keys.report;
        return out;
    }
    for (std::size_t i = 0; i < n; ++i) { plan(i); advance(progress, double(i + 1), double(n)); }
    const double offset = out.nodes.front().keys.report.time_offset;
    const LengthConversion from_metres(LengthUnit::m, scene.length_unit());
    constexpr int kMaxRounds = 30;  // a chain's tolerances end at most 2^-30 of the tolerance
    std::vector<bool> measured;  // a node's world report stays while its chain's keys do
    for (;;) {
        if (key_count(out) > max_keys) throw too_many();
        measure_nodes(states, out, interpolation, offset, measured);
        std::vector<double> tightened = out.local_tolerance;
        std::vector<double> reaches(n);  // once per node, not once per chain it is in
        for (std::size_t i = 0; i < n; ++i) reaches[i] = reach(out.nodes[i], from_metres);
        std::vector<bool> over(n, false);  // a node of a chain whose body's world error is over
        for (std::size_t i = 0; i < n; ++i) {
            // The chain's reach, summed from the node up (a walk of additions, no allocation).
            double scale = 0;
            std::size_t depth = 0;
            for (std::optional<std::size_t> c = i; c; c = out.nodes[*c].parent, ++depth) scale += reaches[*c];
            // Float32 rounding of every node's values in the chain, which more keys cannot reduce.
            const GltfReport& w = out.nodes[i].world;
            const bool within = w.position_error <= std::max(tolerance, gltf::kPositionFloor * scale) &&
                                w.rotation_error <= std::max(tolerance, gltf::kRotationFloor * double(depth));
            if (within) continue;
            // Up the chain to the first node already marked, whose ancestors are too.
            for (std::optional<std::size_t> c = i; c && !over[*c]; c = out.nodes[*c].parent) {
                over[*c] = true;
                tightened[*c] = out.local_tolerance[*c] / 2;
            }
        }
        if (tightened == out.local_tolerance || out.rounds == kMaxRounds) break;
        ++out.rounds;
        std::vector<bool> replanned(n, false);
        for (std::size_t i = 0; i < n; ++i) {
            if (tightened[i] == out.local_tolerance[i]) continue;
            out.local_tolerance[i] = tightened[i];
            replanned[i] = plan(i);
        }
        // A node's world report stays unless a node of its chain has new keys.
        std::vector<signed char> stale(n, -1);  // -1: not yet known
        const auto chain_replanned = [&](auto&& self, std::size_t i) -> bool {
            if (stale[i] < 0) stale[i] = replanned[i] || (out.nodes[i].parent && self(self, *out.nodes[i].parent));
            return stale[i] > 0;
        };
        for (std::size_t i = 0; i < n; ++i) {
            if (chain_replanned(chain_replanned, i)) measured[i] = false;
        }
    }
    return out;
}

}  // namespace scriptmotion
