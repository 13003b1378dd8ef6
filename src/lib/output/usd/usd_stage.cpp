// A scene's USD stage (output/usd.hpp): the prim hierarchy of the glTF scene writer, the
// states of each prim at its key times in the frame of its xform, converted to stage units.

#include "output/gltf/gltf_document.hpp"
#include "output/usd/usd_keys.hpp"
#include "output/usd/usd_orient.hpp"

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/output/gltf_scene.hpp>
#include <scriptmotion/output/usd.hpp>
#include <scriptmotion/rotation/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace scriptmotion {
namespace {

// One prim: the body it carries, the prim it is a child of, and whether its xform follows
// the body's world state or its state in its parent's frame.
struct PrimPlan {
    std::size_t body = 0;
    std::optional<std::size_t> parent;  // index into the plan
    SceneFrame frame = SceneFrame::world;
};

// Every body in the hierarchy (a look_at body a root prim with its world motion, as the glTF
// scene writer's nodes), or one body alone.
std::vector<PrimPlan> layout(const Scene& scene, const UsdOptions& options) {
    std::vector<PrimPlan> plan;
    if (options.body) {
        if (*options.body >= scene.size()) throw ArgumentError({"the scene has no body " + std::to_string(*options.body)});
        plan.push_back({*options.body, std::nullopt, options.frame});
        return plan;
    }
    for (std::size_t i = 0; i < scene.size(); ++i) {
        const SceneBody& body = scene.body(i);
        if (body.aim || !body.parent) plan.push_back({i, std::nullopt, SceneFrame::world});
        else plan.push_back({i, body.parent, SceneFrame::parent});  // bodies come after their parents' (Scene::order)
    }
    return plan;
}

class StageBuilder {
public:
    StageBuilder(const Scene& scene, const UsdOptions& options)
        : scene_(scene), options_(options), plan_(layout(scene, options)),
          to_stage_(scene.length_unit(), options.length_unit.value_or(scene.length_unit())),
          stage_(usd::stage_metadata(options.length_unit.value_or(scene.length_unit()), options.z_up,
                                     options.time_codes_per_second)) {
        std::vector<std::string> names;
        for (const PrimPlan& p : plan_) names.push_back(scene.body(p.body).name);
        const std::vector<std::string> prims = usd_prim_names(names);
        std::vector<std::string> cubes;
        for (const std::string& prim : prims) cubes.push_back(prim + "_box");
        cubes = usd_prim_names(cubes, prims);
        for (std::size_t n = 0; n < plan_.size(); ++n) {
            UsdBody body;
            body.prim = prims[n];
            body.cube = cubes[n];
            body.parent = plan_[n].parent;
            stage_.bodies.push_back(std::move(body));
        }
    }

    std::size_t size() const { return plan_.size(); }
    SceneFrame frame(std::size_t n) const { return plan_[n].frame; }
    std::size_t body_of(std::size_t n) const { return plan_[n].body; }
    std::optional<std::size_t> parent(std::size_t n) const { return plan_[n].parent; }
    std::size_t keys(std::size_t n) const { return stage_.bodies[n].time_codes.size(); }

    // Appends prim n's key at time t from `state` (in the prim's frame).
    void add(std::size_t n, double t, const State& state) {
        usd::append_key(stage_.bodies[n], stage_.time_codes_per_second, to_stage_, t, state);
    }

    UsdStage finish() {
        usd::set_time_range(stage_);
        const double tcps = stage_.time_codes_per_second;
        if (options_.mesh) stage_.cube_size = to_stage_(cube_size(stage_.start_time_code / tcps, stage_.end_time_code / tcps));
        return std::move(stage_);
    }

private:
    // The Cube's longest edge [scene units]: --mesh-size, else 5% of the bounding-box diagonal
    // of the bodies' world positions at 257 times over [t0, t1] (as glTF's box).
    double cube_size(double t0, double t1) const {
        if (options_.mesh_size > 0) return options_.mesh_size;
        constexpr int kTimes = 257;
        std::vector<State> world(scene_.size());
        std::vector<SampleHint> hints(scene_.size());
        std::vector<Vec3> outline;
        for (int k = 0; k < kTimes; ++k) {
            scene_.at(k + 1 == kTimes ? t1 : t0 + (t1 - t0) * k / (kTimes - 1), world, hints);
            for (const PrimPlan& p : plan_) outline.push_back(world[p.body].position);
        }
        return gltf::box_size(0, outline);
    }

    const Scene& scene_;
    UsdOptions options_;
    std::vector<PrimPlan> plan_;
    LengthConversion to_stage_;
    UsdStage stage_;
};

}  // namespace

void check_usd_key_count(std::size_t keys) {
    if (keys > kMaxUsdKeys) {
        throw ArgumentError({"USD output keeps the stage in memory, so it takes at most " + std::to_string(kMaxUsdKeys) +
                             " keys over all its bodies, and " + std::to_string(keys) +
                             " were asked for: sample less densely, give --tolerance, or write csv or json"});
    }
}

UsdStage usd_stage_at(const Scene& scene, const SampleTimes& times, const UsdOptions& options, Progress* progress) {
    StageBuilder builder(scene, options);
    if (times.size() < 2) throw ArgumentError({"a USD stage needs at least two sample times"});
    const double total = double(times.size()) * double(builder.size());
    check_usd_key_count(total > double(kMaxUsdKeys) ? kMaxUsdKeys + 1 : times.size() * builder.size());
    SceneSampler world(scene, SceneFrame::world, options.step), parent(scene, SceneFrame::parent, options.step);
    std::vector<State> world_states(scene.size()), parent_states(scene.size());
    bool any_parent = false;
    for (std::size_t n = 0; n < builder.size(); ++n) any_parent = any_parent || builder.frame(n) == SceneFrame::parent;
    for (std::size_t k = 0; k < times.size(); ++k) {
        const double t = times[k];
        if (k > 0 && !(t > times[k - 1])) {
            throw ArgumentError({"USD time samples must increase: t = " + number_text(t) + " is not after " +
                                 number_text(times[k - 1])});
        }
        world.next(t, world_states);
        if (any_parent) parent.next(t, parent_states);
        for (std::size_t n = 0; n < builder.size(); ++n) {
            const auto& states = builder.frame(n) == SceneFrame::parent ? parent_states : world_states;
            builder.add(n, t, states[builder.body_of(n)]);
        }
        if ((k + 1) % 64 == 0 || k + 1 == times.size()) advance(progress, double(k + 1), double(times.size()));
    }
    return builder.finish();
}

UsdStage usd_stage_within(const Scene& scene, double t0, double t1, double tolerance, std::size_t max_keys,
                          const UsdOptions& options, Progress* progress) {
    StageBuilder builder(scene, options);
    GltfSceneSelection selection;
    selection.body = options.body;
    selection.frame = options.frame;
    max_keys = std::min(max_keys, kMaxUsdKeys);
    ProgressPart planning(progress, 0, 2), prims(progress, 1, 2);
    const GltfSceneKeys keys =
        gltf_scene_keys_within(scene, t0, t1, tolerance, GltfInterpolation::linear, max_keys, selection, planning.get());
    // The planner's nodes are the prims, in the same order (the same layout). Each prim's
    // states at its planned times, in the frame of its xform.
    const std::size_t n = builder.size();
    std::vector<std::vector<double>> times(n);
    std::vector<double> reach(n, 0);  // the largest |translate| of each prim [scene units]
    std::vector<State> states(scene.size());
    for (std::size_t p = 0; p < n; ++p) {
        const GltfSceneNode& node = keys.nodes[p];
        SceneSampler sampler(scene, builder.frame(p), options.step);
        for (const GltfKey& key : node.keys.keys) {
            times[p].push_back(node.keys.report.time_offset + key.time);
            sampler.next(times[p].back(), states);
            reach[p] = std::max(reach[p], norm(states[builder.body_of(p)].position));
        }
    }
    // A prim's orient error (what USD makes of it against the slerp the planner assumed) turns
    // its descendants' positions by as much: the limit is shared out over their reach. A prim
    // that carries none is split only where USD's reading is beyond the tolerance itself.
    std::vector<double> lever(n, 0);
    for (std::size_t p = n; p-- > 0;) {
        for (std::optional<std::size_t> a = builder.parent(p); a; a = builder.parent(*a)) lever[*a] += reach[p];
    }
    std::size_t total = 0;
    for (std::size_t p = 0; p < n; ++p) {
        SceneSampler sampler(scene, builder.frame(p), options.step);
        const auto at = [&](double t) {
            sampler.next(t, states);
            return states[builder.body_of(p)];
        };
        const double limit = tolerance / (16 * (1 + lever[p]));
        // Whether USD's reading of the interval's orient is off: by more than `limit` from the
        // slerp, and, for a prim that carries no other, from the exact rotation by more than
        // the tolerance itself at one of 1/4, 1/2, 3/4 (the planner's checks).
        const auto off = [&](const State& a, const State& b) {
            if (usd::orient_deviation(a.orientation, b.orientation) <= limit) return false;
            if (lever[p] > 0) return true;
            for (int i = 1; i <= 3; ++i) {
                const double alpha = i / 4.0;
                const State exact = at(a.time + (b.time - a.time) * alpha);
                const Quat read = usd::gf_rotation(usd::gf_slerp(alpha, a.orientation, b.orientation));
                if (rotation_angle(read, exact.orientation) > tolerance) return true;
            }
            return false;
        };
        State left = at(times[p].front());
        builder.add(p, left.time, left);
        std::vector<State> pending;
        for (std::size_t k = 1; k < times[p].size(); ++k) {
            pending.push_back(at(times[p][k]));
            while (!pending.empty()) {
                const State right = pending.back();
                const double mid = left.time + (right.time - left.time) / 2;
                if (!off(left, right) || !(mid > left.time && mid < right.time)) {
                    builder.add(p, right.time, right);
                    left = right;
                    pending.pop_back();
                } else {
                    pending.push_back(at(mid));
                }
                if (total + builder.keys(p) + pending.size() > max_keys) {
                    throw ArgumentError({parameter("tolerance"), " " + number_text(tolerance) + " needs more than " +
                                             std::to_string(max_keys) + " keys in all the stage's prims (raise the tolerance, or ",
                                         parameter("max_keys"), " up to USD's limit of " + std::to_string(kMaxUsdKeys) + " keys)"});
                }
            }
        }
        total += builder.keys(p);
        advance(prims.get(), double(p + 1), double(n));
    }
    return builder.finish();
}

}  // namespace scriptmotion
