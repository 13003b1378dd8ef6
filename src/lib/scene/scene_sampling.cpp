#include <scriptmotion/scene/scene_sampling.hpp>

#include <scriptmotion/base/error.hpp>
#include <scriptmotion/base/number_format.hpp>

#include "motion/step_velocity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace scriptmotion {

SceneSampler::SceneSampler(const Scene& scene, SceneFrame frame, std::optional<double> step)
    : scene_(&scene), frame_(frame), step_(step), hints_(scene.size()), other_hints_(scene.size()),
      world_(scene.size()), other_(scene.size()), previous_(scene.size()) {
    if (step_) {
        const double h = *step_;
        const double largest = std::max(std::abs(scene.start_time()), std::abs(scene.end_time()));
        const double spacing = std::nextafter(largest, std::numeric_limits<double>::infinity()) - largest;
        if (!std::isfinite(h)) throw ArgumentError({parameter("step"), " must be a finite number of seconds"});
        if (!(h >= spacing)) {
            throw ArgumentError({parameter("step"), " = " + number_text(h) + " is shorter than " + number_text(spacing) +
                                                        ", the spacing of doubles at " +
                                                        std::string(scene.time_range_name()) + " time range [" +
                                                        number_text(scene.start_time()) + ", " +
                                                        number_text(scene.end_time()) + "]"});
        }
    }
}

void SceneSampler::states(double t, std::span<State> out, std::span<SampleHint> hints) {
    if (frame_ == SceneFrame::world) {
        scene_->at(t, out, hints);
    } else {
        scene_->at(t, world_, out, hints);
    }
}

void SceneSampler::next(double t, std::span<State> out) {
    if (out.size() != scene_->size()) {
        throw std::invalid_argument("SceneSampler::next: " + std::to_string(scene_->size()) + " bodies but room for " +
                                    std::to_string(out.size()) + " states");
    }
    const double t0 = scene_->start_time(), t1 = scene_->end_time();
    t = std::clamp(t, t0, t1);
    states(t, out, hints_);
    if (step_) {
        // The step of Motion::step: [t, min(t + h, t1)], or the step before at the very end.
        const double h = *step_;
        const Motion::Step step = t < t1 ? Motion::Step{t, std::min(t + h, t1)} : Motion::Step{std::max(t1 - h, t0), t1};
        const bool forward = step.begin == t;
        states(forward ? step.end : step.begin, other_, other_hints_);
        for (std::size_t i = 0; i < out.size(); ++i) {
            set_step_velocities(out[i], forward ? out[i] : other_[i], forward ? other_[i] : out[i], step);
        }
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
        Quat& q = out[i].orientation;
        if (first_ ? q.w < 0 : dot(q, previous_[i]) < 0) q = -q;
        previous_[i] = q;
    }
    first_ = false;
}

}  // namespace scriptmotion
