#include <scriptmotion/scene/body_lookup.hpp>

#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/scene/scene.hpp>

#include "spec/edit_distance.hpp"

#include <vector>

namespace scriptmotion {

std::string body_names(const Scene& scene) {
    std::vector<std::string> names;
    for (const SceneBody& body : scene.bodies()) names.push_back(body.name);
    return quote_list(names);
}

std::optional<std::string> closest_body(const Scene& scene, std::string_view name) {
    std::vector<std::string> names;
    for (const SceneBody& body : scene.bodies()) names.push_back(body.name);
    return closest_name(std::string(name), names);
}

}  // namespace scriptmotion
