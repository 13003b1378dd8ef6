#include <scriptmotion/scene/scene_run.hpp>

#include <stdexcept>
#include <string>

namespace scriptmotion {

SceneRun::SceneRun(const Scene& scene, SceneFrame frame, std::optional<double> step, std::optional<std::size_t> only)
    : sampler_(scene, frame, step), states_(scene.size()), only_(only) {
    if (only_ && *only_ >= scene.size()) {
        throw std::invalid_argument("SceneRun: body " + std::to_string(*only_) + " of a scene of " +
                                    std::to_string(scene.size()) + " bodies");
    }
    scene.prepare();
    // The step was checked above against the scene's range, which is the motion's here.
    if (scene.size() == 1 && !scene.body(0).aim) lone_.emplace(scene.body(0).motion, step);
}

void SceneRun::next(double t, SampleSink& sink) {
    if (lone_) return sink.write(lone_->next(t), 0);
    sampler_.next(t, states_);
    if (only_) {
        sink.write(states_[*only_], *only_);
        return;
    }
    for (std::size_t i = 0; i < states_.size(); ++i) sink.write(states_[i], i);
}

void SceneRun::run(const SampleTimes& times, SampleSink& sink, Progress* progress) {
    if (lone_) {
        return lone_->run(times, sink, progress);
    }
    constexpr std::size_t kTold = 64;  // times between reports
    for (std::size_t k = 0; k < times.size(); ++k) {
        next(times[k], sink);
        if ((k + 1) % kTold == 0 || k + 1 == times.size()) advance(progress, double(k + 1), double(times.size()));
    }
}

}  // namespace scriptmotion
