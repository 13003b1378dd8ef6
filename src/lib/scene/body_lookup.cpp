#include <scriptmotion/scene/body_lookup.hpp>

#include <scriptmotion/base/error.hpp>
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

std::size_t body_index(const Scene& scene, std::string_view name) {
    if (name.empty())
        throw ArgumentError({parameter("body"), ": an empty name (give the name of one of the scene's bodies: " +
                                                    body_names(scene) + ")"});
    if (const auto i = scene.find(name)) return *i;
    const auto suggestion = closest_body(scene, name);
    throw ArgumentError({parameter("body"), ": no body " + quote_text(name) + " in the scene (bodies: " + body_names(scene) +
                                                ")" + (suggestion ? ", did you mean " + quote_text(*suggestion) + "?" : "")});
}

}  // namespace scriptmotion
