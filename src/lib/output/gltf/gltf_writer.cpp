// glTF 2.0 and GLB output (cli.md "glTF"; math.md section 4). The asset is assembled once, in
// finish(): accessors need their min and max, and CUBICSPLINE keys need the next key's time.

#include "output/gltf/key_planner.hpp"

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/version.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <stdexcept>

namespace scriptmotion {
namespace {

using nlohmann::ordered_json;
using gltf::Key;

constexpr int kFloat = 5126, kUnsignedShort = 5123;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr int kLineStrip = 3;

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

void put_u32(std::string& out, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}

// One buffer of little-endian data, one bufferView per accessor, each starting 4-aligned.
class BufferBuilder {
public:
    /// An accessor of count elements of `type` ("SCALAR", "VEC3", ...) over float32 data.
    int add_floats(const std::vector<float>& data, const char* type, int components, int target, bool bounds) {
        for (float f : data) {
            if (!std::isfinite(f)) {
                throw std::invalid_argument("glTF stores its numbers as float32, which holds at most 3.4e38: the "
                                            "motion's positions, velocities or angular rates exceed it; choose "
                                            "larger length units or smaller time units, or write another format");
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
    int add_indices(const std::vector<std::uint16_t>& data) {
        const std::size_t offset = bytes_.size();
        for (std::uint16_t v : data) {
            bytes_.push_back(static_cast<char>(v & 0xff));
            bytes_.push_back(static_cast<char>(v >> 8));
        }
        accessors_.push_back(view_and_accessor(offset, kElementArrayBuffer, kUnsignedShort, data.size(), "SCALAR"));
        while (bytes_.size() % 4 != 0) bytes_.push_back(0);
        return static_cast<int>(accessors_.size()) - 1;
    }
    const std::string& bytes() const { return bytes_; }
    const ordered_json& views() const { return views_; }
    const ordered_json& accessors() const { return accessors_; }

private:
    ordered_json view_and_accessor(std::size_t offset, int target, int component_type, std::size_t count,
                                   const char* type) {
        ordered_json view{{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes_.size() - offset}};
        if (target != 0) view["target"] = target;
        views_.push_back(view);
        return {{"bufferView", views_.size() - 1}, {"componentType", component_type}, {"count", count}, {"type", type}};
    }

    std::string bytes_;
    ordered_json views_ = ordered_json::array(), accessors_ = ordered_json::array();
};

// A box of edges size, size/2, size/4 along the body's x, y, z, each face its own colour
// (x red, y green, z blue; the negative faces darker), so that the orientation can be read.
ordered_json box_mesh(BufferBuilder& buffer, double size, int material) {
    std::vector<float> positions, normals, colors;
    std::vector<std::uint16_t> indices;
    const double half[3] = {size / 2, size / 4, size / 8};
    // Face normal axis, sign, and the in-face axes u, v with u x v = normal.
    const struct { int n, u, v; double sign; } faces[6] = {
        {0, 1, 2, 1}, {0, 2, 1, -1}, {1, 2, 0, 1}, {1, 0, 2, -1}, {2, 0, 1, 1}, {2, 1, 0, -1}};
    for (const auto& f : faces) {
        const auto base = static_cast<std::uint16_t>(positions.size() / 3);
        const double corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners) {
            double p[3] = {0, 0, 0}, n[3] = {0, 0, 0}, rgb[3] = {0.15, 0.15, 0.15};
            p[f.n] = f.sign * half[f.n];
            p[f.u] = c[0] * half[f.u];
            p[f.v] = c[1] * half[f.v];
            n[f.n] = f.sign;
            rgb[f.n] = f.sign > 0 ? 1.0 : 0.45;
            for (int i = 0; i < 3; ++i) {
                positions.push_back(static_cast<float>(p[i]));
                normals.push_back(static_cast<float>(n[i]));
                colors.push_back(static_cast<float>(rgb[i]));
            }
        }
        for (int i : {0, 1, 2, 0, 2, 3}) indices.push_back(static_cast<std::uint16_t>(base + i));
    }
    ordered_json attributes{{"POSITION", buffer.add_floats(positions, "VEC3", 3, kArrayBuffer, true)},
                            {"NORMAL", buffer.add_floats(normals, "VEC3", 3, kArrayBuffer, false)},
                            {"COLOR_0", buffer.add_floats(colors, "VEC3", 3, kArrayBuffer, false)}};
    ordered_json primitive{{"attributes", attributes}, {"indices", buffer.add_indices(indices)}, {"material", material}};
    return {{"name", "body"}, {"primitives", ordered_json::array({primitive})}};
}

// Points along the whole path C(u), `per_piece` segments per polynomial piece.
std::vector<Vec3> path_points(const Motion& motion, int per_piece) {
    std::vector<Vec3> points;
    const auto& pieces = motion.arc_length().path().pieces;
    for (std::size_t j = 0; j < pieces.size(); ++j) {
        for (int i = j == 0 ? 0 : 1; i <= per_piece; ++i) {
            const auto v = pieces[j].jet(static_cast<double>(i) / per_piece).value;
            points.push_back({v[0], v[1], v[2]});
        }
    }
    return points;
}

ordered_json material(const char* name, const std::array<double, 4>& color, double roughness) {
    return {{"name", name},
            {"pbrMetallicRoughness", {{"baseColorFactor", color}, {"metallicFactor", 0.0}, {"roughnessFactor", roughness}}}};
}

template <std::size_t N>
ordered_json widened(const std::array<float, N>& a) {
    ordered_json out = ordered_json::array();
    for (float f : a) out.push_back(static_cast<double>(f));
    return out;
}

class GltfWriterImpl final : public GltfWriter {
public:
    GltfWriterImpl(std::ostream& out, const Motion& motion, const GltfOptions& options, const DocumentInfo& info)
        : out_(out), motion_(motion), options_(options), info_(info) {}

    void write(const State& state) override {
        if (times_.empty()) report_.time_offset = state.time < 0 ? state.time : 0;
        const double t = gltf::float_time(state.time - report_.time_offset);
        if (!std::isfinite(t)) {
            throw std::invalid_argument("glTF stores times as float32, which holds at most 3.4e38: t = " +
                                        number_text(state.time) + " exceeds it; choose larger time units");
        }
        if (!times_.empty() && !(t > times_.back())) {
            throw std::invalid_argument("glTF stores times as float32, in which t = " + number_text(state.time) +
                                        " is not after the sample before it (" +
                                        number_text(report_.time_offset + times_.back()) + "): sample less densely");
        }
        check_gltf_key_count(times_.size() + 1);
        times_.push_back(t);
    }
    void flush() override { out_.flush(); }
    void finish() override;
    const GltfReport& report() const override { return report_; }

private:
    std::vector<Key> build_keys();
    int sampler_output(BufferBuilder& buffer, const std::vector<Key>& keys, bool rotation) const;

    std::ostream& out_;
    const Motion& motion_;
    GltfOptions options_;
    DocumentInfo info_;
    std::vector<double> times_;  // float32 key times (motion time less time_offset)
    GltfReport report_;
};

std::vector<Key> GltfWriterImpl::build_keys() {
    gltf::KeyChain chain(motion_, options_.interpolation, report_.time_offset);
    SampleHint hint;
    gltf::IntervalError worst;
    for (double t : times_) {
        gltf::IntervalError error;
        chain.accept(chain.candidate(t, motion_.at(report_.time_offset + t, hint), error));
        worst.merge(error);
    }
    report_.keys = chain.keys().size();
    report_.position_error = worst.position;
    report_.position_error_time = worst.position_time;
    report_.rotation_error = worst.rotation;
    report_.rotation_error_time = worst.rotation_time;
    return chain.keys();
}

// LINEAR: one value per key. CUBICSPLINE: in-tangent, value, out-tangent per key, the tangents
// being the time derivative itself (the viewer scales them by the key interval); the first
// in-tangent and the last out-tangent, never used, are zero.
int GltfWriterImpl::sampler_output(BufferBuilder& buffer, const std::vector<Key>& keys, bool rotation) const {
    const bool cubic = options_.interpolation == GltfInterpolation::cubic;
    const int n = rotation ? 4 : 3;
    std::vector<float> data;
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const float* value = rotation ? keys[k].rotation.data() : keys[k].translation.data();
        const float* rate = rotation ? keys[k].rotation_rate.data() : keys[k].translation_rate.data();
        if (cubic) for (int i = 0; i < n; ++i) data.push_back(k == 0 ? 0.0f : rate[i]);
        for (int i = 0; i < n; ++i) data.push_back(value[i]);
        if (cubic) for (int i = 0; i < n; ++i) data.push_back(k + 1 == keys.size() ? 0.0f : rate[i]);
    }
    return buffer.add_floats(data, rotation ? "VEC4" : "VEC3", n, 0, false);
}

void GltfWriterImpl::finish() {
    if (times_.size() < 2) throw std::invalid_argument("glTF animation needs at least two sample times");
    const std::vector<Key> keys = build_keys();
    BufferBuilder buffer;
    std::vector<float> times(times_.begin(), times_.end());
    const int input = buffer.add_floats(times, "SCALAR", 1, 0, true);
    const int translation = sampler_output(buffer, keys, false);
    const int rotation = sampler_output(buffer, keys, true);

    ordered_json materials = ordered_json::array(), meshes = ordered_json::array(), nodes = ordered_json::array();
    ordered_json body{{"name", info_.name}};
    const std::vector<Vec3> outline = path_points(motion_, options_.path_line ? 32 : 8);
    if (options_.mesh) {
        double size = options_.mesh_size;
        if (!(size > 0)) {
            Vec3 lo = outline.front(), hi = outline.front();
            for (const Vec3& p : outline) {
                lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
                hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
            }
            size = 0.05 * norm(hi - lo);
            if (!(size > 0) || !std::isfinite(size)) size = 1;
        }
        materials.push_back(material("body", {1, 1, 1, 1}, 0.6));
        meshes.push_back(box_mesh(buffer, size, 0));
        body["mesh"] = 0;
    }
    // The pose at the first key, for viewers that show the scene without playing it.
    body["translation"] = widened(keys.front().translation);
    body["rotation"] = widened(keys.front().rotation);
    nodes.push_back(body);
    ordered_json roots = ordered_json::array({0});
    if (options_.path_line) {
        std::vector<float> points;
        for (const Vec3& p : outline)
            for (double c : {p.x, p.y, p.z}) points.push_back(static_cast<float>(c));
        const int position = buffer.add_floats(points, "VEC3", 3, kArrayBuffer, true);
        materials.push_back(material("path", {1, 0.75, 0.1, 1}, 1));
        ordered_json primitive{{"attributes", {{"POSITION", position}}},
                               {"mode", kLineStrip},
                               {"material", materials.size() - 1}};
        meshes.push_back({{"name", "path"}, {"primitives", ordered_json::array({primitive})}});
        nodes.push_back({{"name", info_.name + " path"}, {"mesh", meshes.size() - 1}});
        roots.push_back(nodes.size() - 1);
    }
    if (options_.z_up) {
        // -90 degrees about x: the spec's +z becomes glTF's +y, its +y becomes -z.
        const double h = std::sqrt(0.5);
        nodes.push_back({{"name", "z_up_to_y_up"}, {"rotation", {-h, 0.0, 0.0, h}}, {"children", roots}});
        roots = ordered_json::array({nodes.size() - 1});
    }

    const char* interpolation = options_.interpolation == GltfInterpolation::cubic ? "CUBICSPLINE" : "LINEAR";
    ordered_json animation{
        {"name", info_.name},
        {"channels", ordered_json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
                                          {{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}}})},
        {"samplers", ordered_json::array({{{"input", input}, {"interpolation", interpolation}, {"output", translation}},
                                          {{"input", input}, {"interpolation", interpolation}, {"output", rotation}}})}};
    if (report_.time_offset != 0) animation["extras"] = {{"time_offset", report_.time_offset}};

    ordered_json doc{{"asset", {{"version", "2.0"}, {"generator", std::string("scriptmotion ") + kVersion}}},
                     {"scene", 0},
                     {"scenes", ordered_json::array({{{"name", info_.name}, {"nodes", roots}}})},
                     {"nodes", nodes}};
    if (!meshes.empty()) {
        doc["meshes"] = meshes;
        doc["materials"] = materials;
    }
    doc["animations"] = ordered_json::array({animation});
    doc["accessors"] = buffer.accessors();
    doc["bufferViews"] = buffer.views();
    const std::string& bin = buffer.bytes();  // 4-aligned by construction
    ordered_json gltf_buffer{{"byteLength", bin.size()}};
    if (!options_.binary) gltf_buffer["uri"] = "data:application/octet-stream;base64," + base64(bin);
    doc["buffers"] = ordered_json::array({gltf_buffer});

    const auto replace = ordered_json::error_handler_t::replace;  // a name that is not UTF-8
    if (!options_.binary) {
        out_ << doc.dump(2, ' ', false, replace) << '\n';
    } else {
        // GLB: 12-byte header, a JSON chunk padded with spaces, a BIN chunk padded with zeros.
        std::string json = doc.dump(-1, ' ', false, replace);
        while (json.size() % 4 != 0) json.push_back(' ');
        if (json.size() + bin.size() > 0xFFFFFF00u) throw std::invalid_argument("the GLB file would exceed 4 GiB: sample less densely");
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
        out_.write(glb.data(), static_cast<std::streamsize>(glb.size()));
    }
    out_.flush();
}

}  // namespace

std::unique_ptr<GltfWriter> make_gltf_writer(std::ostream& out, const Motion& motion, const GltfOptions& options,
                                             const DocumentInfo& info) {
    return std::make_unique<GltfWriterImpl>(out, motion, options, info);
}

}  // namespace scriptmotion
