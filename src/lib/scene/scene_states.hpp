#pragma once
// A scene's states memoised per (body, time), so that the bodies other bodies depend on (parents,
// look_at targets) are evaluated once per time however many bodies need them: what makes info's
// and the glTF planner's cost grow with the bodies, not with bodies times depth. The states are
// Scene::at's bits (a warm start does not change them), in any order of requests.

#include <scriptmotion/scene/scene.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace scriptmotion {

/// The hash of a table slot for (index i, time t): SplitMix64's finaliser, so that every bit of
/// t reaches the low bits (a product alone leaves them to t's low bits, all 0 for times like
/// 0.75, and every time of a body took one slot).
std::uint64_t slot_hash(std::size_t i, double t);

/// Body states of one scene at any times, the shared ones kept in a fixed table.
class SceneStates {
public:
    /// A body's world state and its state in its parent's frame (as Scene::at gives them).
    struct Pair {
        State world, own;
    };

    /// Keeps up to `capacity` (rounded up to a power of two) states of bodies that others depend
    /// on; allocates only here.
    explicit SceneStates(const Scene& scene, std::size_t capacity = 1 << 15);

    /// Body i's states at t (clamped into the scene's range), its dependencies taken from the
    /// table or evaluated (and kept) first.
    Pair at(std::size_t i, double t);
    /// at(i, t).world.
    State world(std::size_t i, double t) { return at(i, t).world; }

    const Scene& scene() const { return *scene_; }

private:
    struct Slot {
        std::size_t body = static_cast<std::size_t>(-1);
        double time = 0;
        Pair states;
    };
    Pair evaluate(std::size_t i, double t);  // t already clamped

    const Scene* scene_;
    std::vector<bool> shared_;  // body i is some other body's parent or target
    std::vector<SampleHint> hints_;
    std::vector<Slot> slots_;
    std::uint64_t mask_;
};

}  // namespace scriptmotion
