#include "scene/scene_states.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace scriptmotion {
namespace {

// SplitMix64's finaliser: every bit of x reaches the low bits. (A product alone leaves the low
// bits of the index to the low bits of the time's, which are all 0 for times like 0.75: every
// time of a body then took one slot, and nothing was ever found in the table.)
std::uint64_t slot_hash(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xBF58476D1CE4E5B9ull;
    x ^= x >> 27;
    x *= 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

}  // namespace

SceneStates::SceneStates(const Scene& scene, std::size_t capacity)
    : scene_(&scene), shared_(scene.size(), false), hints_(scene.size()),
      slots_(std::bit_ceil(std::max<std::size_t>(capacity, 2))), mask_(slots_.size() - 1) {
    for (const SceneBody& body : scene.bodies()) {
        if (body.parent) shared_[*body.parent] = true;
        if (body.aim && body.aim->body) shared_[*body.aim->body] = true;
    }
}

SceneStates::Pair SceneStates::at(std::size_t i, double t) {
    return evaluate(i, std::clamp(t, scene_->start_time(), scene_->end_time()));
}

SceneStates::Pair SceneStates::evaluate(std::size_t i, double t) {
    Slot* slot = nullptr;
    if (shared_[i]) {
        std::uint64_t bits;
        std::memcpy(&bits, &t, sizeof bits);
        slot = &slots_[slot_hash(bits + (std::uint64_t(i) + 1) * 0x9E3779B97F4A7C15ull) & mask_];
        if (slot->body == i && slot->time == t) return slot->states;
    }
    const SceneBody& body = scene_->body(i);
    // The dependencies first (at most kMaxSceneDependencies deep), by value: evaluating one may
    // reuse the slot of another.
    Pair parent, target;
    if (body.parent) parent = evaluate(*body.parent, t);
    if (body.aim && body.aim->body) target = evaluate(*body.aim->body, t);
    Pair out;
    out.own = body.motion.at(t, hints_[i]);
    out.world = scene_->world_state(i, out.own, body.parent ? &parent.world : nullptr,
                                    body.aim && body.aim->body ? &target.world : nullptr);
    if (slot) {
        slot->body = i;
        slot->time = t;
        slot->states = out;
    }
    return out;
}

}  // namespace scriptmotion
