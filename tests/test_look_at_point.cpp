// rotation.look_at with a point in a single-body spec: the aim is exact, the rates are the
// derivatives of the orientation, and a target the body passes through is refused.
#include "test_support.hpp"

#include <doctest/doctest.h>

#include <scriptmotion/rotation/quaternion.hpp>

#include <algorithm>
#include <cmath>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

constexpr const char* kSpec = R"(scriptmotion: 1
name: watcher
path: {through: [[0, 0, 0], [2, 1, 0.5], [4, -1, 1], [6, 0, 0]]}
timing: {ease_in_out: {start: 0, duration: 3}}
rotation:
  look_at: {point: [3, 4, 2], forward: [0, 0, -1], up: [0, 0, 1]}
)";

// omega from the quaternion's central difference: omega = 2 q' q*.
Vec3 omega_of(const Quat& before, const Quat& after, const Quat& q, double h) {
    const Quat sign_after = dot(after, q) < 0 ? -after : after, sign_before = dot(before, q) < 0 ? -before : before;
    const Quat dq = (sign_after + -sign_before) * (1 / (2 * h));
    const Quat w = dq * conjugate(q);
    return Vec3{w.x, w.y, w.z} * 2;
}

}  // namespace

TEST_CASE("look_at point: the forward axis points at the target to 1e-14 rad at every sample") {
    const Motion motion = motion_from_yaml(kSpec, "watcher.yaml");
    const Vec3 target{3, 4, 2}, forward{0, 0, -1};
    double worst = 0;
    for (int k = 0; k <= 3000; ++k) {
        const State s = motion.at(3.0 * k / 3000);
        const Vec3 aim = rotate(s.orientation, forward), to = direction(target - s.position);
        worst = std::max(worst, std::atan2(norm(cross(aim, to)), dot(aim, to)));
    }
    MESSAGE("largest aim error " << worst << " rad");
    CHECK(worst <= 1e-14);
}

TEST_CASE("look_at point: omega and alpha are the derivatives (central differences fall as h^2)") {
    const Motion motion = motion_from_yaml(kSpec, "watcher.yaml");
    for (const double t : {0.4, 1.3, 2.2}) {
        double errors[2][2] = {};
        for (int j = 0; j < 2; ++j) {
            const double h = j == 0 ? 1e-3 : 5e-4;
            const State s = motion.at(t), a = motion.at(t - h), b = motion.at(t + h);
            errors[j][0] = norm(omega_of(a.orientation, b.orientation, s.orientation, h) - s.angular_velocity);
            errors[j][1] = norm((b.angular_velocity - a.angular_velocity) / (2 * h) - s.angular_acceleration);
        }
        INFO("t = " << t);
        for (int i = 0; i < 2; ++i) {
            const double ratio = errors[0][i] / errors[1][i];
            INFO("quantity " << i << ": errors " << errors[0][i] << ", " << errors[1][i] << ", ratio " << ratio);
            CHECK(errors[0][i] < 1e-5);
            CHECK(ratio > 3.5);
            CHECK(ratio < 4.5);
        }
    }
}

TEST_CASE("look_at point: a path through the target, or an aim along up, is refused with the time") {
    std::string through = kSpec;
    through.replace(through.find("[3, 4, 2]"), 9, "[2, 1, 0.5]");
    const auto r = run_cli("validate -", through);
    CHECK(r.status == 2);
    CHECK(r.err.find("<stdin>:6:12: error: rotation.look_at: the target comes within") == 0);
    CHECK(r.err.find("at t = ") != std::string::npos);
    std::string above = kSpec;
    above.replace(above.find("[3, 4, 2]"), 9, "[2, 1, 9.5]");
    above.replace(above.find("[2, 1, 0.5]"), 11, "[2, 1, 0.5]");
    // The target straight above the second point: the aim is along up when the body passes it.
    const auto u = run_cli("validate -", above);
    CHECK(u.status == 2);
    CHECK(u.err.find("the direction to the target comes within 1e-6 rad of the up direction") != std::string::npos);
}

TEST_CASE("look_at body in a single-body spec is refused: it needs a scene") {
    std::string spec = kSpec;
    spec.replace(spec.find("point: [3, 4, 2]"), 16, "body: other");
    const auto r = run_cli("validate -", spec);
    CHECK(r.status == 2);
    CHECK(r.err.find("rotation.look_at.body: a body to look at needs a scene") != std::string::npos);
}
