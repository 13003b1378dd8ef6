#include "output/gltf/gltf_container.hpp"

#include <scriptmotion/base/error.hpp>

#include "output/gltf/gltf_buffer.hpp"

#include <algorithm>
#include <cstdint>
#include <ostream>
#include <stdexcept>

namespace scriptmotion::gltf {

using nlohmann::ordered_json;

namespace {

std::string base64(const std::string& bytes) {
    static const char* const alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t v = 0;
        for (std::size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k) out.push_back(k <= n ? alphabet[(v >> (18 - 6 * k)) & 63] : '=');
    }
    return out;
}

constexpr auto kReplace = ordered_json::error_handler_t::replace;  // a name that is not UTF-8

}  // namespace

void write_gltf_text(std::ostream& out, ordered_json doc, const std::string& bin) {
    ordered_json buffer{{"byteLength", bin.size()}};
    buffer["uri"] = "data:application/octet-stream;base64," + base64(bin);
    doc["buffers"] = ordered_json::array({buffer});
    out << doc.dump(2, ' ', false, kReplace) << '\n';
}

void write_glb(std::ostream& out, ordered_json doc, const std::string& bin) {
    const ordered_json buffer{{"byteLength", bin.size()}};
    doc["buffers"] = ordered_json::array({buffer});
    std::string json = doc.dump(-1, ' ', false, kReplace);
    while (json.size() % 4 != 0) json.push_back(' ');
    if (json.size() + bin.size() > 0xFFFFFF00u) throw ArgumentError({"the GLB file would exceed 4 GiB: sample less densely"});
    std::string glb;
    put_u32(glb, 0x46546C67);  // "glTF"
    put_u32(glb, 2);
    put_u32(glb, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
    put_u32(glb, static_cast<std::uint32_t>(json.size()));
    put_u32(glb, 0x4E4F534A);  // "JSON"
    glb += json;
    put_u32(glb, static_cast<std::uint32_t>(bin.size()));
    put_u32(glb, 0x004E4942);  // "BIN\0"
    glb += bin;
    out.write(glb.data(), static_cast<std::streamsize>(glb.size()));
}

}  // namespace scriptmotion::gltf
