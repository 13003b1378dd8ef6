#pragma once
// A scene body's motion as a KeySource (key_planner.hpp): its world motion, or its state in
// its parent's frame, evaluated through the plan's SceneStates (scene/scene_states.hpp).

#include "output/gltf/key_planner.hpp"

#include <scriptmotion/output/gltf_scene.hpp>
#include <scriptmotion/scene/scene.hpp>

#include "scene/scene_states.hpp"

#include <cstddef>
#include <memory>

namespace scriptmotion::gltf {

/// Body `body`'s world state (GltfChannels::world) or its state in its parent's frame
/// (GltfChannels::parent); its breakpoints are Scene::breakpoints(body, ...).
class SceneBodySource final : public KeySource {
public:
    SceneBodySource(SceneStates& states, std::size_t body, GltfChannels channels)
        : scene_(&states.scene()), states_(&states), body_(body), channels_(channels) {}
    LengthUnit length_unit() const override { return scene_->length_unit(); }
    std::optional<std::vector<double>> breakpoints(double t0, double t1, std::size_t max_count) const override {
        return scene_->breakpoints(body_, t0, t1, max_count);
    }
    std::string what() const override;
    std::unique_ptr<Cursor> cursor() const override;

private:
    const Scene* scene_;
    SceneStates* states_;  // shared by every source of one plan (planning is single-threaded)
    std::size_t body_;
    GltfChannels channels_;
};

/// What node channels follow: the body's own Motion for GltfChannels::own, else a SceneBodySource.
/// The cursors of a SceneBodySource evaluate through `states`, which must outlive them.
std::unique_ptr<KeySource> node_source(SceneStates& states, std::size_t body, GltfChannels channels);

}  // namespace scriptmotion::gltf
