#pragma once
// The loop that samples a scene and hands each body's state to a sink (eval SCENE): the scene
// counterpart of Sampler::run. Rows are time-major: for each time, every body in the file's
// order (or the one body asked for).

#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/scene/scene_sampling.hpp>

#include <cstddef>
#include <optional>
#include <vector>

namespace scriptmotion {

/// Samples a scene (SceneSampler) and writes every body's state, or only body `only`'s, per
/// time. Allocates only when built; prepares the scene, so that sampling never allocates. A
/// scene of one body not aimed by look_at (a single-body spec) is its motion: it is sampled
/// by Sampler, a block of times at a time, with the same states.
class SceneRun {
public:
    /// Throws ArgumentError for a step SceneSampler refuses, std::invalid_argument for an `only`
    /// that is not a body's index.
    SceneRun(const Scene& scene, SceneFrame frame, std::optional<double> step, std::optional<std::size_t> only);

    /// The states at t (clamped into the scene's range), to sink.
    void next(double t, SampleSink& sink);
    /// next() for each of `times` in turn, told to `progress` (times done of all) when given.
    void run(const SampleTimes& times, SampleSink& sink, Progress* progress = nullptr);
    /// How many states each time gives: the scene's size(), or 1 with `only`.
    std::size_t bodies_per_time() const { return only_ ? 1 : states_.size(); }

private:
    SceneSampler sampler_;
    std::optional<Sampler> lone_;  // the one body's motion, when the scene is just that
    std::vector<State> states_;
    std::optional<std::size_t> only_;
};

}  // namespace scriptmotion
