#include "output/gltf/scene_sources.hpp"

#include <vector>

namespace scriptmotion::gltf {
namespace {

// The body's states from the plan's shared table: its dependencies are evaluated once per
// time for every node that needs them, not the whole scene per state.
class SceneBodyCursor final : public KeySource::Cursor {
public:
    SceneBodyCursor(SceneStates& states, std::size_t body, GltfChannels channels)
        : states_(&states), body_(body), channels_(channels) {}
    State at(double t) override {
        const SceneStates::Pair s = states_->at(body_, t);
        return channels_ == GltfChannels::parent ? s.own : s.world;
    }

private:
    SceneStates* states_;
    std::size_t body_;
    GltfChannels channels_;
};

}  // namespace

std::string SceneBodySource::what() const {
    return "body " + scene_->body(body_).name + (channels_ == GltfChannels::parent ? "'s motion in its parent's frame"
                                                                                   : "'s world motion");
}

std::unique_ptr<KeySource::Cursor> SceneBodySource::cursor() const {
    return std::make_unique<SceneBodyCursor>(*states_, body_, channels_);
}

std::unique_ptr<KeySource> node_source(SceneStates& states, std::size_t body, GltfChannels channels) {
    const Scene& scene = states.scene();
    // Without look_at, the state in the parent's frame is the body's own motion, and so is the
    // world state of a body without a parent.
    const SceneBody& b = scene.body(body);
    const bool own = channels == GltfChannels::own ||
                     (!b.aim && (channels == GltfChannels::parent || !b.parent));
    if (own) return std::make_unique<MotionSource>(b.motion);
    return std::make_unique<SceneBodySource>(states, body, channels);
}

}  // namespace scriptmotion::gltf
