// glTF output of a scene (output/gltf_scene.hpp): the asset is read back with a player of our
// own (the JSON, the base64 or GLB buffer, the node hierarchy, Appendix C's cubic Hermite and
// slerp, the nodes' transforms composed from the root down as a viewer does) and compared with
// Scene::at's world states and each body's own motion.

#include "test_support.hpp"

#include <scriptmotion/output/gltf.hpp>
#include <scriptmotion/output/gltf_scene.hpp>
#include <scriptmotion/rotation/rotation.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/spec/spec.hpp>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

using namespace scriptmotion;
using namespace scriptmotion::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

fs::path rig_path() { return fs::path(SCRIPTMOTION_SOURCE_DIR) / "tests" / "gltf" / "scene_rig.yaml"; }

Scene scene_of(const std::string& yaml, const std::string& name = "scene.yaml") {
    return build_scene(parse_scene(yaml, name));
}

// tests/gltf/scene_crane.yaml: a dolly carrying a turning boom, a camera on the boom aimed at a
// point (look_at with a parent: a root node with its world motion) and a lens on the camera (a
// child of a look_at node).
fs::path crane_path() { return fs::path(SCRIPTMOTION_SOURCE_DIR) / "tests" / "gltf" / "scene_crane.yaml"; }

// A hub turning unevenly and a tip carried 8 m out on it: the tip's world error is about 8
// times the hub's rotation error, so local keys for the tolerance alone do not keep it.
const char* const kLongArm = R"(scriptmotion: 1
name: long_arm
bodies:
  hub:
    keys: [{t: 0, p: [0,0,0]}, {t: 3, p: [0.2,0,0]}]
    rotation:
      through: [{t: 0, axis: [0,0,1], angle_deg: 0}, {t: 1, axis: [0,0,1], angle_deg: 30},
                {t: 2, axis: [0,0,1], angle_deg: 150}, {t: 3, axis: [0,0,1], angle_deg: 170}]
  tip:
    parent: hub
    keys: [{t: 0, p: [8,0,0]}, {t: 3, p: [8.5,0,0.5]}]
)";

std::string base64_decode(const std::string& text) {
    std::string out;
    std::uint32_t bits = 0;
    int count = 0;
    const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (char c : text) {
        const std::size_t v = alphabet.find(c);
        if (v == std::string::npos) break;  // '=' padding
        bits = bits << 6 | static_cast<std::uint32_t>(v);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out.push_back(static_cast<char>((bits >> count) & 0xff));
        }
    }
    return out;
}

std::uint32_t u32_at(const std::string& bytes, std::size_t offset) {
    REQUIRE(offset + 4 <= bytes.size());
    std::uint32_t v = 0;
    for (int k = 3; k >= 0; --k) v = v << 8 | static_cast<unsigned char>(bytes[offset + static_cast<std::size_t>(k)]);
    return v;
}

// One animated node as a viewer reads it: key times, raw sampler outputs, its parent.
struct Channel {
    std::vector<double> times;
    std::vector<float> data;
    bool cubic = true;
};
struct PlayedNode {
    std::string name;
    int parent = -1;
    Channel translation, rotation;
    bool animated = false;
    Vec3 rest_translation;
    Quat rest_rotation;
};

// Appendix C of glTF 2.0: cubic Hermite with tangents scaled by the key interval (then
// normalised for rotation), lerp, and slerp the short way.
std::array<double, 4> play(const Channel& c, int n, double t, bool rotation) {
    const std::size_t keys = c.times.size();
    const auto it = std::upper_bound(c.times.begin(), c.times.end(), t);
    std::size_t k = it == c.times.begin() ? 0 : static_cast<std::size_t>(it - c.times.begin()) - 1;
    k = std::min(k, keys - 2);
    const double td = c.times[k + 1] - c.times[k], s = std::clamp((t - c.times[k]) / td, 0.0, 1.0);
    const auto v = [&](std::size_t key, int part, int i) -> double {
        return c.cubic ? c.data[(3 * key + static_cast<std::size_t>(part)) * n + i] : c.data[key * n + i];
    };
    std::array<double, 4> r{};
    if (c.cubic) {
        for (int i = 0; i < n; ++i) {
            r[i] = (2 * s * s * s - 3 * s * s + 1) * v(k, 1, i) + td * (s * s * s - 2 * s * s + s) * v(k, 2, i) +
                   (-2 * s * s * s + 3 * s * s) * v(k + 1, 1, i) + td * (s * s * s - s * s) * v(k + 1, 0, i);
        }
    } else if (!rotation) {
        for (int i = 0; i < n; ++i) r[i] = (1 - s) * v(k, 1, i) + s * v(k + 1, 1, i);
    } else {
        double d = 0;
        for (int i = 0; i < 4; ++i) d += v(k, 1, i) * v(k + 1, 1, i);
        const double a = std::acos(std::min(1.0, std::abs(d))), sign = d < 0 ? -1 : 1;
        const double w0 = a > 1e-9 ? std::sin(a * (1 - s)) / std::sin(a) : 1 - s;
        const double w1 = a > 1e-9 ? std::sin(a * s) / std::sin(a) : s;
        for (int i = 0; i < 4; ++i) r[i] = w0 * v(k, 1, i) + sign * w1 * v(k + 1, 1, i);
    }
    if (rotation) {
        const double m = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
        for (double& x : r) x /= m;
    }
    return r;
}

struct Pose {
    Vec3 position;
    Quat orientation;
};

// A glTF asset read back and played.
struct Player {
    json doc;
    std::string bin;
    std::vector<PlayedNode> nodes;
    std::vector<int> roots;

    std::vector<float> floats(int index) const {
        const json& accessor = doc["accessors"][index];
        REQUIRE(accessor["componentType"] == 5126);
        const json& view = doc["bufferViews"][accessor["bufferView"].get<int>()];
        const std::size_t offset = view.value("byteOffset", 0u) + accessor.value("byteOffset", 0u);
        const std::string type = accessor["type"];
        const std::size_t width = type == "SCALAR" ? 1 : type == "VEC3" ? 3 : 4;
        const std::size_t n = accessor["count"].get<std::size_t>() * width;
        REQUIRE(offset + 4 * n <= bin.size());
        std::vector<float> out(n);
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t bits = u32_at(bin, offset + 4 * i);
            std::memcpy(&out[i], &bits, 4);
        }
        return out;
    }

    void load() {
        for (const json& node : doc["nodes"]) {
            PlayedNode p;
            p.name = node["name"];
            if (node.contains("translation")) {
                const auto& t = node["translation"];
                p.rest_translation = {t[0], t[1], t[2]};
            }
            if (node.contains("rotation")) {
                const auto& r = node["rotation"];
                p.rest_rotation = Quat{r[3], r[0], r[1], r[2]};
            }
            nodes.push_back(p);
        }
        for (std::size_t i = 0; i < doc["nodes"].size(); ++i) {
            for (const json& child : doc["nodes"][i].value("children", json::array())) {
                REQUIRE(nodes[child.get<std::size_t>()].parent == -1);  // a forest
                nodes[child.get<std::size_t>()].parent = static_cast<int>(i);
            }
        }
        for (const json& root : doc["scenes"][0]["nodes"]) roots.push_back(root);
        REQUIRE(doc["animations"].size() == 1);
        const json& animation = doc["animations"][0];
        for (const json& channel : animation["channels"]) {
            const json& sampler = animation["samplers"][channel["sampler"].get<int>()];
            PlayedNode& node = nodes[channel["target"]["node"].get<std::size_t>()];
            Channel c;
            for (float t : floats(sampler["input"])) c.times.push_back(t);
            c.data = floats(sampler["output"]);
            c.cubic = sampler["interpolation"] == "CUBICSPLINE";
            node.animated = true;
            if (channel["target"]["path"] == "translation") node.translation = c;
            else if (channel["target"]["path"] == "rotation") node.rotation = c;
            else FAIL("unexpected channel");
        }
    }

    bool has(const std::string& name) const {
        return std::any_of(nodes.begin(), nodes.end(), [&](const PlayedNode& n) { return n.name == name; });
    }
    int find(const std::string& name) const {
        for (std::size_t i = 0; i < nodes.size(); ++i)
            if (nodes[i].name == name) return static_cast<int>(i);
        FAIL("no node " << name);
        return -1;
    }

    Pose local(int i, double t) const {
        const PlayedNode& n = nodes[static_cast<std::size_t>(i)];
        if (!n.animated) return {n.rest_translation, n.rest_rotation};
        const auto p = play(n.translation, 3, t, false);
        const auto q = play(n.rotation, 4, t, true);
        return {{p[0], p[1], p[2]}, Quat{q[3], q[0], q[1], q[2]}};
    }

    // The node's world pose: the transforms of its ancestors composed from the root down.
    Pose world(int i, double t) const {
        const Pose l = local(i, t);
        const int parent = nodes[static_cast<std::size_t>(i)].parent;
        if (parent < 0) return l;
        const Pose p = world(parent, t);
        return {p.position + rotate(p.orientation, l.position), p.orientation * l.orientation};
    }
};

Player read_asset(const std::string& bytes) {
    Player p;
    if (bytes.substr(0, 4) == "glTF") {
        REQUIRE(u32_at(bytes, 8) == bytes.size());
        const std::uint32_t json_length = u32_at(bytes, 12);
        p.doc = json::parse(bytes.substr(20, json_length));
        const std::size_t bin_at = 20 + json_length;
        p.bin = bytes.substr(bin_at + 8, u32_at(bytes, bin_at));
    } else {
        p.doc = json::parse(bytes);
        const std::string uri = p.doc["buffers"][0]["uri"];
        const std::string prefix = "data:application/octet-stream;base64,";
        REQUIRE(uri.rfind(prefix, 0) == 0);
        p.bin = base64_decode(uri.substr(prefix.size()));
    }
    p.load();
    return p;
}

std::string written(const Scene& scene, const GltfSceneKeys& keys, GltfOptions options = {}) {
    std::ostringstream out;
    DocumentInfo info;
    info.name = scene.name();
    write_gltf_scene(out, scene, keys, options, info);
    return out.str();
}

std::vector<State> world_at(const Scene& scene, double t) {
    std::vector<State> world(scene.size());
    scene.at(t, world);
    return world;
}

// Exact equality: CHECK(a == b) on two Vec3 fails here for equal values (doctest 2.4's
// decomposition and C++20's defaulted operator==), so the test compares components.
bool same(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

Vec3 float_vec(const Vec3& v) { return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)}; }

// The largest world errors of every body over the file: `per_interval` - 1 points in every
// interval between consecutive key times of all the nodes (a superset of any chain's).
struct WorldErrors {
    std::map<std::string, double> position, rotation;
};
WorldErrors world_errors(const Scene& scene, const Player& p, int per_interval) {
    std::vector<double> times;
    for (const PlayedNode& n : p.nodes) times.insert(times.end(), n.translation.times.begin(), n.translation.times.end());
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    WorldErrors e;
    for (std::size_t k = 0; k + 1 < times.size(); ++k) {
        for (int i = 1; i < per_interval; ++i) {
            const double t = times[k] + (times[k + 1] - times[k]) * i / per_interval;
            const std::vector<State> world = world_at(scene, t);
            for (std::size_t b = 0; b < scene.size(); ++b) {
                const std::string& name = scene.body(b).name;
                if (!p.has(name)) continue;
                const Pose pose = p.world(p.find(name), t);
                e.position[name] = std::max(e.position[name], norm(world[b].position - pose.position));
                e.rotation[name] = std::max(e.rotation[name], rotation_angle(world[b].orientation, pose.orientation));
            }
        }
    }
    return e;
}

}  // namespace

TEST_CASE("gltf scene: one node per body, named after it, the hierarchy as parent-child nodes, look_at at the root") {
    const Scene scene = build_scene(load_scene(rig_path().string()));
    const GltfSceneKeys keys = gltf_scene_keys_at(scene, SampleTimes::every(0, 4, 0.1), GltfInterpolation::cubic);
    for (const bool binary : {false, true}) {
        GltfOptions options;
        options.binary = binary;
        const Player p = read_asset(written(scene, keys, options));
        REQUIRE(p.nodes.size() == 3);
        const int table = p.find("table"), slider = p.find("slider"), camera = p.find("camera");
        CHECK(p.nodes[static_cast<std::size_t>(slider)].parent == table);
        CHECK(p.nodes[static_cast<std::size_t>(table)].parent == -1);
        CHECK(p.nodes[static_cast<std::size_t>(camera)].parent == -1);  // it looks at the slider: a root
        CHECK(p.roots == std::vector<int>{table, camera});
        for (const PlayedNode& n : p.nodes) CHECK(n.animated);
        CHECK(p.doc["animations"][0]["channels"].size() == 6);
        CHECK(p.doc["scenes"][0]["name"] == "turntable_rig");
        // One box, shared by every node.
        CHECK(p.doc["meshes"].size() == 1);
        for (const json& node : p.doc["nodes"]) CHECK(node["mesh"] == 0);
    }
    CHECK(keys.nodes[1].channels == GltfChannels::own);
    CHECK(keys.nodes[2].channels == GltfChannels::world);

    SUBCASE("a look_at body with a parent is a root; a body it carries stays its child") {
        const Scene crane = build_scene(load_scene(crane_path().string()));
        const Player c = read_asset(written(crane, gltf_scene_keys_at(crane, SampleTimes::every(0, 3, 0.25),
                                                                     GltfInterpolation::cubic)));
        CHECK(c.nodes[static_cast<std::size_t>(c.find("boom"))].parent == c.find("dolly"));
        CHECK(c.nodes[static_cast<std::size_t>(c.find("camera"))].parent == -1);
        CHECK(c.nodes[static_cast<std::size_t>(c.find("lens"))].parent == c.find("camera"));
        CHECK(c.roots == std::vector<int>{c.find("dolly"), c.find("camera")});
    }
    SUBCASE("--path-line: each body's own path on its parent's node; --up z wraps the roots") {
        GltfOptions options;
        options.path_line = true;
        options.z_up = true;
        const Player l = read_asset(written(scene, keys, options));
        REQUIRE(l.nodes.size() == 3 + 3 + 1);
        CHECK(l.nodes[static_cast<std::size_t>(l.find("slider path"))].parent == l.find("table"));
        CHECK(l.nodes[static_cast<std::size_t>(l.find("table path"))].parent == l.find("z_up_to_y_up"));
        CHECK(l.nodes[static_cast<std::size_t>(l.find("camera path"))].parent == l.find("z_up_to_y_up"));
        CHECK(l.roots == std::vector<int>{l.find("z_up_to_y_up")});
        CHECK(l.doc["materials"].size() == 2);
    }
}

TEST_CASE("gltf scene: a child's channels are its own motion, a look_at body's its world motion, in float32") {
    const Scene scene = build_scene(load_scene(rig_path().string()));
    const std::vector<double> times{0, 0.3, 1.1, 2, 2.7, 4};
    const GltfSceneKeys keys = gltf_scene_keys_at(scene, SampleTimes::listed(times), GltfInterpolation::cubic);
    const Player p = read_asset(written(scene, keys));
    const std::size_t slider = *scene.find("slider"), camera = *scene.find("camera");
    const PlayedNode& s = p.nodes[static_cast<std::size_t>(p.find("slider"))];
    const PlayedNode& c = p.nodes[static_cast<std::size_t>(p.find("camera"))];
    REQUIRE(s.translation.times.size() == times.size());
    REQUIRE(c.translation.times.size() == times.size());
    int moving = 0;
    for (std::size_t k = 0; k < times.size(); ++k) {
        CHECK(s.translation.times[k] == static_cast<float>(times[k]));
        // Keys are at the times rounded to float32, where the motion is evaluated again.
        const double t = static_cast<float>(times[k]);
        const State own = scene.body(slider).motion.at(t);
        const State world = world_at(scene, t)[camera];
        const Vec3 sv{s.translation.data[(3 * k + 1) * 3], s.translation.data[(3 * k + 1) * 3 + 1],
                      s.translation.data[(3 * k + 1) * 3 + 2]};
        const Vec3 cv{c.translation.data[(3 * k + 1) * 3], c.translation.data[(3 * k + 1) * 3 + 1],
                      c.translation.data[(3 * k + 1) * 3 + 2]};
        CHECK(same(sv, float_vec(own.position)));
        CHECK(same(cv, float_vec(world.position)));
        // The slider's world position is not its own: the channel is in the table's frame.
        if (norm(world_at(scene, t)[slider].position - own.position) > 0.1) ++moving;
        for (const auto& [node, q] : {std::pair{&s, own.orientation}, std::pair{&c, world.orientation}}) {
            const float* r = &node->rotation.data[(3 * k + 1) * 4];
            const double sign = r[3] * q.w + r[0] * q.x + r[1] * q.y + r[2] * q.z < 0 ? -1 : 1;
            CHECK(r[0] == static_cast<float>(sign * q.x));
            CHECK(r[1] == static_cast<float>(sign * q.y));
            CHECK(r[2] == static_cast<float>(sign * q.z));
            CHECK(r[3] == static_cast<float>(sign * q.w));
        }
    }
    CHECK(moving >= 4);
    // The aim: the camera's -z axis points at the slider at every key.
    for (double t : times) {
        const std::vector<State> world = world_at(scene, t);
        const Vec3 aim = rotate(world[camera].orientation, Vec3{0, 0, -1});
        const Vec3 to = world[slider].position - world[camera].position;
        CHECK(norm(cross(aim, to)) / norm(to) < 1e-12);
    }
}

TEST_CASE("gltf scene: played back, the composed hierarchy follows Scene::at, and the library measures what a viewer sees") {
    for (const fs::path& file : {rig_path(), crane_path()}) {
        const Scene scene = build_scene(load_scene(file.string()));
        INFO(scene.name());
        for (const GltfInterpolation interpolation : {GltfInterpolation::cubic, GltfInterpolation::linear}) {
            const GltfSceneKeys keys =
                gltf_scene_keys_at(scene, SampleTimes::every(scene.start_time(), scene.end_time(), 0.02), interpolation);
            GltfOptions options;
            options.interpolation = interpolation;
            const Player p = read_asset(written(scene, keys, options));
            WorldErrors e = world_errors(scene, p, 4);  // at 1/4, 1/2, 3/4: what the library measured
            for (const GltfSceneNode& node : keys.nodes) {
                const std::string& name = scene.body(node.body).name;
                INFO(name);
                CHECK(e.position[name] == doctest::Approx(node.world.position_error).epsilon(1e-6).scale(1e-12));
                CHECK(e.rotation[name] == doctest::Approx(node.world.rotation_error).epsilon(1e-6).scale(1e-12));
                // At dt 0.02 the Hermite is near float32 resolution, lerp and slerp within h^2/8 max|a|.
                const double bound = interpolation == GltfInterpolation::cubic ? 1e-5 : 2e-3;
                CHECK(e.position[name] < bound);
                CHECK(e.rotation[name] < bound);
            }
        }
    }
}

TEST_CASE("gltf scene: --tolerance keeps every body's world curve within TOL, tightening the chain's local keys") {
    for (const char* yaml : {"rig", "crane", kLongArm}) {
        const std::string which = yaml;
        const Scene scene = which == "rig"     ? build_scene(load_scene(rig_path().string()))
                            : which == "crane" ? build_scene(load_scene(crane_path().string()))
                                               : scene_of(yaml);
        INFO(scene.name());
        for (const double tolerance : {1e-3, 1e-5}) {
            INFO(tolerance);
            const GltfSceneKeys keys = gltf_scene_keys_within(scene, scene.start_time(), scene.end_time(), tolerance,
                                                              GltfInterpolation::cubic, 1000000);
            const Player p = read_asset(written(scene, keys));
            // Measured independently, densely: 8 points a union interval, not only 1/4, 1/2, 3/4.
            WorldErrors e = world_errors(scene, p, 8);
            for (std::size_t n = 0; n < keys.nodes.size(); ++n) {
                const GltfSceneNode& node = keys.nodes[n];
                const std::string& name = scene.body(node.body).name;
                INFO(name);
                CHECK(node.world.position_error <= tolerance);
                CHECK(node.world.rotation_error <= tolerance);
                CHECK(e.position[name] <= 1.5 * tolerance);
                CHECK(e.rotation[name] <= 1.5 * tolerance);
                MESSAGE(scene.name() << " TOL " << tolerance << " " << name << ": " << node.keys.keys.size()
                                     << " keys, local tolerance " << keys.local_tolerance[n] << ", world error "
                                     << e.position[name] << " / " << e.rotation[name] << " rad");
            }
        }
    }
    // The tip's world error includes the hub's rotation error times its lever arm: planned on
    // the tolerance alone it is over; the chain was tightened, the hub's keys with it.
    const Scene arm = scene_of(kLongArm);
    const std::size_t hub = *arm.find("hub"), tip = *arm.find("tip");
    GltfSceneKeys keys = gltf_scene_keys_within(arm, 0, 3, 1e-4, GltfInterpolation::cubic, 1000000);
    CHECK(keys.rounds >= 1);
    CHECK(keys.local_tolerance[hub] < 1e-4);
    CHECK(keys.local_tolerance[tip] < 1e-4);
    // Undo the tightening: the hub's keys for 1e-4 alone leave the tip's world curve over it.
    GltfSceneSelection hub_alone;
    hub_alone.body = hub;
    hub_alone.frame = SceneFrame::world;
    const GltfSceneKeys loose = gltf_scene_keys_within(arm, 0, 3, 1e-4, GltfInterpolation::cubic, 1000000, hub_alone);
    keys.nodes[hub].keys = loose.nodes[0].keys;
    const Player p = read_asset(written(arm, keys));
    WorldErrors e = world_errors(arm, p, 4);
    CHECK(e.position["tip"] > 1e-4);
    MESSAGE("long_arm: tip's world error with the hub planned for 1e-4 alone: " << e.position["tip"]);
}

TEST_CASE("gltf scene: --body NAME writes that body alone, a root node with its world motion") {
    const Scene scene = build_scene(load_scene(rig_path().string()));
    const std::size_t slider = *scene.find("slider");
    GltfSceneSelection only;
    only.body = slider;
    const GltfSceneKeys keys = gltf_scene_keys_within(scene, 0, 4, 1e-4, GltfInterpolation::cubic, 100000, only);
    REQUIRE(keys.nodes.size() == 1);
    CHECK(keys.nodes[0].channels == GltfChannels::world);
    CHECK(!keys.nodes[0].parent);
    GltfOptions options;
    options.path_line = true;
    const Player p = read_asset(written(scene, keys, options));
    REQUIRE(p.nodes.size() == 2);
    CHECK(p.nodes[0].name == "slider");
    CHECK(p.nodes[1].name == "slider path");
    CHECK(p.roots == std::vector<int>{0, 1});
    WorldErrors e = world_errors(scene, p, 8);
    CHECK(e.position["slider"] <= 1.5e-4);
    CHECK(e.rotation["slider"] <= 1.5e-4);
    // --frame parent: its own motion, as a root.
    only.frame = SceneFrame::parent;
    const GltfSceneKeys own = gltf_scene_keys_at(scene, SampleTimes::listed({0, 1, 2.5, 4}), GltfInterpolation::cubic, only);
    const Player o = read_asset(written(scene, own));
    const State s = scene.body(slider).motion.at(2.5);
    const std::vector<float>& d = o.nodes[0].translation.data;
    CHECK(same(Vec3{d[(3 * 2 + 1) * 3], d[(3 * 2 + 1) * 3 + 1], d[(3 * 2 + 1) * 3 + 2]}, float_vec(s.position)));
}

TEST_CASE("gltf scene: a single-body spec's asset is the one body's asset, byte for byte") {
    const fs::path spec = fs::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples" / "10_follow_path_helix.yaml";
    const std::string yaml = read_file(spec);
    const Motion motion = motion_from_yaml(yaml, spec.string());
    const Scene scene = scene_of(yaml, spec.string());
    REQUIRE(scene.size() == 1);
    DocumentInfo info;
    info.name = motion.name();
    info.t0 = motion.start_time();
    info.t1 = motion.end_time();
    for (const bool path_line : {false, true}) {
        GltfOptions options;
        options.path_line = path_line;
        std::ostringstream one, many;
        auto writer = make_gltf_writer(one, motion, options, info);
        Sampler sampler(motion);
        sampler.run(SampleTimes::every(info.t0, info.t1, 0.05), *writer);
        writer->finish();
        CHECK(scene.body(0).name == motion.name());
        write_gltf_scene(many, scene, gltf_scene_keys_at(scene, SampleTimes::every(info.t0, info.t1, 0.05),
                                                        GltfInterpolation::cubic), options, info);
        CHECK(one.str() == many.str());

        std::ostringstream planned, planned_scene;
        write_gltf(planned, motion, gltf_keys_within(motion, info.t0, info.t1, 1e-4, GltfInterpolation::cubic, 100000),
                   options, info);
        write_gltf_scene(planned_scene, scene,
                         gltf_scene_keys_within(scene, info.t0, info.t1, 1e-4, GltfInterpolation::cubic, 100000),
                         options, info);
        CHECK(planned.str() == planned_scene.str());
    }
}

TEST_CASE("gltf scene: refusals") {
    const Scene scene = build_scene(load_scene(rig_path().string()));
    CHECK_THROWS_AS(gltf_scene_keys_at(scene, SampleTimes::listed({1}), GltfInterpolation::cubic), std::invalid_argument);
    CHECK_THROWS_AS(gltf_scene_keys_at(scene, SampleTimes::listed({1, 0.5}), GltfInterpolation::cubic), std::invalid_argument);
    CHECK_THROWS_AS(gltf_scene_keys_within(scene, 0, 4, 0, GltfInterpolation::cubic, 1000), std::invalid_argument);
    // The keys of all the nodes count against max_keys.
    CHECK_THROWS_WITH_AS(gltf_scene_keys_within(scene, 0, 4, 1e-6, GltfInterpolation::cubic, 60),
                         doctest::Contains("keys"), std::invalid_argument);
}
