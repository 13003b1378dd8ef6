#pragma once
// Sampling a scene in order (eval SCENE): every body at each time, warm-started per body, the
// quaternion's sign continuous per body, with exact or step velocities, in the world frame or
// in each body's parent's frame.

#include <scriptmotion/scene/scene.hpp>

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace scriptmotion {

/// Which frame a scene's states are given in (eval --frame).
enum class SceneFrame {
    world,   ///< every body's world state (default)
    parent,  ///< each body's state in its parent's frame (the world's for a body without one)
};

/// The states of every body of a scene at each time in turn. Allocates only when built.
class SceneSampler {
public:
    /// With a step h, velocities are step velocities over [t, min(t + h, t1)] (the step before
    /// at the end), in the frame asked for: v = (r(b) - r(a)) / (b - a), omega = 2 log(q(b)
    /// q(a)*) / (b - a), as Motion::step_state; h is checked as Motion::check_step does.
    SceneSampler(const Scene& scene, SceneFrame frame = SceneFrame::world, std::optional<double> step = std::nullopt);

    /// out[i] = body i's state at t (clamped into the scene's range); the first quaternion of
    /// each body has w >= 0, each later one the sign closest to its previous one. Throws
    /// std::invalid_argument unless out.size() == the scene's size().
    void next(double t, std::span<State> out);

    const Scene& scene() const { return *scene_; }

private:
    void states(double t, std::span<State> out, std::span<SampleHint> hints);  // in the frame asked for

    const Scene* scene_;
    SceneFrame frame_;
    std::optional<double> step_;
    std::vector<SampleHint> hints_, other_hints_;
    std::vector<State> world_, other_;
    std::vector<Quat> previous_;
    bool first_ = true;
};

}  // namespace scriptmotion
