#include "output/gltf/gltf_buffer.hpp"

#include <scriptmotion/base/error.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

namespace scriptmotion::gltf {

using nlohmann::ordered_json;

namespace {
constexpr int kFloat = 5126, kUnsignedShort = 5123;  // accessor component types
}  // namespace

void put_u32(std::string& out, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

int Buffer::add_floats(const std::vector<float>& data, const char* type, int components, int target, bool bounds) {
    for (float f : data) {
        if (!std::isfinite(f)) {
            throw ArgumentError({"glTF stores its numbers as float32, which holds at most 3.4e38: the "
                                        "motion's positions, velocities or angular rates exceed it; choose "
                                        "larger length units or smaller time units, or write another format"});
        }
    }
    const std::size_t offset = bytes_.size();
    for (float f : data) put_u32(bytes_, std::bit_cast<std::uint32_t>(f));
    ordered_json accessor = view_and_accessor(offset, target, kFloat, data.size() / components, type);
    if (bounds) {
        // The float32 values themselves, widened: they read back exactly (glTF: "MUST match").
        ordered_json min = ordered_json::array(), max = ordered_json::array();
        for (int c = 0; c < components; ++c) {
            float lo = data[c], hi = data[c];
            for (std::size_t i = c; i < data.size(); i += components) {
                lo = std::min(lo, data[i]);
                hi = std::max(hi, data[i]);
            }
            min.push_back(static_cast<double>(lo));
            max.push_back(static_cast<double>(hi));
        }
        accessor["min"] = min;
        accessor["max"] = max;
    }
    accessors_.push_back(accessor);
    return static_cast<int>(accessors_.size()) - 1;
}

int Buffer::add_indices(const std::vector<std::uint16_t>& data) {
    const std::size_t offset = bytes_.size();
    for (std::uint16_t v : data) {
        bytes_.push_back(static_cast<char>(v & 0xff));
        bytes_.push_back(static_cast<char>(v >> 8));
    }
    accessors_.push_back(view_and_accessor(offset, kElementArrayBuffer, kUnsignedShort, data.size(), "SCALAR"));
    while (bytes_.size() % 4 != 0) bytes_.push_back(0);
    return static_cast<int>(accessors_.size()) - 1;
}

ordered_json Buffer::view_and_accessor(std::size_t offset, int target, int component_type, std::size_t count,
                                       const char* type) {
    ordered_json view{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes_.size() - offset}};
    if (target != 0) view["target"] = target;
    views_.push_back(view);
    return {{"bufferView", views_.size() - 1}, {"componentType", component_type}, {"count", count}, {"type", type}};
}

}  // namespace scriptmotion::gltf
