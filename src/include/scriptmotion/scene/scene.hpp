#pragma once
// A scene: several scripted bodies in one spec, bodies carried by bodies (`parent`) and
// bodies aimed at points or bodies (`rotation.look_at`), with the exact composed state of
// each (composition.hpp; scriptmotion-spec(5) SCENES).
//
// build_scene() checks the scene's rules and builds every body's own motion; the result is
// immutable. Scene::at() evaluates the bodies in dependency order (a body after its parent and
// after the body it looks at) and never allocates once prepare() has run. The scene's time
// range is the intersection of its bodies' ranges, so that every body is evaluated where its
// own motion is defined; at() clamps t into it.

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/time_range.hpp>
#include <scriptmotion/base/units.hpp>
#include <scriptmotion/motion/motion.hpp>
#include <scriptmotion/rotation/look_at.hpp>

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace scriptmotion {

struct SceneSpec;

/// The most bodies a scene may have, and the most other bodies one body's state may depend on
/// (its chain of parents and look_at targets): bounds on the cost of building and checking.
inline constexpr std::size_t kMaxSceneBodies = 5000;
inline constexpr std::size_t kMaxSceneDependencies = 64;

/// What a look_at body aims at: a fixed point, or another body's world position.
struct AimTarget {
    LookAtFrame frame;
    std::optional<std::size_t> body;  ///< the target body's index; none: `point`
    Vec3 point;                       ///< world frame [L], when body is none
};

/// One body of a scene.
struct SceneBody {
    std::string name;
    std::optional<std::size_t> parent;  ///< index of the body that carries it; none: the world
    /// Its own motion, in the parent's frame (the world's when it has none). For a look_at body
    /// the rotation of this motion is the identity: the scene aims it from world positions (a
    /// single-body spec's look_at point is built into its motion, and aim is none).
    Motion motion;
    std::optional<AimTarget> aim;       ///< rotation.look_at
    /// The body whose built motion this one's is (the same path, timing and rotation: a copy
    /// sharing its tables), or its own index: equal values give equal own motions.
    std::size_t motion_of = 0;
};

/// An immutable, ready-to-sample scene.
class Scene {
public:
    /// The bodies in the file's order.
    std::span<const SceneBody> bodies() const { return bodies_; }
    std::size_t size() const { return bodies_.size(); }
    const SceneBody& body(std::size_t i) const { return bodies_[i]; }
    /// The index of the body named `name`, if there is one.
    std::optional<std::size_t> find(std::string_view name) const;
    /// The order at() evaluates the bodies in: each after its parent and its look_at target.
    std::span<const std::size_t> order() const { return order_; }

    const std::string& name() const { return name_; }
    /// False for a single-body spec (no `bodies`): a scene of one body whose output and messages
    /// are one body's (no body column; "the motion's time range").
    bool has_bodies() const { return has_bodies_; }
    /// What messages call the time range: "the scene's", or "the motion's" for a single-body spec.
    std::string_view time_range_name() const { return has_bodies_ ? "the scene's" : "the motion's"; }
    LengthUnit length_unit() const { return length_unit_; }
    double start_time() const { return t0_; }  ///< the latest of the bodies' start times [T]
    double end_time() const { return t1_; }    ///< the earliest of the bodies' end times [T]
    /// [start_time(), end_time()].
    TimeWindow time_range() const { return {t0_, t1_}; }

    /// The world state of every body at t (clamped into [start_time(), end_time()]); out[i] is
    /// body i's. Throws std::invalid_argument unless out.size() == size().
    void at(double t, std::span<State> out) const;
    /// The same, warm-started per body from hints (hints.size() == size()).
    void at(double t, std::span<State> out, std::span<SampleHint> hints) const;
    /// The world states and, in own, each body's state in its parent's frame (its own motion's;
    /// for a look_at body with a parent, its world rotation seen from the parent). A body with
    /// no parent has own == world.
    void at(double t, std::span<State> world, std::span<State> own, std::span<SampleHint> hints) const;

    /// The times in (t0, t1) where body i's world state is not smooth: its own motion's
    /// breakpoints and those of every body it depends on (its parents, its target and theirs).
    std::vector<double> breakpoints(std::size_t i, double t0, double t1) const;
    /// The same, or nullopt as soon as there are more than max_count.
    std::optional<std::vector<double>> breakpoints(std::size_t i, double t0, double t1, std::size_t max_count) const;
    /// The bodies body i's world state depends on, i first, then in no set order.
    std::vector<std::size_t> dependencies(std::size_t i) const;
    /// dependencies(i) in the order at() evaluates them (i last): what at_only() takes.
    std::vector<std::size_t> evaluation_order(std::size_t i) const;
    /// The world states of the bodies in `order` alone (an evaluation_order(i): a set closed
    /// under dependencies, in at()'s order) into their slots of world, warm-started from their
    /// hints (hints may be empty: no warm start); the other slots are left as they are. The same
    /// bits as at() for those bodies, at a cost that grows with order.size(), not size().
    void at_only(std::span<const std::size_t> order, double t, std::span<State> world,
                 std::span<SampleHint> hints = {}) const;

    /// prepare() of every body's motion: at() then never allocates.
    void prepare() const;
    /// Warnings found while building, every body's (their key paths name the body).
    const std::vector<Diagnostic>& warnings() const { return warnings_; }

private:
    friend Scene build_scene(const SceneSpec& spec);
    friend Scene single_body_scene(const Motion& motion);
    // at(): own may be world itself (then only the world states are written); hints may be null.
    void evaluate(double t, std::span<State> world, std::span<State> own, SampleHint* hints) const;
    // Body i's world state from its own (own's rotation becomes the parent-frame one of a
    // look_at body) and the world states of the bodies before it in order.
    State world_state(std::size_t i, State& own, std::span<const State> world) const;
    // The same from the parent's and the target's world states (null where body i has none).
    State world_state(std::size_t i, State& own, const State* parent_world, const State* target_world) const;
    friend class SceneStates;

    std::string name_;
    bool has_bodies_ = true;
    LengthUnit length_unit_ = LengthUnit::m;
    std::vector<SceneBody> bodies_;
    std::vector<std::size_t> order_;
    double t0_ = 0, t1_ = 0;
    std::vector<Diagnostic> warnings_;
};

/// Checks the scene's rules (scriptmotion-spec(5) SCENES) and every body's, and builds the
/// scene. A single-body spec gives a scene of one body. Throws SpecError: an unknown parent
/// or target, a chain of parents and targets that comes back to a body, bodies whose time
/// ranges do not overlap, a look_at that is undefined somewhere in the range.
Scene build_scene(const SceneSpec& spec);

/// The scene of one body that build_scene makes of a single-body spec, from its built motion:
/// the scene and its body named after the motion, its warnings not repeated.
Scene single_body_scene(const Motion& motion);

}  // namespace scriptmotion
