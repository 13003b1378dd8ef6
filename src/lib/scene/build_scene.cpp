#include <scriptmotion/motion/build_motion.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

#include "rotation/look_at_checks.hpp"
#include "rotation/rotation_builder.hpp"
#include "scene/scene_motion_bounds.hpp"
#include "spec/edit_distance.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/base/text_quote.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>
#include <unordered_map>

namespace scriptmotion {
namespace {

// The body named `name`, or a SpecError at `key` of `body` listing the bodies.
std::size_t named_body(const SceneSpec& scene, const BodySpec& body, const std::string& key, const std::string& name) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < scene.bodies.size(); ++i) {
        if (scene.bodies[i].name == name) return i;
        names.push_back(scene.bodies[i].name);
    }
    std::string message = "unknown body " + quote_text(name);
    if (auto suggestion = closest_name(name, names)) message += ", did you mean " + quote_text(*suggestion) + "?";
    body.motion.source.fail(key, message + " (the bodies are: " + quote_list(names) + ")");
}

// What body i waits for: its parent, then the body it looks at.
struct Edge {
    std::size_t to;
    const char* what;  // "is carried by" or "looks at"
    const char* key;   // the key that says so
};

std::vector<Edge> edges(const SceneBody& body) {
    std::vector<Edge> out;
    if (body.parent) out.push_back({*body.parent, "is carried by", "parent"});
    if (body.aim && body.aim->body) out.push_back({*body.aim->body, "looks at", "rotation.look_at.body"});
    return out;
}

// The evaluation order (each body after what it waits for), or a SpecError at the first body,
// in the file's order, from which a chain of parents and targets comes back to itself. A
// depth-first search with its own stack: a chain of carried bodies may be as long as the file.
std::vector<std::size_t> evaluation_order(const SceneSpec& spec, const std::vector<SceneBody>& bodies) {
    enum class Mark { none, open, done };
    std::vector<Mark> mark(bodies.size(), Mark::none);
    std::vector<std::size_t> order;
    struct Visit {
        std::size_t body;
        std::vector<Edge> out;
        std::size_t next = 0;
    };
    std::vector<Visit> stack;
    std::vector<std::pair<std::size_t, Edge>> chain;  // the edges from stack[k] to stack[k + 1], for the message
    for (std::size_t root = 0; root < bodies.size(); ++root) {
        if (mark[root] != Mark::none) continue;
        mark[root] = Mark::open;
        stack.push_back({root, edges(bodies[root])});
        while (!stack.empty()) {
            Visit& visit = stack.back();
            if (visit.next == visit.out.size()) {
                mark[visit.body] = Mark::done;
                order.push_back(visit.body);
                stack.pop_back();
                if (!chain.empty()) chain.pop_back();
                continue;
            }
            const std::size_t from = visit.body;
            const Edge e = visit.out[visit.next++];
            if (mark[e.to] == Mark::open) {
                // The cycle runs from e.to's place in the chain to here.
                chain.push_back({from, e});
                std::size_t first = 0;
                while (chain[first].first != e.to) ++first;
                // A long cycle shows its first links and how many more there are.
                std::string text;
                for (std::size_t k = first; k < chain.size() && k < first + kListLimit; ++k) {
                    text += (k == first ? quote_text(bodies[chain[k].first].name) + " " : std::string(", which ")) +
                            chain[k].second.what + " " + quote_text(bodies[chain[k].second.to].name);
                }
                if (chain.size() - first > kListLimit) text += ", ... and " + std::to_string(chain.size() - first - kListLimit) + " more links";
                const auto& [start, edge] = chain[first];
                spec.bodies[start].motion.source.fail(
                    edge.key, text + ": a body is evaluated after its parent and the body it looks at, so a chain of "
                                     "them may not come back to a body");
            }
            if (mark[e.to] == Mark::none) {
                chain.push_back({from, e});
                mark[e.to] = Mark::open;
                stack.push_back({e.to, edges(bodies[e.to])});
            }
        }
    }
    return order;
}

// Whether a built body's spec (aimed: its rotation left to the scene) builds the motion `own`
// builds: equal values (0 and -0 taken as equal).
bool same_motion(const Spec& built, const Spec& own, bool built_aimed) {
    const RotationSpec rotation = built_aimed ? RotationSpec{} : built.rotation;
    return built.length_unit == own.length_unit && built.path == own.path && built.timing == own.timing &&
           built.keys == own.keys && built.keys_parameterization == own.keys_parameterization &&
           built.keys_start_speed == own.keys_start_speed && built.keys_end_speed == own.keys_end_speed &&
           rotation == own.rotation;
}

// A hash of the fields most likely to tell motions apart, equal for specs same_motion takes as
// equal (0 and -0 hashed alike): the candidates a body's motion is compared with.
class MotionHash {
public:
    std::size_t operator()(const Spec& s) const {
        std::uint64_t h = 0xcbf29ce484222325ull;
        const auto mix = [&h](std::uint64_t v) { h = (h ^ v) * 0x100000001b3ull; h ^= h >> 29; };
        const auto number = [&mix](double x) {
            std::uint64_t bits;
            x = x == 0 ? 0.0 : x;
            std::memcpy(&bits, &x, sizeof bits);
            mix(bits);
        };
        const auto vector = [&number](const Vec3& v) { number(v.x), number(v.y), number(v.z); };
        mix(static_cast<std::uint64_t>(s.length_unit));
        mix(static_cast<std::uint64_t>(s.rotation.form));
        if (s.path) {
            mix(static_cast<std::uint64_t>(s.path->form));
            for (const Vec3& p : s.path->points) vector(p);
        }
        if (s.timing) {
            mix(static_cast<std::uint64_t>(s.timing->form));
            for (const auto& p : s.timing->points) number(p[0]), number(p[1]);
            number(s.timing->start), number(s.timing->duration);
        }
        for (const KeySpec& k : s.keys) number(k.t), vector(k.p);
        return static_cast<std::size_t>(h);
    }
};

std::string range_text(const Motion& m) { return "[" + number_text(m.start_time()) + ", " + number_text(m.end_time()) + "]"; }

}  // namespace

Scene build_scene(const SceneSpec& spec) {
    Scene scene;
    scene.name_ = spec.name;
    scene.has_bodies_ = spec.scene;
    scene.length_unit_ = spec.length_unit;
    if (spec.bodies.empty()) spec.source.fail("bodies", "expected at least one body");
    if (spec.bodies.size() > kMaxSceneBodies) {
        spec.source.fail("bodies", std::to_string(spec.bodies.size()) + " bodies are more than the " +
                                       std::to_string(kMaxSceneBodies) + " a scene may have");
    }
    // Who carries whom and who looks at what, before any motion is built.
    for (std::size_t i = 0; i < spec.bodies.size(); ++i) {
        const BodySpec& b = spec.bodies[i];
        SceneBody body;
        body.name = b.name;
        if (!b.parent.empty()) {
            if (b.parent == b.name) b.motion.source.fail("parent", "a body cannot be its own parent");
            body.parent = named_body(spec, b, "parent", b.parent);
        }
        const RotationSpec& rotation = b.motion.rotation;
        // A single-body spec's look_at point is its own motion's rotation (build_motion aims it).
        const bool single_point = !spec.scene && rotation.look_at_point;
        if (rotation.form == RotationSpec::Form::look_at && !single_point) {
            AimTarget aim;
            aim.frame = look_at_frame(rotation, b.motion.source);
            if (rotation.look_at_point) {
                aim.point = *rotation.look_at_point;
            } else {
                if (!spec.scene) {  // as build_motion says it: a single-body spec has no other body
                    b.motion.source.fail("rotation.look_at.body", "a body to look at needs a scene: this spec has no 'bodies' "
                                                                  "(give a 'point', or write the bodies under 'bodies')");
                }
                if (rotation.look_at_body == b.name) b.motion.source.fail("rotation.look_at.body", "a body cannot look at itself");
                const std::size_t target = named_body(spec, b, "rotation.look_at.body", rotation.look_at_body);
                const RotationSpec& other = spec.bodies[target].motion.rotation;
                if (other.form == RotationSpec::Form::look_at && other.look_at_body == b.name) {
                    b.motion.source.fail("rotation.look_at.body",
                                         quote_text(b.name) + " looks at " + quote_text(rotation.look_at_body) + ", whose rotation looks back at it: "
                                         "aim one of them at a point or give it another rotation");
                }
                aim.body = target;
            }
            body.aim = aim;
        }
        scene.bodies_.push_back(std::move(body));
    }
    scene.order_ = evaluation_order(spec, scene.bodies_);
    for (std::size_t i = 0; i < scene.bodies_.size(); ++i) {
        if (const std::size_t n = scene.dependencies(i).size() - 1; n > kMaxSceneDependencies) {
            spec.bodies[i].motion.source.fail(
                scene.bodies_[i].parent ? "parent" : "rotation.look_at.body",
                "the body depends on " + std::to_string(n) + " others (its parents, the body it looks at, and theirs), "
                "more than the " + std::to_string(kMaxSceneDependencies) + " a body may depend on");
        }
    }
    // Each body's own motion; a look_at body's rotation is the scene's to compute. Bodies with
    // the same path, timing and rotation (a YAML alias, equal text) share the first one's built
    // motion, unless building it warned: the warnings name the body they were found in.
    // Bodies whose motion was built, without warnings, by the hash of their motion's spec
    // (each bucket in the file's order, so the first equal one is found).
    std::unordered_map<std::size_t, std::vector<std::size_t>> built;
    const MotionHash motion_hash;
    for (std::size_t i = 0; i < spec.bodies.size(); ++i) {
        const Spec* own = &spec.bodies[i].motion;
        Spec unaimed;  // a copy only for aimed bodies: a spec holds its source map
        if (scene.bodies_[i].aim) {
            // The scene aims the body from world positions (its parents', the target's): its
            // rotation turns with time, not with the place along its own path alone.
            const auto& timing = own->timing;
            if (timing && timing->form == TimingSpec::Form::fastest &&
                (timing->fastest.max_angular_speed || timing->fastest.max_angular_acceleration)) {
                const char* key = timing->fastest.max_angular_speed ? "max_angular_speed" : "max_angular_acceleration";
                own->source.fail(std::string("timing.fastest.") + key,
                                 "a scene aims a look_at body from world positions, which move with time (its parents, its "
                                 "target), not with the place along its own path alone: angular limits need follow_path, or "
                                 "look_at a fixed point in a single-body spec");
            }
            unaimed = *own;
            unaimed.rotation = RotationSpec{};
            own = &unaimed;
        }
        std::vector<std::size_t>& bucket = built[motion_hash(*own)];
        const auto same = std::find_if(bucket.begin(), bucket.end(), [&](std::size_t k) {
            return same_motion(spec.bodies[k].motion, *own, scene.bodies_[k].aim.has_value());
        });
        if (same != bucket.end()) {
            scene.bodies_[i].motion = scene.bodies_[*same].motion;  // the path's tables are shared by copies
            scene.bodies_[i].motion_of = *same;
            continue;
        }
        scene.bodies_[i].motion_of = i;
        scene.bodies_[i].motion = build_motion(*own);
        const auto& w = scene.bodies_[i].motion.warnings();
        if (w.empty()) bucket.push_back(i);
        scene.warnings_.insert(scene.warnings_.end(), w.begin(), w.end());
    }
    // The time range: where every body is defined.
    std::size_t latest = 0, earliest = 0;
    for (std::size_t i = 1; i < scene.bodies_.size(); ++i) {
        if (scene.bodies_[i].motion.start_time() > scene.bodies_[latest].motion.start_time()) latest = i;
        if (scene.bodies_[i].motion.end_time() < scene.bodies_[earliest].motion.end_time()) earliest = i;
    }
    scene.t0_ = scene.bodies_[latest].motion.start_time();
    scene.t1_ = scene.bodies_[earliest].motion.end_time();
    if (!(scene.t1_ > scene.t0_)) {
        spec.bodies[latest].motion.source.fail(
            "", "its time range " + range_text(scene.bodies_[latest].motion) + " does not overlap the time range " +
                    range_text(scene.bodies_[earliest].motion) + " of body " + quote_text(scene.bodies_[earliest].name) +
                    ": a scene is evaluated where every body is defined (the intersection of their time ranges), "
                    "so the ranges must overlap by more than an instant");
    }
    // Every aim, over the whole range, in the order bodies depend on each other: an aimed
    // body's proven clearance bounds its rates, and so the world acceleration of what it
    // carries (scene_motion_bounds.hpp). Each evaluation computes only the bodies the aim needs.
    // Past the first 16 aims in the file, fewer samples each: a scene of hundreds of aimed
    // bodies is still checked in seconds. Failures and warnings are then given in the file's
    // order, as the first failing aim in the file stops the build.
    const std::size_t n = scene.bodies_.size();
    std::vector<std::size_t> samples(n, 0);
    for (std::size_t i = 0, aims = 0; i < n; ++i) {
        if (scene.bodies_[i].aim) samples[i] = ++aims <= 16 ? 4096 : 512;
    }
    std::vector<WorldBounds> bounds(n);
    std::vector<std::exception_ptr> failure(n);
    std::vector<std::vector<Diagnostic>> aim_warnings(n);
    std::vector<State> world(n);
    for (const std::size_t i : scene.order_) {
        bounds[i] = carried_bounds(scene, i, bounds);
        const SceneBody& body = scene.bodies_[i];
        if (!body.aim) continue;
        const std::vector<std::size_t> order = scene.evaluation_order(i);
        const auto breakpoints = scene.breakpoints(i, scene.t0_, scene.t1_, 16384);
        const WorldBounds* target = body.aim->body ? &bounds[*body.aim->body] : nullptr;
        std::optional<double> bound = bounds[i].acceleration, speed = bounds[i].speed;
        if (bound && target) bound = target->acceleration ? std::optional(*bound + *target->acceleration) : std::nullopt;
        if (speed && target) speed = target->speed ? std::optional(*speed + *target->speed) : std::nullopt;
        try {
            const auto clearance = check_look_at(
                body.aim->frame,
                [&](double t) {
                    scene.at_only(order, t, world);
                    const State& self = world[i];
                    if (!body.aim->body) return AimGeometry{self.position, body.aim->point, -self.velocity, -self.acceleration};
                    const State& other = world[*body.aim->body];
                    return AimGeometry{self.position, other.position, other.velocity - self.velocity,
                                       other.acceleration - self.acceleration};
                },
                scene.t0_, scene.t1_, breakpoints ? std::span<const double>(*breakpoints) : std::span<const double>(),
                samples[i], bound, spec.bodies[i].motion.source, "rotation.look_at", aim_warnings[i]);
            if (clearance && speed) aimed_rate_bounds(bounds[i], *clearance, *speed, *bound);
        } catch (...) {
            failure[i] = std::current_exception();
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (failure[i]) std::rethrow_exception(failure[i]);
        scene.warnings_.insert(scene.warnings_.end(), aim_warnings[i].begin(), aim_warnings[i].end());
    }
    return scene;
}

Scene single_body_scene(const Motion& motion) {
    Scene scene;
    scene.name_ = motion.name();
    scene.has_bodies_ = false;
    scene.length_unit_ = motion.length_unit();
    scene.bodies_.push_back({motion.name(), std::nullopt, motion, std::nullopt});
    scene.order_ = {0};
    scene.t0_ = motion.start_time();
    scene.t1_ = motion.end_time();
    return scene;
}

}  // namespace scriptmotion
