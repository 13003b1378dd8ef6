#include "scene/scene_states.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace scriptmotion {

std::uint64_t slot_hash(std::size_t i, double t) {
    std::uint64_t x;
    std::memcpy(&x, &t, sizeof x);
    x += (std::uint64_t(i) + 1) * 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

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
        slot = &slots_[slot_hash(i, t) & mask_];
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
