// Scenes at the edges (issue 26): a close approach of a look_at target hidden between the
// check's samples behind decoy dips, the aim parallel to up between samples, a target too far
// for a double's square, names from the file in messages (escaped, cut, lists cut with a
// count), --body "", the stated limits (scriptmotion-spec(5) SCENES), shared motions, and no
// NaN or inf in any output of the example scenes.

#include "test_support.hpp"

#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/output/gltf_scene.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/summary/summary.hpp>
#include <scriptmotion/scene/scene.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

// The time in "... at t = T (body at ...": where the check says it happens.
double reported_time(const std::string& message) {
    const auto at = message.find(" at t = ");
    REQUIRE(at != std::string::npos);
    return std::stod(message.substr(at + 8));
}

// A cart and a camera on the same motion; a probe carried by the cart runs along a line
// through the cart's origin, turning back 12 times 1e-3 short of it (the decoy dips, sampled
// nearer than the real pass) before it passes through it fast at t ~ 3.7, between samples.
// There the camera's target is its own position to the last bit (10 + 1e-17 - 10 = 0): the
// check of a fixed count of the lowest sampled minima accepted this, and eval gave NaN.
std::string hidden_approach(const std::string& camera_rotation) {
    std::string timing = "[[0, 1.3]";
    for (int k = 1; k < 25; ++k) timing += ", [" + std::to_string(k * 0.15) + ", " + (k % 2 ? "1.47" : "1.3") + "]";
    timing += ", [3.65, 1.3], [3.7, 1.3], [3.705, 2.8], [3.75, 2.8], [4, 2.8]]";
    return "scriptmotion: 1\nbodies:\n"
           "  camera:\n"
           "    path: {through: [[10, 0, 0], [12, 0, 1]]}\n"
           "    timing: {constant_speed: {start: 0, duration: 4}}\n" +
           camera_rotation +
           "  cart:\n"
           "    path: {through: [[10, 0, 0], [12, 0, 1]]}\n"
           "    timing: {constant_speed: {start: 0, duration: 4}}\n"
           "  probe:\n"
           "    parent: cart\n"
           "    path: {through: [[-1, -1, 0], [1, 1, 0]]}\n"
           "    timing: {bspline: {points: " + timing + "}}\n";
}

double distance_at(const Scene& scene, std::size_t a, std::size_t b, double t) {
    std::vector<State> world(scene.size());
    scene.at(t, world);
    return norm(world[a].position - world[b].position);
}

}  // namespace

TEST_CASE("look_at check: a pass through the target between samples, behind decoy dips, is refused with its time") {
    const std::string message = scene_build_error(hidden_approach("    rotation: {look_at: {body: probe}}\n"));
    CAPTURE(message);
    CHECK(message.rfind("scene.yaml:6:25: error: bodies.camera.rotation.look_at: the target comes within ", 0) == 0);
    // The same bodies without the aim: at the reported time the probe is within the threshold
    // (1e-9 of the scene's size, about 12) of the camera; the decoys stay 8e-4 away or more.
    const Scene plain = scene_from_yaml(hidden_approach(""));
    const double t = reported_time(message);
    CHECK(t > 3.6);
    CHECK(t < 3.75);
    CHECK(distance_at(plain, 0, 2, t) <= 1.31e-8);
    double decoys = INFINITY;
    for (int k = 0; k <= 3500; ++k) decoys = std::min(decoys, distance_at(plain, 0, 2, k * 1e-3));
    CHECK(decoys > 5e-4);
}

TEST_CASE("look_at check: the aim parallel to up between samples is refused with its time") {
    // The target crosses straight over the camera fast, 1e-9 off the vertical, once in 4 s.
    const std::string yaml = "scriptmotion: 1\nbodies:\n"
                             "  camera:\n"
                             "    keys: [{t: 0, p: [0, 0, 0]}, {t: 4, p: [0, 0, 1e-3]}]\n"
                             "    rotation: {look_at: {body: bird, up: [0, 0, 1]}}\n"
                             "  bird:\n"
                             "    keys: [{t: 0, p: [-100, 1e-9, 1]}, {t: 4, p: [30, 1e-9, 1]}]\n";
    const std::string message = scene_build_error(yaml);
    CHECK(message.find("bodies.camera.rotation.look_at: the direction to the target comes within 1e-6 rad of the up "
                       "direction [0, 0, 1]") != std::string::npos);
    // Independently: at the reported time the direction is within 1e-6 rad of up.
    std::string plain = yaml;
    plain.erase(plain.find("    rotation:"), plain.find("  bird:") - plain.find("    rotation:"));
    const Scene s = scene_from_yaml(plain);
    std::vector<State> world(s.size());
    s.at(reported_time(message), world);
    const Vec3 d = world[1].position - world[0].position;
    CHECK(norm(cross(d / norm(d), Vec3{0, 0, 1})) <= std::sin(1e-6));
}

TEST_CASE("look_at check: a clear scene passes; a target 1e200 away is no 'inf' in any message") {
    // A subject that comes as near as 1e-3 (well above the threshold) is proven clear.
    CHECK(scene_build_error("scriptmotion: 1\nbodies:\n  cam:\n    keys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [1, 0, 0]}]\n"
                      "    rotation: {look_at: {body: subject}}\n"
                      "  subject:\n    keys: [{t: 0, p: [0.5, 1e-3, -1]}, {t: 1, p: [0.5, 1e-3, 1]}]\n") == "");
    // A point 1e200 away: refused at the point, saying "farther than", with no inf or nan.
    for (const std::string point : {"[1e200, 0, 0]", "[1e200, 1e200, 1e200]", "[1e300, -1e300, 0]"}) {
        CAPTURE(point);
        const std::string text = scene_build_error("scriptmotion: 1\nkeys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [1, 0, 0]}]\n"
                                             "rotation: {look_at: {point: " + point + "}}\n");
        CHECK(text.rfind("scene.yaml:3:29: error: rotation.look_at.point: the point is farther than 1e150 length units", 0) == 0);
        CHECK(text.find("inf") == std::string::npos);
        CHECK(text.find("nan") == std::string::npos);
    }
    // Within the range, the aim's state is finite everywhere.
    const Motion m = motion_from_yaml("scriptmotion: 1\nkeys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [1, 0, 0]}]\n"
                                      "rotation: {look_at: {point: [1e150, -1e150, 1e150]}}\n");
    for (int k = 0; k <= 100; ++k) {
        const State s = m.at(k / 100.0);
        for (double v : {s.orientation.w, s.orientation.x, s.angular_velocity.x, s.angular_acceleration.z}) CHECK(std::isfinite(v));
    }
}

TEST_CASE("scene names in messages: escaped, cut to 80 characters, lists cut with a count") {
    const std::string motion = "    keys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [1, 0, 0]}]\n";
    // ESC and U+202E in an unknown parent and an unknown look_at.body.
    const std::string esc = scene_build_error("scriptmotion: 1\nbodies:\n  a:\n    parent: \"x\\e[31my\"\n" + motion);
    CHECK(esc.find('\x1b') == std::string::npos);
    CHECK(esc.find("unknown body 'x\\x1b[31my'") != std::string::npos);
    const std::string rlo = scene_build_error("scriptmotion: 1\nbodies:\n  a:\n" + motion +
                                        "    rotation: {look_at: {body: \"ab\\u202Ecd\"}}\n");
    CHECK(rlo.find("\xe2\x80\xae") == std::string::npos);
    CHECK(rlo.find("unknown body 'ab\\u202ecd'") != std::string::npos);
    // A 1 MiB name gives a short message with the name's length.
    const std::string huge(1 << 20, 'n');
    const std::string big = scene_build_error("scriptmotion: 1\nbodies:\n  a:\n    parent: " + huge + "\n" + motion);
    CHECK(big.find("(1048576 bytes)") != std::string::npos);
    CHECK(big.size() < 400);
    // 1000 bodies with 64-character names: the list shows 10 and counts the rest.
    std::string yaml = "scriptmotion: 1\nbodies:\n";
    for (int i = 0; i < 1000; ++i) {
        std::string name = "body_" + std::to_string(i);
        name += std::string(64 - name.size(), 'x');
        yaml += "  " + name + ":\n" + (i == 999 ? "    parent: nobody\n" : "") + motion;
    }
    const std::string many = scene_build_error(yaml);
    CHECK(many.find(", ... and 990 more)") != std::string::npos);
    CHECK(many.size() < 1200);
    CHECK(quote_list({"a", "b\n"}) == "'a', 'b\\n'");
}

TEST_CASE("scene limits: 5000 bodies, 64 dependencies (scriptmotion-spec(5) SCENES)") {
    const std::string motion = "    keys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [1, 0, 0]}]\n";
    auto bodies = [&](int n, bool chain) {
        std::string yaml = "scriptmotion: 1\nbodies:\n";
        for (int i = 0; i < n; ++i) {
            yaml += "  b" + std::to_string(i) + ":\n" + (chain && i ? "    parent: b" + std::to_string(i - 1) + "\n" : "") + motion;
        }
        return yaml;
    };
    CHECK(scene_build_error(bodies(5000, false)) == "");
    CHECK(scene_build_error(bodies(5001, false)) ==
          "scene.yaml:3:3: error: bodies: 5001 bodies are more than the 5000 a scene may have");
    CHECK(scene_build_error(bodies(65, true)) == "");
    const std::string deep = scene_build_error(bodies(66, true));
    CHECK(deep.find("bodies.b65.parent: the body depends on 65 others") != std::string::npos);
    CHECK(deep.find("more than the 64 a body may depend on") != std::string::npos);
}

TEST_CASE("shared motions: aliased bodies build one motion and give the same states as bodies built apart") {
    std::string keys = "[";
    for (int i = 0; i < 100; ++i) {
        keys += (i ? ", " : "") + std::string("{t: ") + std::to_string(i) + ", p: [" + std::to_string(std::cos(i / 7.0)) +
                ", " + std::to_string(std::sin(i / 5.0)) + ", " + std::to_string(i * 0.01) + "]}";
    }
    keys += "]";
    const std::string aliased = "scriptmotion: 1\nbodies:\n  a: &m\n    keys: " + keys + "\n  b: *m\n  c:\n    parent: a\n    keys: " + keys + "\n";
    const Scene shared = scene_from_yaml(aliased);
    const Motion apart = motion_from_yaml("scriptmotion: 1\nkeys: " + keys + "\n");
    std::vector<State> world(shared.size());
    for (int k = 0; k <= 990; ++k) {
        const double t = k * 0.1;
        shared.at(t, world);
        const State s = apart.at(t);
        CHECK(world[0].position == s.position);
        CHECK(world[1].position == s.position);
        CHECK(world[1].velocity == s.velocity);
        CHECK(shared.body(2).motion.at(t).acceleration == s.acceleration);  // c's own motion: equal text
    }
}

TEST_CASE("--body \"\" is a usage error in eval and plot") {
    ScratchDir dir("body-empty");
    write_file(dir / "s.yaml", "scriptmotion: 1\nbodies:\n  a:\n    keys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [1, 0, 0]}]\n");
    for (const std::string command : {"eval", "plot"}) {
        CAPTURE(command);
        const CommandResult r = run_cli_in(dir.path, command + " s.yaml --body '' -o out");
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.err.find("--body") != std::string::npos);
        CHECK(r.err.find("an empty name names no body") != std::string::npos);
        CHECK(!std::filesystem::exists(dir / "out"));
    }
}

TEST_CASE("no NaN or inf in any output of the example scenes (every body, every format)") {
    const std::filesystem::path scenes = std::filesystem::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "scenes";
    int checked = 0;
    for (const auto& entry : std::filesystem::directory_iterator(scenes)) {
        CAPTURE(entry.path().string());
        const std::string spec = "'" + entry.path().string() + "'";
        for (const std::string& args : {"eval " + spec + " --samples 2001", "eval " + spec + " --samples 501 --format jsonl",
                                       "eval " + spec + " --samples 501 --frame parent --body-frame", "info " + spec,
                                       "info " + spec + " --json"}) {
            CAPTURE(args);
            const CommandResult r = run_cli(args);
            CHECK(r.status == 0);
            CHECK(!r.out.empty());
            for (const char* bad : {"nan", "inf"}) CHECK(r.out.find(bad) == std::string::npos);
            if (args.rfind("eval", 0) == 0) CHECK(r.out.find("null") == std::string::npos);  // JSON's NaN
        }
        // The library's states at many times, every field.
        const Scene s = build_scene(load_scene(entry.path().string()));
        std::vector<State> world(s.size());
        for (int k = 0; k <= 4000; ++k) {
            s.at(s.start_time() + (s.end_time() - s.start_time()) * k / 4000, world);
            for (const State& x : world) {
                for (const Vec3& v : {x.position, x.velocity, x.acceleration, x.angular_velocity, x.angular_acceleration}) {
                    REQUIRE(std::isfinite(v.x + v.y + v.z));
                }
                REQUIRE(std::isfinite(x.orientation.w + x.orientation.x + x.orientation.y + x.orientation.z));
            }
        }
        ++checked;
    }
    CHECK(checked >= 3);
}

TEST_CASE("diff: body names read from its input files are escaped and cut in its report") {
    ScratchDir dir("diff-names");
    const std::string name = "x\x1b[31my\xe2\x80\xae" + std::string(200, 'z');
    write_file(dir / "a.csv", "body,t,px\n" + name + ",0,1\n" + name + ",1,2\n");
    write_file(dir / "b.csv", "body,t,px\n" + name + ",0,1\n" + name + ",1,3\n");
    const CommandResult r = run_cli_in(dir.path, "diff a.csv b.csv");
    CHECK(r.status == 1);
    CHECK(r.out.find('\x1b') == std::string::npos);
    CHECK(r.out.find("\xe2\x80\xae") == std::string::npos);
    CHECK(r.out.find("body 'x\\x1b[31my\\u202ez") != std::string::npos);
    CHECK(r.out.find(std::string(100, 'z')) == std::string::npos);  // cut to 80 characters
}

TEST_CASE("glTF key limits count keys over every node, before any key is made (scriptmotion(1) LIMITS)") {
    std::string yaml = "scriptmotion: 1\nbodies:\n";
    for (int i = 0; i < 10; ++i) yaml += "  b" + std::to_string(i) + ":\n    keys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [1, 0, 0]}]\n";
    const Scene scene = scene_from_yaml(yaml);
    // 210000 times x 10 nodes is 2.1e6 keys, past 2^21: refused (a sample time each was not).
    CHECK_THROWS_WITH_AS(gltf_scene_keys_at(scene, SampleTimes::evenly(0, 1, 210000), GltfInterpolation::linear, {}),
                         doctest::Contains("2100000 were asked for"), ArgumentError);
    CHECK_NOTHROW(gltf_scene_keys_at(scene, SampleTimes::evenly(0, 1, 1000), GltfInterpolation::linear, {}));
    // Planned to a tolerance, the nodes share max_keys: 10 nodes of 2 keys fit in 20, not in 19.
    CHECK(gltf_scene_keys_within(scene, 0, 1, 1e-3, GltfInterpolation::linear, 20, {}).nodes.size() == 10);
    CHECK_THROWS_WITH_AS(gltf_scene_keys_within(scene, 0, 1, 1e-3, GltfInterpolation::linear, 19, {}),
                         doctest::Contains("keys in all the scene's nodes"), ArgumentError);
}

TEST_CASE("info on a scene: every body swept together gives each body's summary, and the extremes bound dense samples") {
    const std::filesystem::path scenes = std::filesystem::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "scenes";
    for (const auto& entry : std::filesystem::directory_iterator(scenes)) {
        CAPTURE(entry.path().string());
        const Scene scene = scene_from_yaml(read_file(entry.path()));
        const std::vector<MotionSummary> all = summarize_bodies(scene);
        REQUIRE(all.size() == scene.size());
        std::vector<State> states(scene.size());
        for (std::size_t i = 0; i < scene.size(); ++i) {
            CAPTURE(scene.body(i).name);
            const MotionSummary one = summarize(scene, i);
            CHECK(all[i].max_speed.value == one.max_speed.value);
            CHECK(all[i].max_acceleration.time == one.max_acceleration.time);
            CHECK(all[i].max_angular_speed.value == one.max_angular_speed.value);
            // A second method: 20001 samples of Scene::at never pass the maxima nor go below the
            // minimum speed by more than rounding, and come within 1e-6 of them.
            double top_speed = 0, low_speed = INFINITY, top_acceleration = 0;
            for (int k = 0; k <= 20000; ++k) {
                scene.at(scene.start_time() + (scene.end_time() - scene.start_time()) * k / 20000, states);
                top_speed = std::max(top_speed, norm(states[i].velocity));
                low_speed = std::min(low_speed, norm(states[i].velocity));
                top_acceleration = std::max(top_acceleration, norm(states[i].acceleration));
            }
            CHECK(all[i].max_speed.value >= top_speed * (1 - 1e-12));
            CHECK(all[i].max_speed.value <= top_speed * (1 + 1e-6) + 1e-12);
            CHECK(all[i].min_speed.value <= low_speed * (1 + 1e-14));
            CHECK(all[i].max_acceleration.value >= top_acceleration * (1 - 1e-9));  // (a jump at a knot: one-sided limits)
        }
    }
}
