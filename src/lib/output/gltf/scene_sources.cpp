#include "output/gltf/scene_sources.hpp"

#include <vector>

namespace scriptmotion::gltf {
namespace {

// Scene::at for every body (the bodies a body depends on are evaluated with it), one state kept.
class SceneBodyCursor final : public KeySource::Cursor {
public:
    SceneBodyCursor(const Scene& scene, std::size_t body, GltfChannels channels)
        : scene_(&scene), body_(body), channels_(channels), world_(scene.size()), own_(scene.size()),
          hints_(scene.size()) {}
    State at(double t) override {
        if (channels_ == GltfChannels::parent) {
            scene_->at(t, world_, own_, hints_);
            return own_[body_];
        }
        scene_->at(t, world_, hints_);
        return world_[body_];
    }

private:
    const Scene* scene_;
    std::size_t body_;
    GltfChannels channels_;
    std::vector<State> world_, own_;
    std::vector<SampleHint> hints_;
};

}  // namespace

std::string SceneBodySource::what() const {
    return "body " + scene_->body(body_).name + (channels_ == GltfChannels::parent ? "'s motion in its parent's frame"
                                                                                   : "'s world motion");
}

std::unique_ptr<KeySource::Cursor> SceneBodySource::cursor() const {
    return std::make_unique<SceneBodyCursor>(*scene_, body_, channels_);
}

std::unique_ptr<KeySource> node_source(const Scene& scene, std::size_t body, GltfChannels channels) {
    // Without look_at, the state in the parent's frame is the body's own motion, and so is the
    // world state of a body without a parent.
    const SceneBody& b = scene.body(body);
    const bool own = channels == GltfChannels::own ||
                     (!b.aim && (channels == GltfChannels::parent || !b.parent));
    if (own) return std::make_unique<MotionSource>(b.motion);
    return std::make_unique<SceneBodySource>(scene, body, channels);
}

}  // namespace scriptmotion::gltf
