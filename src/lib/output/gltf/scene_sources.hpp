#pragma once
// A scene body's motion as a KeySource (key_planner.hpp): its world motion, or its state in
// its parent's frame, evaluated through Scene::at with per-body warm starts.

#include "output/gltf/key_planner.hpp"

#include <scriptmotion/output/gltf_scene.hpp>
#include <scriptmotion/scene/scene.hpp>

#include <cstddef>
#include <memory>

namespace scriptmotion::gltf {

/// Body `body`'s world state (GltfChannels::world) or its state in its parent's frame
/// (GltfChannels::parent); its breakpoints are Scene::breakpoints(body, ...).
class SceneBodySource final : public KeySource {
public:
    SceneBodySource(const Scene& scene, std::size_t body, GltfChannels channels)
        : scene_(&scene), body_(body), channels_(channels) {}
    LengthUnit length_unit() const override { return scene_->length_unit(); }
    std::optional<std::vector<double>> breakpoints(double t0, double t1, std::size_t max_count) const override {
        return scene_->breakpoints(body_, t0, t1, max_count);
    }
    std::string what() const override;
    std::unique_ptr<Cursor> cursor() const override;

private:
    const Scene* scene_;
    std::size_t body_;
    GltfChannels channels_;
};

/// What node channels follow: the body's own Motion for GltfChannels::own, else a SceneBodySource.
std::unique_ptr<KeySource> node_source(const Scene& scene, std::size_t body, GltfChannels channels);

}  // namespace scriptmotion::gltf
