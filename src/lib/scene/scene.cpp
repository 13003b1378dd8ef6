#include <scriptmotion/scene/composition.hpp>
#include <scriptmotion/scene/scene.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace scriptmotion {

std::optional<std::size_t> Scene::find(std::string_view name) const {
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
        if (bodies_[i].name == name) return i;
    }
    return std::nullopt;
}

void Scene::at(double t, std::span<State> out) const { evaluate(t, out, out, nullptr); }

void Scene::at(double t, std::span<State> out, std::span<SampleHint> hints) const {
    if (hints.size() != bodies_.size()) {
        throw std::invalid_argument("Scene::at: " + std::to_string(bodies_.size()) + " bodies but " +
                                    std::to_string(hints.size()) + " hints");
    }
    evaluate(t, out, out, hints.data());  // the own states are composed in place, in order
}

void Scene::at(double t, std::span<State> world, std::span<State> own, std::span<SampleHint> hints) const {
    if (hints.size() != bodies_.size() || own.size() != bodies_.size()) {
        throw std::invalid_argument("Scene::at: " + std::to_string(bodies_.size()) + " bodies but room for " +
                                    std::to_string(std::min(own.size(), hints.size())));
    }
    evaluate(t, world, own, hints.data());
}

void Scene::evaluate(double t, std::span<State> world, std::span<State> own, SampleHint* hints) const {
    if (world.size() != bodies_.size()) {
        throw std::invalid_argument("Scene::at: " + std::to_string(bodies_.size()) + " bodies but room for " +
                                    std::to_string(world.size()) + " states");
    }
    t = std::clamp(t, t0_, t1_);
    const bool in_place = world.data() == own.data();
    for (const std::size_t i : order_) {
        State local = hints ? bodies_[i].motion.at(t, hints[i]) : bodies_[i].motion.at(t);
        world[i] = world_state(i, local, world);
        if (!in_place) own[i] = local;
    }
}

void Scene::at_only(std::span<const std::size_t> order, double t, std::span<State> world,
                    std::span<SampleHint> hints) const {
    if (world.size() != bodies_.size() || !(hints.empty() || hints.size() == bodies_.size())) {
        throw std::invalid_argument("Scene::at_only: " + std::to_string(bodies_.size()) + " bodies but room for " +
                                    std::to_string(world.size()) + " states and " + std::to_string(hints.size()) +
                                    " hints");
    }
    t = std::clamp(t, t0_, t1_);
    for (const std::size_t i : order) {
        State local = hints.empty() ? bodies_[i].motion.at(t) : bodies_[i].motion.at(t, hints[i]);
        world[i] = world_state(i, local, world);
    }
}

std::vector<std::size_t> Scene::evaluation_order(std::size_t i) const {
    const std::vector<std::size_t> needed = dependencies(i);
    std::vector<std::size_t> out;
    for (const std::size_t k : order_) {
        if (std::find(needed.begin(), needed.end(), k) != needed.end()) out.push_back(k);
    }
    return out;
}

State Scene::world_state(std::size_t i, State& own, std::span<const State> world) const {
    const SceneBody& body = bodies_[i];
    return world_state(i, own, body.parent ? &world[*body.parent] : nullptr,
                       body.aim && body.aim->body ? &world[*body.aim->body] : nullptr);
}

State Scene::world_state(std::size_t i, State& own, const State* parent_world, const State* target_world) const {
    const SceneBody& body = bodies_[i];
    State out = body.parent ? compose(*parent_world, own) : own;
    if (body.aim) {
        const AimTarget& aim = *body.aim;
        Vec3 r = aim.point, v, a;
        if (aim.body) {
            const State& target = *target_world;
            r = target.position, v = target.velocity, a = target.acceleration;
        }
        const RotationState rotation = aim.frame.at(r - out.position, v - out.velocity, a - out.acceleration);
        out.orientation = rotation.orientation;
        out.angular_velocity = rotation.angular_velocity;
        out.angular_acceleration = rotation.angular_acceleration;
        // Seen from the parent, the aimed rotation is the world's less the parent's.
        const State seen = body.parent ? relative(*parent_world, out) : out;
        own.orientation = seen.orientation;
        own.angular_velocity = seen.angular_velocity;
        own.angular_acceleration = seen.angular_acceleration;
    }
    return out;
}

std::vector<std::size_t> Scene::dependencies(std::size_t i) const {
    std::vector<std::size_t> out{i};
    for (std::size_t k = 0; k < out.size(); ++k) {
        const SceneBody& body = bodies_[out[k]];
        for (const auto next : {body.parent, body.aim ? body.aim->body : std::nullopt}) {
            if (next && std::find(out.begin(), out.end(), *next) == out.end()) out.push_back(*next);
        }
    }
    return out;
}

std::optional<std::vector<double>> Scene::breakpoints(std::size_t i, double t0, double t1, std::size_t max_count) const {
    std::vector<double> out;
    for (const std::size_t k : dependencies(i)) {
        const auto some = bodies_[k].motion.breakpoints(t0, t1, max_count);
        if (!some) return std::nullopt;
        out.insert(out.end(), some->begin(), some->end());
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        if (out.size() > max_count) return std::nullopt;
    }
    return out;
}

std::vector<double> Scene::breakpoints(std::size_t i, double t0, double t1) const {
    return *breakpoints(i, t0, t1, static_cast<std::size_t>(-1));
}

void Scene::prepare() const {
    for (const SceneBody& body : bodies_) body.motion.prepare();
}

}  // namespace scriptmotion
