#include <scriptmotion/output/writers.hpp>

#include <scriptmotion/scene/scene.hpp>

namespace scriptmotion {

std::vector<BodyInfo> describe_bodies(const Scene& scene) {
    std::vector<BodyInfo> bodies;
    for (const SceneBody& body : scene.bodies()) {
        BodyInfo info;
        info.name = body.name;
        if (body.parent) info.parent = scene.body(*body.parent).name;
        if (body.aim) {
            if (body.aim->body) {
                info.look_at_body = scene.body(*body.aim->body).name;
            } else {
                info.look_at_point = body.aim->point;
            }
        }
        bodies.push_back(std::move(info));
    }
    return bodies;
}

}  // namespace scriptmotion
