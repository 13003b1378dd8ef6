#pragma once
// What a Motion or Scene of the Python module was built from: enough to build it again, bit for
// bit, in another process (pickling), and to name the original file in its errors there.

#include <optional>
#include <string>
#include <vector>

namespace scriptmotion::python {

/// A spec's text as loaded, with the name its messages use and the overrides applied to it.
struct SpecOrigin {
    std::string text;                    ///< the spec's YAML, as read
    std::string name;                    ///< the file name (or loads()'s name) its messages give
    std::vector<std::string> overrides;  ///< "KEY.PATH=VALUE", in order
    std::optional<std::string> body;     ///< a scene body's own motion (Scene.motion(body)); else the whole spec
};

}  // namespace scriptmotion::python
