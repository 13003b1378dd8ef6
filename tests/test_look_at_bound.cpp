// The look_at check under turning parents (issue 26): the world acceleration bound it proves
// clearance with is certified under every parent rotation form (scriptmotion-spec(5) ROTATION,
// look_at), so a pass through the target hidden between samples behind decoy dips is refused
// under a `through` or follow_path parent too, a clear scene is accepted, and the bounds hold
// against a dense sampling of the exact states.

#include "test_support.hpp"

#include "output/gltf/key_planner.hpp"
#include "rotation/rotation_rate_bounds.hpp"
#include "scene/scene_states.hpp"
#include "scene/scene_motion_bounds.hpp"

#include <scriptmotion/scene/scene.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

// The turning hubs that carry the scenes below.
const std::string kThroughHub = "    path: {through: [[0, 0, 0], [1, 0.5, 0], [2, 0, 0.3]]}\n"
                                "    timing: {ease_in_out: {start: 0, duration: 4}}\n"
                                "    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 1.3, axis: [0, 1, 1], angle_deg: 50}, "
                                "{t: 4, axis: [0, 0, 1], angle_deg: 170}]}\n";
const std::string kFollowHub = "    path: {through: [[0, 0, 0], [1, 1, 0], [2, 0, 0.5], [3, 1, 0]]}\n"
                               "    timing: {constant_speed: {start: 0, duration: 4}}\n"
                               "    rotation: {follow_path: {}}\n";

// issue 26's hostile case (tests/test_scene_edges.cpp) carried by `hub`: a camera and a cart on
// the same motion in the hub's frame; a probe carried by the cart turns back 12 times 1e-3 short
// of the cart's origin (the decoys) before it passes through it fast at t ~ 3.7, between samples,
// where the probe's world position is the camera's to the last bit. `miss` moves the probe's
// line off the origin (a clear scene).
std::string hidden_approach(const std::string& hub, const std::string& camera_rotation, double miss = 0) {
    std::string timing = "[[0, 1.3]";
    for (int k = 1; k < 25; ++k) timing += ", [" + std::to_string(k * 0.15) + ", " + (k % 2 ? "1.47" : "1.3") + "]";
    timing += ", [3.65, 1.3], [3.7, 1.3], [3.705, 2.8], [3.75, 2.8], [4, 2.8]]";
    const std::string off = std::to_string(miss);
    return "scriptmotion: 1\nbodies:\n"
           "  camera:\n"
           "    parent: hub\n"
           "    path: {through: [[10, 0, 0], [12, 0, 1]]}\n"
           "    timing: {constant_speed: {start: 0, duration: 4}}\n" +
           camera_rotation +
           "  hub:\n" + hub +
           "  cart:\n"
           "    parent: hub\n"
           "    path: {through: [[10, 0, 0], [12, 0, 1]]}\n"
           "    timing: {constant_speed: {start: 0, duration: 4}}\n"
           "  probe:\n"
           "    parent: cart\n"
           "    path: {through: [[-1, -1, " + off + "], [1, 1, " + off + "]]}\n"
           "    timing: {bspline: {points: " + timing + "}}\n";
}

double reported_time(const std::string& message) {
    const auto at = message.find(" at t = ");
    REQUIRE(at != std::string::npos);
    return std::stod(message.substr(at + 8));
}

// The largest |a|, |omega|, |alpha| of every body's world state and the largest |d''| of one
// pair, over `samples` + 1 even times: an independent look at what the bounds bound.
struct Sampled {
    std::vector<double> acceleration, angular_velocity, angular_acceleration;
    double relative = 0;
};
Sampled sample_densely(const Scene& scene, std::size_t a, std::size_t b, int samples) {
    Sampled out{std::vector<double>(scene.size()), std::vector<double>(scene.size()), std::vector<double>(scene.size())};
    std::vector<State> world(scene.size());
    for (int k = 0; k <= samples; ++k) {
        const double t = scene.start_time() + (scene.end_time() - scene.start_time()) * k / samples;
        scene.at(t, world);
        for (std::size_t i = 0; i < scene.size(); ++i) {
            out.acceleration[i] = std::max(out.acceleration[i], norm(world[i].acceleration));
            out.angular_velocity[i] = std::max(out.angular_velocity[i], norm(world[i].angular_velocity));
            out.angular_acceleration[i] = std::max(out.angular_acceleration[i], norm(world[i].angular_acceleration));
        }
        out.relative = std::max(out.relative, norm(world[a].acceleration - world[b].acceleration));
    }
    return out;
}

// Every certified bound of `scene` at least the densely sampled largest value; and the sampled
// values not far below the bounds (a bound of 1e300 would prove nothing).
void check_bounds_hold(const Scene& scene, std::size_t a, std::size_t b) {
    const std::vector<WorldBounds> bounds = world_bounds(scene);
    const Sampled s = sample_densely(scene, a, b, 40000);
    for (std::size_t i = 0; i < scene.size(); ++i) {
        CAPTURE(scene.body(i).name);
        REQUIRE(bounds[i].acceleration);
        CHECK(s.acceleration[i] <= *bounds[i].acceleration);
        CHECK(*bounds[i].acceleration < 1e4 * std::max(s.acceleration[i], 1e-3));
        if (scene.body(i).aim) continue;  // an aimed body's rotation has no bound
        REQUIRE(bounds[i].angular_velocity);
        CHECK(s.angular_velocity[i] <= *bounds[i].angular_velocity);
        CHECK(s.angular_acceleration[i] <= *bounds[i].angular_acceleration);
    }
    CHECK(s.relative <= *bounds[a].acceleration + *bounds[b].acceleration);
}

std::size_t index_of(const Scene& scene, const std::string& name) { return *scene.find(name); }

}  // namespace

TEST_CASE("look_at bound: the hidden pass under a turning parent (through, follow_path) is refused with its time") {
    for (const std::string& hub : {kThroughHub, kFollowHub}) {
        CAPTURE(hub);
        const std::string message = scene_build_error(hidden_approach(hub, "    rotation: {look_at: {body: probe}}\n"));
        CAPTURE(message);
        CHECK(message.rfind("scene.yaml:7:25: error: bodies.camera.rotation.look_at: the target comes within ", 0) == 0);
        // Independently, without the aim: at the reported time the probe is within the
        // threshold (1e-9 of the scene's size, at most about 16) of the camera; the decoys
        // stay farther than 5e-4.
        const Scene plain = scene_from_yaml(hidden_approach(hub, ""));
        const std::size_t camera = index_of(plain, "camera"), probe = index_of(plain, "probe");
        const double t = reported_time(message);
        CHECK(t > 3.6);
        CHECK(t < 3.75);
        std::vector<State> world(plain.size());
        plain.at(t, world);
        CHECK(norm(world[camera].position - world[probe].position) <= 1.7e-8);
        double decoys = INFINITY;
        for (int k = 0; k <= 3500; ++k) {
            plain.at(k * 1e-3, world);
            decoys = std::min(decoys, norm(world[camera].position - world[probe].position));
        }
        CHECK(decoys > 5e-4);
        // The check used a certified bound, not the estimate: every body has one.
        for (const WorldBounds& b : world_bounds(plain)) CHECK(b.acceleration.has_value());
    }
}

TEST_CASE("look_at bound: a clear scene under turning parents is accepted") {
    for (const std::string& hub : {kThroughHub, kFollowHub}) {
        CAPTURE(hub);
        // The probe's line 1e-3 off the cart's origin: it comes no nearer than 1e-3.
        CHECK(scene_build_error(hidden_approach(hub, "    rotation: {look_at: {body: probe}}\n", 1e-3)) == "");
        // An aim at a point from a body two turning parents deep.
        CHECK(scene_build_error("scriptmotion: 1\nbodies:\n  hub:\n" + hub +
                                "  arm:\n    parent: hub\n" + kThroughHub +
                                "  eye:\n    parent: arm\n    keys: [{t: 0, p: [0.5, 0, 0]}, {t: 4, p: [0.7, 0.2, 0.1]}]\n"
                                "    rotation: {look_at: {point: [0, 0, 9]}}\n") == "");
    }
}

TEST_CASE("look_at bound: the certified bounds bound the densely sampled |a|, |omega|, |alpha| and |d''|") {
    for (const std::string& hub : {kThroughHub, kFollowHub}) {
        CAPTURE(hub);
        const Scene clear = scene_from_yaml(hidden_approach(hub, "", 1e-3));
        check_bounds_hold(clear, index_of(clear, "camera"), index_of(clear, "probe"));
        // Three turning bodies deep, with `through` paths and timings.
        const Scene deep = scene_from_yaml("scriptmotion: 1\nbodies:\n  hub:\n" + hub + "  arm:\n    parent: hub\n" + kThroughHub +
                                           "  hand:\n    parent: arm\n" + kFollowHub +
                                           "  eye:\n    parent: hand\n    keys: [{t: 0, p: [0.5, 0, 0]}, {t: 4, p: [0.7, 0.2, 0.1]}]\n"
                                           "    rotation: {look_at: {body: hub}}\n");
        check_bounds_hold(deep, index_of(deep, "eye"), index_of(deep, "hub"));
    }
}

TEST_CASE("look_at bound: kks_rate_bounds bound the curve's |omega| and |alpha| on uneven knots") {
    // Steps of up to 1.5 rad on knots from 0.01 to 2 apart, one of them double.
    const std::vector<double> knots{0, 0, 0, 0, 0.01, 0.5, 0.5, 2.5, 2.6, 2.6, 2.6, 2.6};
    const std::vector<Vec3> steps{{0.3, 0, 0}, {0, 1.5, 0.2}, {-0.4, 0.1, 0.9}, {0, 0, -1.2}, {0.5, 0.5, 0.5},
                                  {0.01, 0, 0}, {0, -0.7, 0}};
    const QuaternionSpline spline(knots, Quat{}, steps);
    const AngularRateBounds bounds = kks_rate_bounds(spline);
    double omega = 0, alpha = 0;
    for (int k = 0; k <= 200000; ++k) {
        const RotationState s = spline.at(2.6 * k / 200000);
        omega = std::max(omega, norm(s.angular_velocity));
        alpha = std::max(alpha, norm(s.angular_acceleration));
    }
    CHECK(omega <= bounds.velocity);
    CHECK(alpha <= bounds.acceleration);
    CHECK(bounds.velocity < 20 * omega);  // a bound, and not a useless one
    CHECK(bounds.acceleration < 1e3 * alpha);
}

TEST_CASE("build_scene: bodies share the first equal motion (0 and -0 alike, an aimed one unaimed), others their own") {
    const Scene s = scene_from_yaml("scriptmotion: 1\nbodies:\n"
                                    "  a:\n    keys: [{t: 0, p: [0, 1, 0]}, {t: 1, p: [1, 0, 0]}]\n"
                                    "  b:\n    keys: [{t: 0, p: [3, 1, 3]}, {t: 1, p: [1, 4, 2]}]\n"
                                    "  c:\n    keys: [{t: 0, p: [-0.0, 1, 0]}, {t: 1, p: [1, 0, 0]}]\n"
                                    "  d:\n    keys: [{t: 0, p: [0, 1, 0]}, {t: 1, p: [1, 0, 0]}]\n"
                                    "    rotation: {look_at: {body: b}}\n"
                                    "  e:\n    keys: [{t: 0, p: [3, 1, 3]}, {t: 1, p: [1, 4, 2]}]\n");
    CHECK(s.body(0).motion_of == 0);
    CHECK(s.body(1).motion_of == 1);
    CHECK(s.body(2).motion_of == 0);
    CHECK(s.body(3).motion_of == 0);
    CHECK(s.body(4).motion_of == 1);
}

namespace {

// A hub aimed at a point far below it, turning as it moves.
const std::string kAimedHub = "    path: {through: [[0, 0, 0], [1, 1, 0], [2, 0, 0.5]]}\n"
                              "    timing: {ease_in_out: {start: 0, duration: 4}}\n"
                              "    rotation: {look_at: {point: [1, 3, -20], up: [0, 1, 0]}}\n";

}  // namespace

TEST_CASE("look_at bound: under an aimed parent the hidden pass is refused and a clear scene accepted") {
    const std::string message = scene_build_error(hidden_approach(kAimedHub, "    rotation: {look_at: {body: probe}}\n"));
    CAPTURE(message);
    CHECK(message.rfind("scene.yaml:7:25: error: bodies.camera.rotation.look_at: the target comes within ", 0) == 0);
    const double t = reported_time(message);
    CHECK(t > 3.6);
    CHECK(t < 3.75);
    CHECK(scene_build_error(hidden_approach(kAimedHub, "    rotation: {look_at: {body: probe}}\n", 1e-3)) == "");
}

TEST_CASE("look_at bound: aimed_rate_bounds bound an aimed body's densely sampled |omega| and |alpha|") {
    // The hub aims at a body carried by a turning arm; its clearance is taken from a dense
    // sampling (a little below it), and D1, D2 from the certified bounds of the two bodies.
    const std::string yaml = "scriptmotion: 1\nbodies:\n  arm:\n" + kThroughHub +
                             "  bird:\n    parent: arm\n    keys: [{t: 0, p: [3, 0, 2]}, {t: 2, p: [2, 2, 3]}, {t: 4, p: [0, 3, 2]}]\n"
                             "  hub:\n    path: {through: [[0, 0, 0], [1, 1, 0], [2, 0, 0.5]]}\n"
                             "    timing: {ease_in_out: {start: 0, duration: 4}}\n"
                             "    rotation: {look_at: {body: bird, up: [0, 0, 1]}}\n";
    const Scene scene = scene_from_yaml(yaml);
    const std::size_t hub = index_of(scene, "hub"), bird = index_of(scene, "bird");
    const std::vector<WorldBounds> bounds = world_bounds(scene);
    LookAtClearance clearance{INFINITY, INFINITY};
    double omega = 0, alpha = 0;
    std::vector<State> world(scene.size());
    for (int k = 0; k <= 40000; ++k) {
        scene.at(4.0 * k / 40000, world);
        const Vec3 d = world[bird].position - world[hub].position;
        clearance.distance = std::min(clearance.distance, norm(d));
        clearance.sine = std::min(clearance.sine, norm(cross(d / norm(d), Vec3{0, 0, 1})));
        omega = std::max(omega, norm(world[hub].angular_velocity));
        alpha = std::max(alpha, norm(world[hub].angular_acceleration));
    }
    clearance.distance *= 0.99, clearance.sine *= 0.99;
    WorldBounds aimed = bounds[hub];
    REQUIRE(aimed.speed);
    REQUIRE(bounds[bird].speed);
    aimed_rate_bounds(aimed, clearance, *aimed.speed + *bounds[bird].speed, *aimed.acceleration + *bounds[bird].acceleration);
    REQUIRE(aimed.angular_velocity);
    CHECK(omega <= *aimed.angular_velocity);
    CHECK(alpha <= *aimed.angular_acceleration);
    // The speed bounds hold too.
    for (int k = 0; k <= 4000; ++k) {
        scene.at(4.0 * k / 4000, world);
        for (std::size_t i = 0; i < scene.size(); ++i) CHECK(norm(world[i].velocity) <= *bounds[i].speed);
    }
}

TEST_CASE("look_at check: a spike between samples fools the estimate, never a certified bound") {
    // d(t) = p - p g(t), g a bump of width 1e-5 between the samples (about 2.4e-4 apart), so that
    // d = 0 at its top and d', d'' are 0 to rounding at every sample: the estimate (4 times the
    // sampled |d''|) proves the range clear, the bound on |d''| (|p| max |g''| = 2 |p| / w^2) finds the pass.
    const Vec3 p{1e-3, 2e-4, 0};
    const double c = 0.500370001, w = 1e-5;
    const auto geometry = [&](double t) {
        const double x = (t - c) / w, g = std::exp(-x * x), g1 = -2 * x / w * g, g2 = (4 * x * x - 2) / (w * w) * g;
        return AimGeometry{{0, 0, 0}, p - p * g, p * -g1, p * -g2};
    };
    const SourceMap source;
    const LookAtFrame frame({1, 0, 0}, {0, 0, 1});
    std::vector<Diagnostic> warnings;
    CHECK_NOTHROW(check_look_at(frame, geometry, 0, 1, {}, 4096, std::nullopt, source, "rotation.look_at", warnings));
    std::string message;
    try {
        check_look_at(frame, geometry, 0, 1, {}, 4096, 2 * norm(p) / (w * w), source, "rotation.look_at", warnings);
    } catch (const SpecError& e) {
        message = e.what();
    }
    CAPTURE(message);
    CHECK(message.find("the target comes within ") != std::string::npos);
    const double t = reported_time(message);
    CHECK(std::abs(t - c) < 3 * w);
    CHECK(norm(geometry(t).target) <= 1e-9 * norm(p) * 1.01);
}

TEST_CASE("glTF planner: a plan's stability range gives the same keys, and a tolerance below it does not") {
    const Motion motion = motion_from_yaml("scriptmotion: 1\npath: {through: [[0, 0, 0], [1, 2, 0], [3, 1, 1], [4, 3, 0]]}\n"
                                           "timing: {ease_in_out: {start: 0, duration: 4}}\n"
                                           "rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 4, axis: [1, 0, 1], angle_deg: 200}]}\n");
    const gltf::MotionSource source(motion);
    gltf::PlanStability stability;
    const GltfKeys first = gltf::keys_within(source, 0, 4, 1e-3, GltfInterpolation::cubic, 100000, nullptr, &stability);
    REQUIRE(stability.lowest_tolerance > 0);
    REQUIRE(stability.lowest_tolerance < 1e-3);
    CHECK(stability.peak_keys >= first.keys.size());
    const auto same = [&](const GltfKeys& other) {
        if (other.keys.size() != first.keys.size()) return false;
        for (std::size_t k = 0; k < first.keys.size(); ++k) {
            if (other.keys[k].time != first.keys[k].time || other.keys[k].translation != first.keys[k].translation ||
                other.keys[k].rotation != first.keys[k].rotation)
                return false;
        }
        return other.report.position_error == first.report.position_error &&
               other.report.rotation_error == first.report.rotation_error;
    };
    for (const double tolerance : {stability.lowest_tolerance, (stability.lowest_tolerance + 1e-3) / 2}) {
        CAPTURE(tolerance);
        CHECK(same(gltf::keys_within(source, 0, 4, tolerance, GltfInterpolation::cubic, 100000)));
    }
    // Just below the range a split spared before is made.
    const GltfKeys finer = gltf::keys_within(source, 0, 4, std::nextafter(stability.lowest_tolerance, 0.0),
                                             GltfInterpolation::cubic, 100000);
    CHECK(finer.keys.size() > first.keys.size());
}

TEST_CASE("SceneStates: slot_hash spreads a body's round times (0.25 apart) over the table") {
    // The old product hash gave every time like these one slot per body, so nothing was kept.
    for (const std::size_t body : {std::size_t{0}, std::size_t{7}, std::size_t{63}}) {
        std::vector<bool> used(1 << 15, false);
        std::size_t distinct = 0;
        for (int k = 0; k < 1024; ++k) {
            const std::size_t slot = slot_hash(body, k * 0.25) & ((1 << 15) - 1);
            distinct += !used[slot];
            used[slot] = true;
        }
        CHECK(distinct > 990);  // about 1024 (1 - 1024 / 2^16) for a uniform hash
    }
}
