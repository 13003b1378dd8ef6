#pragma once
// A body named by the user (eval and plot --body, Python's body=): the list of names and a "did you mean" for
// messages about a name that is not there.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace scriptmotion {

class Scene;

/// "'table', 'slider', 'camera'": the names of the scene's bodies in the file's order, quoted
/// and cut as quote_list does.
std::string body_names(const Scene& scene);

/// The name of the scene's body closest to name, when it is close enough to be a typo.
std::optional<std::string> closest_body(const Scene& scene, std::string_view name);

/// The index of the body named `name`, else an ArgumentError naming the parameter "body":
/// "body: no body 'NAME' in the scene (bodies: a, b), did you mean 'c'?".
std::size_t body_index(const Scene& scene, std::string_view name);

}  // namespace scriptmotion
