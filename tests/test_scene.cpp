// Scenes: the composed state of carried bodies and the look_at rates against central finite
// differences of Scene::at's positions and quaternions (errors falling as h^2), the turntable's
// closed forms (centripetal and Coriolis), the aim error of look_at, and the scene's rules with
// their FILE:LINE:COL messages (scriptmotion-spec(5) SCENES; tests/math/scene_math.md).

#include "test_support.hpp"

#include <scriptmotion/rotation/quaternion.hpp>
#include <scriptmotion/scene/composition.hpp>
#include <scriptmotion/scene/scene.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

std::vector<State> states_at(const Scene& scene, double t) {
    std::vector<State> out(scene.size());
    scene.at(t, out);
    return out;
}

// A general rig: a base, an arm carried by it, a hand carried by the arm (all turning), a
// camera in the world looking at the hand, and an eye carried by the arm looking at a point.
const char* const rig = R"(scriptmotion: 1
name: rig
bodies:
  base:
    path: {bspline: {points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]}}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation:
      through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 2, axis: [1, 1, 1], angle_deg: 70},
                {t: 4, axis: [0, 1, 0], angle_deg: 120}]
      start_angular_velocity: [0.2, 0, 0.5]
  arm:
    parent: base
    path: {through: [[0.5, 0, 0.1], [0.2, 0.3, 0.1], [-0.2, 0.1, 0.4]]}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation:
      through: [{t: 0, axis: [1, 0, 0], angle_deg: 10}, {t: 4, axis: [0, 1, 0], angle_deg: 80}]
      end_angular_velocity: [0, 0.3, 0]
  hand:
    parent: arm
    keys: [{t: 0, p: [0.1, 0.2, 0]}, {t: 1.5, p: [0.3, 0.1, 0.2]}, {t: 4, p: [0, 0.4, 0.1]}]
    rotation: {through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 4, axis: [1, 0, 1], angle_deg: 90}]}
  camera:
    keys: [{t: 0, p: [5, 5, 2]}, {t: 2, p: [0, 6, 3]}, {t: 4, p: [-5, 5, 2]}]
    rotation:
      look_at: {body: hand, forward: [0, 0, -1], up: [0, 0, 1]}
  eye:
    parent: arm
    keys: [{t: 0, p: [0, 0, 0.3]}, {t: 2, p: [0.1, 0.15, 0.35]}, {t: 4, p: [0.2, 0.1, 0.3]}]
    rotation:
      look_at: {point: [2, -3, 0], forward: [1, 0, 0], up: [0, 0, 1]}
)";

// omega = 2 vec(q' q*) and alpha = 2 vec(q'' q*) (q'' q* has the part q' q'* = |q'|^2 real).
Vec3 vec(const Quat& q) { return {q.x, q.y, q.z}; }

struct Rates {
    Vec3 v, a, w, alpha;
};

// Body i's world state at t, or its own (in its parent's frame).
State state_of(const Scene& scene, std::size_t i, double t, bool own) {
    std::vector<State> world(scene.size()), local(scene.size());
    std::vector<SampleHint> hints(scene.size());
    scene.at(t, world, local, hints);
    return own ? local[i] : world[i];
}

// Central differences of body i's position and (sign-aligned) quaternion at step h.
Rates differences(const Scene& scene, std::size_t i, double t, double h, bool own) {
    const State m = state_of(scene, i, t - h, own), c = state_of(scene, i, t, own), p = state_of(scene, i, t + h, own);
    const Quat qc = c.orientation;
    const Quat qm = dot(m.orientation, qc) < 0 ? -m.orientation : m.orientation;
    const Quat qp = dot(p.orientation, qc) < 0 ? -p.orientation : p.orientation;
    const Quat q1 = (qp + -qm) * (1 / (2 * h));
    const Quat q2 = (qp + qc * -2 + qm) * (1 / (h * h));
    return {(p.position - m.position) / (2 * h), (p.position - c.position * 2 + m.position) / (h * h),
            vec(q1 * conjugate(qc)) * 2, vec(q2 * conjugate(qc)) * 2};
}

// Sample times at least `margin` away from body i's breakpoints and the range's ends.
std::vector<double> smooth_times(const Scene& scene, std::size_t i, double margin, int count) {
    const double t0 = scene.start_time(), t1 = scene.end_time();
    const auto breaks = scene.breakpoints(i, t0, t1);
    std::vector<double> out;
    for (int k = 0; k < 4 * count && static_cast<int>(out.size()) < count; ++k) {
        const double t = t0 + (t1 - t0) * (k + 0.37) / (4 * count);
        const bool clear = t - t0 > margin && t1 - t > margin &&
                           std::all_of(breaks.begin(), breaks.end(), [&](double b) { return std::abs(t - b) > margin; });
        if (clear) out.push_back(t);
    }
    return out;
}

// The FD errors of body i's v, a, omega, alpha at h and h/2 (summed over the times): they must
// fall as h^2, so the ratio of the sums is 4 (checked within 10%).
void check_falls_as_h2(const Scene& scene, const std::string& name, bool own = false) {
    const std::size_t i = *scene.find(name);
    const double h = 4e-3;
    double e1[4] = {}, e2[4] = {}, size[4] = {};
    for (const double t : smooth_times(scene, i, 3 * h, 12)) {
        const State s = state_of(scene, i, t, own);
        const Rates r1 = differences(scene, i, t, h, own), r2 = differences(scene, i, t, h / 2, own);
        const Vec3 exact[4] = {s.velocity, s.acceleration, s.angular_velocity, s.angular_acceleration};
        const Vec3 fd1[4] = {r1.v, r1.a, r1.w, r1.alpha}, fd2[4] = {r2.v, r2.a, r2.w, r2.alpha};
        for (int k = 0; k < 4; ++k) {
            e1[k] += norm(fd1[k] - exact[k]);
            e2[k] += norm(fd2[k] - exact[k]);
            size[k] += norm(exact[k]);
        }
    }
    const std::string what[4] = {"v", "a", "omega", "alpha"};
    for (int k = 0; k < 4; ++k) {
        const double ratio = e1[k] / e2[k];
        MESSAGE(name << std::string(own ? " (own)" : "") << " " << what[k] << ": FD error (relative) h = " << h << ": " << e1[k] / size[k] << ", h/2: "
                     << e2[k] / size[k] << ", ratio " << ratio);
        CHECK(ratio > 3.6);
        CHECK(ratio < 4.4);
        CHECK(e2[k] / size[k] < 1e-4);
    }
}

// The number after "at t = " in a message.
double time_in_message(const std::string& message) {
    const auto at = message.find("at t = ");
    REQUIRE(at != std::string::npos);
    return std::stod(message.substr(at + 7));
}

double angle_between(const Vec3& a, const Vec3& b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

}  // namespace

TEST_CASE("scene: composed v, a, omega, alpha agree with finite differences, falling as h^2") {
    const Scene scene = scene_from_yaml(rig);
    REQUIRE(scene.size() == 5);
    for (const char* name : {"base", "arm", "hand", "camera", "eye"}) check_falls_as_h2(scene, name);
}

TEST_CASE("scene: the states in the parent's frame are rates of the own positions and quaternions (h^2)") {
    // For the eye (look_at, carried by the arm) they come from relative(): omega_c = R^T (omega - omega_p)
    // must be 2 q_c' q_c* in the arm's frame, and alpha_c its derivative.
    const Scene scene = scene_from_yaml(rig);
    for (const char* name : {"arm", "hand", "eye"}) check_falls_as_h2(scene, name, true);
}

TEST_CASE("scene: positions and quaternions compose as r_p + R rho and q_p q_c; relative inverts compose") {
    const Scene scene = scene_from_yaml(rig);
    std::vector<State> world(scene.size()), own(scene.size());
    std::vector<SampleHint> hints(scene.size());
    const std::size_t base = *scene.find("base"), arm = *scene.find("arm"), hand = *scene.find("hand");
    double worst_position = 0, worst_angle = 0, worst_inverse = 0;
    for (int k = 0; k <= 40; ++k) {
        const double t = 4.0 * k / 40;
        scene.at(t, world, own, hints);
        const State alone = scene.body(hand).motion.at(t);  // its own motion, in the arm's frame
        CHECK(own[hand].position == alone.position);
        const Vec3 expected = world[base].position + rotate(world[base].orientation, own[arm].position +
                                                                 rotate(own[arm].orientation, alone.position));
        worst_position = std::max(worst_position, norm(world[hand].position - expected));
        worst_angle = std::max(worst_angle, rotation_angle(world[hand].orientation,
                                                  world[base].orientation * own[arm].orientation * own[hand].orientation));
        for (const std::size_t i : {arm, hand}) {
            const std::size_t parent = *scene.body(i).parent;
            const State back = relative(world[parent], world[i]);
            for (const auto& [x, y] : {std::pair{back.position, own[i].position}, {back.velocity, own[i].velocity},
                                       {back.acceleration, own[i].acceleration}, {back.angular_velocity, own[i].angular_velocity},
                                       {back.angular_acceleration, own[i].angular_acceleration}}) {
                worst_inverse = std::max(worst_inverse, norm(x - y) / std::max(1.0, norm(y)));
            }
        }
    }
    MESSAGE("hand: |r - (r_p + R(rho_arm + R_arm rho))| <= " << worst_position << ", angle(q, q_p q_arm q_c) <= "
                                                          << worst_angle << ", relative(compose) - own <= " << worst_inverse);
    CHECK(worst_position < 1e-14);
    CHECK(worst_angle < 1e-14);
    CHECK(worst_inverse < 1e-13);
}

TEST_CASE("scene: look_at aims forward at the target within 1e-14 rad at every sample") {
    const Scene scene = scene_from_yaml(rig);
    const std::size_t camera = *scene.find("camera"), eye = *scene.find("eye"), hand = *scene.find("hand");
    const Vec3 camera_forward{0, 0, -1}, eye_forward{1, 0, 0}, point{2, -3, 0};
    double worst = 0, worst_up = 0;
    std::vector<State> world(scene.size());
    for (int k = 0; k <= 4000; ++k) {
        scene.at(4.0 * k / 4000, world);
        worst = std::max(worst, angle_between(rotate(world[camera].orientation, camera_forward),
                                              world[hand].position - world[camera].position));
        worst = std::max(worst, angle_between(rotate(world[eye].orientation, eye_forward), point - world[eye].position));
        // The camera's +y (its default body_up: forward is along up) stays in the plane of up and the aim.
        const Vec3 y = rotate(world[camera].orientation, {0, 1, 0});
        worst_up = std::max(worst_up, std::abs(dot(y, cross({0, 0, 1}, world[hand].position - world[camera].position))));
        CHECK(y.z > 0);
    }
    MESSAGE("look_at aim error over 4001 samples: " << worst << " rad; camera +y out of the (up, aim) plane: " << worst_up);
    CHECK(worst <= 1e-14);
    CHECK(worst_up < 1e-13);
}

TEST_CASE("scene: a single-body spec may look at a point; its rates agree with finite differences") {
    const Spec spec = parse_spec(R"(scriptmotion: 1
path: {bspline: {points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]}}
timing: {ease_in_out: {start: 0, duration: 4}}
rotation: {look_at: {point: [1, 1, 3], forward: [0, 1, 0], up: [0, 0, 1]}}
)", "one.yaml");
    const Motion motion = build_motion(spec);
    double worst = 0;
    for (int k = 0; k <= 1000; ++k) {
        const State s = motion.at(4.0 * k / 1000);
        worst = std::max(worst, angle_between(rotate(s.orientation, {0, 1, 0}), Vec3{1, 1, 3} - s.position));
    }
    CHECK(worst <= 1e-14);
    // The same body in a scene of one (the scene aims it itself) gives the same bits.
    const Scene scene = build_scene(parse_scene(R"(scriptmotion: 1
bodies:
  one:
    path: {bspline: {points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2]]}}
    timing: {ease_in_out: {start: 0, duration: 4}}
    rotation: {look_at: {point: [1, 1, 3], forward: [0, 1, 0], up: [0, 0, 1]}}
)", "one.yaml"));
    for (const double t : {0.0, 0.7, 1.9, 3.3, 4.0}) {
        const State a = motion.at(t), b = states_at(scene, t)[0];
        CHECK(a.position == b.position);
        CHECK(a.orientation == b.orientation);
        CHECK(a.angular_velocity == b.angular_velocity);
        CHECK(a.angular_acceleration == b.angular_acceleration);
    }
    check_falls_as_h2(scene, "one");
}

// A turntable on a linear stage (constant velocity, so a_p = 0) turning at W = pi/2 rad/s about
// z (rotation.through with a key every 90 degrees and end rates W: the interpolant is the constant
// rate up to the key solver's tolerance), a pin at radius 0.3 rising along the axis at constant
// speed (v_c parallel to omega: no Coriolis term) and a slider moving radially at c = 0.1 m/s.
const char* const turntable = R"(scriptmotion: 1
name: turntable
bodies:
  table:
    keys: [{t: 0, p: [0, 0, 0]}, {t: 4, p: [0.2, 0.1, 0]}]
    rotation:
      through: [{t: 0, axis: [0, 0, 1], angle_deg: 0}, {t: 1, axis: [0, 0, 1], angle_deg: 90},
                {t: 2, axis: [0, 0, 1], angle_deg: 180}, {t: 3, axis: [0, 0, 1], angle_deg: 270},
                {t: 4, axis: [0, 0, 1], angle_deg: 360}]
      start_angular_velocity: [0, 0, 1.5707963267948966]
      end_angular_velocity: [0, 0, 1.5707963267948966]
  pin:
    parent: table
    keys: [{t: 0, p: [0, 0.3, 0]}, {t: 4, p: [0, 0.3, 0.2]}]
  slider:
    parent: table
    keys: [{t: 0, p: [0.1, 0, 0.05]}, {t: 4, p: [0.5, 0, 0.05]}]
)";

TEST_CASE("scene: turntable closed forms: centripetal a = -w^2 r, Coriolis 2 w x v") {
    const Scene scene = scene_from_yaml(turntable);
    const std::size_t table = *scene.find("table"), pin = *scene.find("pin"), slider = *scene.find("slider");
    const double W = std::numbers::pi / 2, c = 0.1;
    const Vec3 axis{0, 0, 1};
    double rate = 0, spin_up = 0, stage = 0, centripetal = 0, coriolis = 0, coriolis_size = 0;
    for (int k = 0; k <= 400; ++k) {
        const double t = 4.0 * k / 400;
        const std::vector<State> s = states_at(scene, t);
        rate = std::max(rate, norm(s[table].angular_velocity - axis * W));
        spin_up = std::max(spin_up, norm(s[table].angular_acceleration));
        stage = std::max(stage, norm(s[table].acceleration));
        // The pin: radius 0.3 about the table's axis through the table's position.
        const Vec3 d = s[pin].position - s[table].position;
        const Vec3 radial = d - axis * dot(axis, d);
        CHECK(std::abs(norm(radial) - 0.3) < 1e-14);
        centripetal = std::max(centripetal, norm(s[pin].acceleration - radial * (-W * W)));
        // The slider: its velocity in the table's frame is c along the table's x.
        const Vec3 carried = rotate(s[table].orientation, {c, 0, 0});
        const Vec3 ds = s[slider].position - s[table].position;
        const Vec3 expected = (ds - axis * dot(axis, ds)) * (-W * W) + cross(axis * W, carried) * 2;
        coriolis = std::max(coriolis, norm(s[slider].acceleration - expected));
        coriolis_size = std::max(coriolis_size, norm(cross(axis * W, carried) * 2));
        CHECK(norm(s[slider].velocity - (s[table].velocity + cross(axis * W, ds) + carried)) < 1e-12);
    }
    MESSAGE("turntable: |omega - W z| <= " << rate << " rad/s, |alpha| <= " << spin_up << " rad/s^2, |a_stage| <= " << stage
                                           << "; pin |a + W^2 r| <= " << centripetal << " (|a| = " << W * W * 0.3
                                           << "); slider |a - (-W^2 r + 2 W z x v)| <= " << coriolis
                                           << " (|2 w x v| = " << coriolis_size << ")");
    CHECK(rate < 1e-13);
    CHECK(centripetal < 1e-13);
    CHECK(coriolis < 1e-13);
}

// ---------------------------------------------------------------------------------------------
// The rules.

TEST_CASE("scene rules: unknown, self and cyclic references are refused with FILE:LINE:COL") {
    const std::string head = "scriptmotion: 1\nbodies:\n";
    const std::string motion = "    keys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [1, 0, 0]}]\n";
    CHECK(scene_build_error(head + "  table:\n" + motion + "  slider:\n    parent: tabel\n" + motion) ==
          "scene.yaml:6:13: error: bodies.slider.parent: unknown body 'tabel', did you mean 'table'? (the bodies are: 'table', 'slider')");
    CHECK(scene_build_error(head + "  table:\n    parent: table\n" + motion) ==
          "scene.yaml:4:13: error: bodies.table.parent: a body cannot be its own parent");
    CHECK(scene_build_error(head + "  cam:\n" + motion + "    rotation: {look_at: {body: cam}}\n") ==
          "scene.yaml:5:32: error: bodies.cam.rotation.look_at.body: a body cannot look at itself");
    CHECK(scene_build_error(head + "  cam:\n" + motion + "    rotation: {look_at: {body: subjekt}}\n  subject:\n" + motion) ==
          "scene.yaml:5:32: error: bodies.cam.rotation.look_at.body: unknown body 'subjekt', did you mean 'subject'? (the "
          "bodies are: 'cam', 'subject')");
    // Mutual look_at.
    CHECK(scene_build_error(head + "  a:\n" + motion + "    rotation: {look_at: {body: b}}\n  b:\n" +
                      "    keys: [{t: 0, p: [0, 1, 0]}, {t: 1, p: [1, 1, 0]}]\n    rotation: {look_at: {body: a}}\n") ==
          "scene.yaml:5:32: error: bodies.a.rotation.look_at.body: 'a' looks at 'b', whose rotation looks back at it: aim one "
          "of them at a point or give it another rotation");
    // A carried by B, B looks at C, C carried by A.
    CHECK(scene_build_error(head + "  A:\n    parent: B\n" + motion + "  B:\n" + motion + "    rotation: {look_at: {body: C}}\n" +
                      "  C:\n    parent: A\n" + motion) ==
          "scene.yaml:4:13: error: bodies.A.parent: 'A' is carried by 'B', which looks at 'C', which is carried by 'A': a body is "
          "evaluated after its parent and the body it looks at, so a chain of them may not come back to a body");
    // Two bodies carrying each other.
    CHECK(scene_build_error(head + "  A:\n    parent: B\n" + motion + "  B:\n    parent: A\n" + motion) ==
          "scene.yaml:4:13: error: bodies.A.parent: 'A' is carried by 'B', which is carried by 'A': a body is evaluated after "
          "its parent and the body it looks at, so a chain of them may not come back to a body");
    // A body to look at in a single-body spec.
    CHECK(scene_build_error("scriptmotion: 1\n" + std::string("keys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [1, 0, 0]}]\n") +
                      "rotation: {look_at: {body: other}}\n") ==
          "scene.yaml:3:28: error: rotation.look_at.body: a body to look at needs a scene: this spec has no 'bodies' (give a "
          "'point', or write the bodies under 'bodies')");
}

TEST_CASE("scene rules: names, empty bodies, time ranges") {
    const std::string head = "scriptmotion: 1\nbodies:\n";
    const std::string motion = "    keys: [{t: 0, p: [0, 0, 0]}, {t: 1, p: [1, 0, 0]}]\n";
    CHECK(scene_build_error(head + "  \"a b\":\n" + motion) ==
          "scene.yaml:3:3: error: bodies: the body name 'a b' is not a valid name: use 1 to 64 letters, digits, '_', '-' or "
          "'.' (it is a column value in eval's outputs)");
    CHECK(scene_build_error("scriptmotion: 1\nbodies: {}\n") == "scene.yaml:2:9: error: bodies: expected at least one body");
    CHECK(scene_build_error(head + "  a:\n" + motion + "  b:\n    keys: [{t: 2, p: [0, 0, 0]}, {t: 3, p: [1, 0, 0]}]\n") ==
          "scene.yaml:6:5: error: bodies.b: its time range [2, 3] does not overlap the time range [0, 1] of body 'a': a scene is evaluated "
          "where every body is defined (the intersection of their time ranges), so the ranges must overlap by more than an "
          "instant");
    // Ranges that touch at an instant are refused too; overlapping ones give the intersection.
    CHECK(scene_build_error(head + "  a:\n" + motion + "  b:\n    keys: [{t: 1, p: [0, 0, 0]}, {t: 3, p: [1, 0, 0]}]\n").find(
              "bodies.b: its time range [1, 3] does not overlap") != std::string::npos);
    const Scene s = scene_from_yaml(head + "  a:\n" + motion + "  b:\n    keys: [{t: 0.5, p: [0, 0, 0]}, {t: 3, p: [1, 0, 0]}]\n");
    CHECK(s.start_time() == 0.5);
    CHECK(s.end_time() == 1);
}

TEST_CASE("scene rules: look_at degenerate over the range is refused with the time; 5 degrees warns") {
    const std::string head = "scriptmotion: 1\nbodies:\n";
    // The camera runs along x through the origin at t = 1, where the target is.
    const std::string through = "    keys: [{t: 0, p: [-1, 0, 0]}, {t: 2, p: [1, 0, 0]}]\n";
    const std::string hit = scene_build_error(head + "  cam:\n" + through + "    rotation: {look_at: {point: [0, 0, 0]}}\n");
    CHECK(hit.rfind("scene.yaml:5:25: error: bodies.cam.rotation.look_at: the target comes within 1e-09 of the body "
                    "(1e-9 of the largest distance from the origin in the range) at t = ", 0) == 0);
    CHECK(hit.find(": there is no direction to aim at; keep the target away from the body") != std::string::npos);
    CHECK(std::abs(time_in_message(hit) - 1) < 1e-8);
    // The same with a body target: the subject stands where the camera passes at t = 1.5.
    const std::string hit_body = scene_build_error(head + "  cam:\n" + through + "    rotation: {look_at: {body: subject}}\n" +
                                             "  subject:\n    keys: [{t: 0, p: [1, 0, 0]}, {t: 2, p: [0, 0, 0]}]\n");
    CHECK(hit_body.rfind("scene.yaml:5:25: error: bodies.cam.rotation.look_at: the target comes within", 0) == 0);
    CHECK(std::abs(time_in_message(hit_body) - 4.0 / 3) < 1e-8);
    // Straight below the target at t = 1: the aim is parallel to up.
    const std::string up = scene_build_error(head + "  cam:\n" + through + "    rotation: {look_at: {point: [0, 0, 1]}}\n");
    CHECK(up.rfind("scene.yaml:5:25: error: bodies.cam.rotation.look_at: the direction to the target comes within 1e-6 "
                   "rad of the up direction [0, 0, 1] (or its opposite) at t = ", 0) == 0);
    CHECK(up.find(": the look_at frame is undefined where the aim is parallel to up; choose another 'up' or keep the target "
                  "off that direction") != std::string::npos);
    CHECK(std::abs(time_in_message(up) - 1) < 2e-6);
    // Passing 0.05 beside the point below it: within atan(0.05) = 2.9 degrees of up, a warning.
    const Scene near = scene_from_yaml(head + "  cam:\n    keys: [{t: 0, p: [-1, 0.05, 0]}, {t: 2, p: [1, 0.05, 0]}]\n" +
                                "    rotation: {look_at: {point: [0, 0, 1]}}\n");
    REQUIRE(near.warnings().size() == 1);
    const std::string warning = near.warnings()[0].format();
    CHECK(warning.rfind("scene.yaml:5:25: warning: bodies.cam.rotation.look_at: the direction to the target comes within 5 "
                        "degrees of the up direction [0, 0, 1] (or its opposite) at t = ", 0) == 0);
    CHECK(warning.find(": the body rolls fast about its aim near there") != std::string::npos);
    const double t_first = time_in_message(warning);
    const double sine = std::sin(5 * std::numbers::pi / 180);
    // At t_first the sine of the angle to up, |(x, 0.05)| / |(x, 0.05, -1)|, is 5 degrees'.
    const double px = -1 + t_first, horizontal = std::hypot(px, 0.05);
    CHECK(std::abs(horizontal / std::hypot(horizontal, 1.0) - sine) < 1e-9);
    // Forward parallel to up is fine for look_at (body_up defaults to +y); body_up along forward is not.
    CHECK(scene_build_error(head + "  cam:\n" + through + "    rotation: {look_at: {point: [0, 3, 0], forward: [0, 0, -1], "
                      "up: [0, 0, 1], body_up: [0, 0, 2]}}\n") ==
          "scene.yaml:5:89: error: bodies.cam.rotation.look_at.body_up: the body's up axis [0, 0, 2] is parallel to forward "
          "[0, 0, -1]");
}

TEST_CASE("scene rules: the specs/invalid scene files give their expected message through the library") {
    const std::filesystem::path dir = std::filesystem::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "invalid";
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("scene_", 0) != 0) continue;
        const std::string text = read_file(entry.path());
        const std::string expected = name + ":" + text.substr(10, text.find('\n') - 10);
        std::string got;
        try {
            build_scene(parse_scene(text, name));
        } catch (const SpecError& e) {
            got = e.what();
        }
        CHECK_MESSAGE(got == expected, name);
        ++count;
    }
    CHECK(count >= 8);
}
