#include "output/gltf/gltf_document.hpp"

#include "output/gltf/viewer_curve.hpp"

#include <scriptmotion/version.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace scriptmotion::gltf {
namespace {

using nlohmann::ordered_json;

constexpr int kLineStrip = 3;  // primitive mode

// A box of edges size, size/2, size/4 along the body's x, y, z, each face its own colour
// (x red, y green, z blue; the negative faces darker), so that the orientation can be read.
ordered_json box_mesh(Buffer& buffer, double size, int material) {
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

}  // namespace

std::vector<Vec3> path_points(const Motion& motion, int per_piece) {
    const LengthConversion to_metres(motion.length_unit(), LengthUnit::m);
    std::vector<Vec3> points;
    const auto& pieces = motion.arc_length().path().pieces;
    for (std::size_t j = 0; j < pieces.size(); ++j) {
        for (int i = j == 0 ? 0 : 1; i <= per_piece; ++i) {
            const auto v = pieces[j].jet(static_cast<double>(i) / per_piece).value;
            points.push_back(converted(to_metres, Vec3{v[0], v[1], v[2]}));
        }
    }
    return points;
}

double box_size(double mesh_size, const std::vector<Vec3>& outline) {
    if (mesh_size > 0) return mesh_size;
    Vec3 lo = outline.front(), hi = outline.front();
    for (const Vec3& p : outline) {
        lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
        hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    const double size = 0.05 * norm(hi - lo);
    return size > 0 && std::isfinite(size) ? size : 1;
}

namespace {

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

// LINEAR: one value per key. CUBICSPLINE: in-tangent, value, out-tangent per key, the tangents
// being the time derivative itself (the viewer scales them by the key interval); the first
// key's in-tangent and the last out-tangent are zero. With a hold key (has_hold_key) the
// first entry is the first pose with zero tangents: with the first key's zero in-tangent, the
// Hermite between them is that pose throughout.
int sampler_output(Buffer& buffer, const std::vector<GltfKey>& keys, bool rotation, GltfInterpolation interpolation,
                   bool hold) {
    const bool cubic = interpolation == GltfInterpolation::cubic;
    const int n = rotation ? 4 : 3;
    std::vector<float> data;
    if (hold) {
        const float* value = rotation ? keys.front().rotation.data() : keys.front().translation.data();
        if (cubic) data.insert(data.end(), static_cast<std::size_t>(n), 0.0f);
        data.insert(data.end(), value, value + n);
        if (cubic) data.insert(data.end(), static_cast<std::size_t>(n), 0.0f);
    }
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const float* value = rotation ? keys[k].rotation.data() : keys[k].translation.data();
        const float* rate = rotation ? keys[k].rotation_rate.data() : keys[k].translation_rate.data();
        if (cubic) for (int i = 0; i < n; ++i) data.push_back(k == 0 ? 0.0f : rate[i]);
        for (int i = 0; i < n; ++i) data.push_back(value[i]);
        if (cubic) for (int i = 0; i < n; ++i) data.push_back(k + 1 == keys.size() ? 0.0f : rate[i]);
    }
    return buffer.add_floats(data, rotation ? "VEC4" : "VEC3", n, 0, false);
}

// What the document is made of, in the order its parts are added.
struct Parts {
    Buffer& buffer;
    ordered_json materials = ordered_json::array(), meshes = ordered_json::array(), nodes = ordered_json::array();
    ordered_json channels = ordered_json::array(), samplers = ordered_json::array();
    std::optional<std::size_t> box_mesh{}, path_material{};  // shared by every node and line
};

// One animated body: the accessors of its keys (after a hold key at t = 0 when the first key
// is later), a node named `name` carrying the box (when there is one) and posed at its first
// key, and its translation and rotation channels. Returns the node's index.
int add_body(Parts& parts, const std::string& name, const std::vector<GltfKey>& keys, GltfInterpolation interpolation,
             std::optional<double> box) {
    const bool hold = has_hold_key(keys);
    std::vector<float> times;
    if (hold) times.push_back(0.0f);
    for (const GltfKey& key : keys) times.push_back(static_cast<float>(key.time));
    const int input = parts.buffer.add_floats(times, "SCALAR", 1, 0, true);
    const int translation = sampler_output(parts.buffer, keys, false, interpolation, hold);
    const int rotation = sampler_output(parts.buffer, keys, true, interpolation, hold);
    ordered_json body{{"name", name}};
    if (box) {
        if (!parts.box_mesh) {
            parts.materials.push_back(material("body", {1, 1, 1, 1}, 0.6));
            parts.meshes.push_back(box_mesh(parts.buffer, *box, static_cast<int>(parts.materials.size()) - 1));
            parts.box_mesh = parts.meshes.size() - 1;
        }
        body["mesh"] = *parts.box_mesh;
    }
    // The pose at the first key, for viewers that show the scene without playing it.
    body["translation"] = widened(keys.front().translation);
    body["rotation"] = widened(keys.front().rotation);
    parts.nodes.push_back(body);
    const std::size_t node = parts.nodes.size() - 1;
    const char* mode = interpolation == GltfInterpolation::cubic ? "CUBICSPLINE" : "LINEAR";
    for (const auto& [path, output] : {std::pair{"translation", translation}, std::pair{"rotation", rotation}}) {
        parts.channels.push_back({{"sampler", parts.samplers.size()}, {"target", {{"node", node}, {"path", path}}}});
        parts.samplers.push_back({{"input", input}, {"interpolation", mode}, {"output", output}});
    }
    return static_cast<int>(node);
}

// The path as a LINE_STRIP on a node of its own. Returns the node's index.
int add_path_line(Parts& parts, const std::string& name, const std::vector<Vec3>& outline) {
    std::vector<float> points;
    for (const Vec3& p : outline)
        for (double c : {p.x, p.y, p.z}) points.push_back(static_cast<float>(c));
    const int position = parts.buffer.add_floats(points, "VEC3", 3, kArrayBuffer, true);
    if (!parts.path_material) {
        parts.materials.push_back(material("path", {1, 0.75, 0.1, 1}, 1));
        parts.path_material = parts.materials.size() - 1;
    }
    ordered_json primitive{{"attributes", {{"POSITION", position}}}, {"mode", kLineStrip}, {"material", *parts.path_material}};
    parts.meshes.push_back({{"name", "path"}, {"primitives", ordered_json::array({primitive})}});
    parts.nodes.push_back({{"name", name}, {"mesh", parts.meshes.size() - 1}});
    return static_cast<int>(parts.nodes.size()) - 1;
}

}  // namespace

ordered_json gltf_document(std::span<const AnimatedNode> nodes, std::span<const PathLine> lines,
                           std::optional<double> box, const GltfOptions& options, double time_offset,
                           const DocumentInfo& info, Buffer& buffer) {
    Parts parts{buffer};
    ordered_json roots = ordered_json::array();
    std::vector<ordered_json> children(nodes.size(), ordered_json::array());
    for (const AnimatedNode& node : nodes) {
        const int index = add_body(parts, node.name, *node.keys, options.interpolation, box);
        if (node.parent) children[*node.parent].push_back(index);
        else roots.push_back(index);
    }
    for (const PathLine& line : lines) {
        const int index = add_path_line(parts, line.name, line.points);
        if (line.parent) children[*line.parent].push_back(index);
        else roots.push_back(index);
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        if (!children[i].empty()) parts.nodes[i]["children"] = children[i];
    }
    if (options.z_up) {
        // -90 degrees about x: the spec's +z becomes glTF's +y, its +y becomes -z.
        const double h = std::sqrt(0.5);
        parts.nodes.push_back({{"name", "z_up_to_y_up"}, {"rotation", {-h, 0.0, 0.0, h}}, {"children", roots}});
        roots = ordered_json::array({parts.nodes.size() - 1});
    }

    ordered_json animation{{"name", info.name}, {"channels", parts.channels}, {"samplers", parts.samplers}};
    if (time_offset != 0) animation["extras"] = {{"time_offset", time_offset}};

    ordered_json doc{{"asset", {{"version", "2.0"}, {"generator", std::string("scriptmotion ") + kVersion}}},
                     {"scene", 0},
                     {"scenes", ordered_json::array({{{"name", info.name}, {"nodes", roots}}})},
                     {"nodes", parts.nodes}};
    if (!parts.meshes.empty()) {
        doc["meshes"] = parts.meshes;
        doc["materials"] = parts.materials;
    }
    doc["animations"] = ordered_json::array({animation});
    doc["accessors"] = buffer.accessors();
    doc["bufferViews"] = buffer.views();
    return doc;
}

ordered_json gltf_document(const Motion& motion, const GltfKeys& keys, const GltfOptions& options,
                           const DocumentInfo& info, Buffer& buffer) {
    // glTF's unit is the metre: the keys are already (make_key), the path and the box are made so here.
    const LengthConversion to_metres(motion.length_unit(), LengthUnit::m);
    std::vector<Vec3> outline = path_points(motion, options.path_line ? 32 : 8);
    std::optional<double> box;
    if (options.mesh) box = box_size(to_metres(options.mesh_size), outline);
    const AnimatedNode node{info.name, &keys.keys, std::nullopt};
    std::vector<PathLine> lines;
    if (options.path_line) lines.push_back({info.name + " path", std::move(outline), std::nullopt});
    return gltf_document(std::span(&node, 1), lines, box, options, keys.report.time_offset, info, buffer);
}

}  // namespace scriptmotion::gltf
