#pragma once
// The binary buffer of a glTF asset: little-endian data, one bufferView per accessor, each
// starting 4-aligned (glTF 2.0 "Data Alignment").

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace scriptmotion::gltf {

inline constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;  // bufferView targets

class Buffer {
public:
    /// An accessor of data.size() / components elements of `type` ("SCALAR", "VEC3", ...) over
    /// float32 data, with its min and max when `bounds`; target 0: none. Returns its index.
    /// Throws ArgumentError when a value is not finite (beyond float32's range).
    int add_floats(const std::vector<float>& data, const char* type, int components, int target, bool bounds);
    /// An accessor of unsigned short indices (an ELEMENT_ARRAY_BUFFER). Returns its index.
    int add_indices(const std::vector<std::uint16_t>& data);

    const std::string& bytes() const { return bytes_; }  ///< 4-aligned
    const nlohmann::ordered_json& views() const { return views_; }
    const nlohmann::ordered_json& accessors() const { return accessors_; }

private:
    nlohmann::ordered_json view_and_accessor(std::size_t offset, int target, int component_type, std::size_t count,
                                             const char* type);

    std::string bytes_;
    nlohmann::ordered_json views_ = nlohmann::ordered_json::array(), accessors_ = nlohmann::ordered_json::array();
};

/// v as 4 little-endian bytes.
void put_u32(std::string& out, std::uint32_t v);

}  // namespace scriptmotion::gltf
