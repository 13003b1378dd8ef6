// A scripted tray carrying a free 10 cm box in Bullet, the tray's motion from scriptmotion.
//
//   tray_box SPEC [STEP]     (STEP: the simulation's time step h in seconds, default 0.002)
//
// Runs the scene three times, once for each velocity the kinematic tray can be given, and
// prints one JSON line: the box's largest and final slip on the tray (mm) and whether it stayed
// on, for
//   "inferred"  Bullet's own: saveKinematicState differences the motion state's poses,
//   "exact"     the exact v(t) and omega(t) at the step's start,
//   "step"      the velocity of the step itself, Motion::step_state(t, h): the constant
//               velocities that carry pose(t) to pose(t + h) in one step h.
//
// What Bullet needs:
// - A kinematic body (mass 0, CF_KINEMATIC_OBJECT, never deactivated) takes its pose from its
//   motion state's getWorldTransform at every step.
// - stepSimulation's saveKinematicState then overwrites the body's velocities with the
//   difference of its last two poses, so velocities set before stepSimulation are lost. They
//   are set in an internal PRE-tick callback, which runs after that, before the solver.
// - btQuaternion takes x, y, z, w; scriptmotion's Quat is w, x, y, z. btQuaternion(q.w, q.x,
//   q.y, q.z) compiles and is wrong.
// - Bullet's velocities are world-frame, as Motion's are. Friction coefficients multiply:
//   1.0 x 0.8 gives 0.8.
#include <scriptmotion/scriptmotion.hpp>

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace {

using scriptmotion::Motion;
using scriptmotion::State;

constexpr btScalar box_half = btScalar(0.05);  // a 10 cm cube
const btVector3 tray_half(btScalar(0.3), btScalar(0.3), btScalar(0.01));

enum class Velocity { inferred, exact, step };

btVector3 bt(const scriptmotion::Vec3& v) { return btVector3(btScalar(v.x), btScalar(v.y), btScalar(v.z)); }

btTransform pose_of(const State& s) {
    const scriptmotion::Quat& q = s.orientation;
    return btTransform(btQuaternion(btScalar(q.x), btScalar(q.y), btScalar(q.z), btScalar(q.w)), bt(s.position));
}

// The tray's pose for Bullet: the motion's pose at the current step's start.
struct TrayMotionState : btMotionState {
    btTransform pose = btTransform::getIdentity();
    void getWorldTransform(btTransform& out) const override { out = pose; }
    void setWorldTransform(const btTransform&) override {}  // kinematic: Bullet never moves it
};

// What the pre-tick callback needs (the world's user info).
struct Scene {
    btRigidBody* tray = nullptr;
    State state;       // the tray's state at the step's start, velocities as chosen
    bool hold = true;  // settling: the tray at rest
    Velocity velocity = Velocity::step;
};

void set_tray_velocity(btDynamicsWorld* world, btScalar) {
    const Scene& scene = *static_cast<Scene*>(world->getWorldUserInfo());
    if (scene.hold) {
        scene.tray->setLinearVelocity(btVector3(0, 0, 0));
        scene.tray->setAngularVelocity(btVector3(0, 0, 0));
    } else if (scene.velocity != Velocity::inferred) {  // inferred: keep saveKinematicState's
        scene.tray->setLinearVelocity(bt(scene.state.velocity));
        scene.tray->setAngularVelocity(bt(scene.state.angular_velocity));
    }
}

struct Slip {
    double max = 0, final = 0;
    bool on_tray = true;
};

Slip run(const Motion& motion, double h, Velocity velocity) {
    btDefaultCollisionConfiguration configuration;
    btCollisionDispatcher dispatcher(&configuration);
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &configuration);
    world.setGravity(btVector3(0, 0, btScalar(-9.81)));

    btBoxShape tray_shape(tray_half), box_shape(btVector3(box_half, box_half, box_half));
    TrayMotionState tray_state;  // at the first pose before the body reads it, else its first
    tray_state.pose = pose_of(motion.at(motion.start_time()));  // step jumps from the origin
    btRigidBody tray(btRigidBody::btRigidBodyConstructionInfo(0, &tray_state, &tray_shape));
    tray.setCollisionFlags(tray.getCollisionFlags() | btCollisionObject::CF_KINEMATIC_OBJECT);
    tray.setActivationState(DISABLE_DEACTIVATION);
    tray.setFriction(1);

    const auto box_mass = btScalar(0.1);
    btVector3 inertia;
    box_shape.calculateLocalInertia(box_mass, inertia);
    btDefaultMotionState box_state(tray_state.pose * btTransform(btQuaternion::getIdentity(),
                                                                 btVector3(0, 0, tray_half.z() + box_half)));
    btRigidBody box(btRigidBody::btRigidBodyConstructionInfo(box_mass, &box_state, &box_shape, inertia));
    box.setFriction(btScalar(0.8));
    box.setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(&tray);
    world.addRigidBody(&box);

    Scene scene;
    scene.tray = &tray;
    scene.velocity = velocity;
    world.setInternalTickCallback(set_tray_velocity, &scene, true);  // true: before each tick

    auto box_in_tray = [&] { return (tray_state.pose.inverse() * box.getWorldTransform()).getOrigin(); };
    for (int k = 0; k < int(0.2 / h); ++k) world.stepSimulation(btScalar(h), 0);  // settle, tray at rest
    const btVector3 start = box_in_tray();
    scene.hold = false;

    const long steps = std::lround(std::floor((motion.end_time() - motion.start_time()) / h + 1e-9));
    scriptmotion::SampleHint hint;
    Slip slip;
    for (long n = 0; n < steps; ++n) {
        const double t = motion.start_time() + double(n) * h;
        scene.state = velocity == Velocity::step ? motion.step_state(t, h, hint) : motion.at(t, hint);
        tray_state.pose = pose_of(scene.state);
        world.stepSimulation(btScalar(h), 0);  // maxSubSteps 0: one step of exactly h
        tray_state.pose = pose_of(motion.at(t + h));  // where the motion has the tray at t + h
        const btVector3 offset = box_in_tray() - start;
        slip.final = std::hypot(double(offset.x()), double(offset.y()));
        slip.max = std::max(slip.max, slip.final);
        const btVector3 at = box_in_tray();
        slip.on_tray = slip.on_tray && std::abs(double(offset.z())) < 0.01 && std::abs(double(at.x())) < tray_half.x() &&
                       std::abs(double(at.y())) < tray_half.y();
    }
    world.removeRigidBody(&box);
    world.removeRigidBody(&tray);
    return slip;
}

// `text` as a JSON string, quotes included: " and \ escaped, control characters as \u00XX.
std::string json_string(const std::string& text) {
    std::string json = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') {
            json += '\\';
            json += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            char escape[8];
            std::snprintf(escape, sizeof escape, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
            json += escape;
        } else {
            json += c;
        }
    }
    return json + "\"";
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: tray_box SPEC [STEP]\n");
        return 2;
    }
    try {
        const Motion motion = scriptmotion::build_motion(scriptmotion::load_spec(argv[1]));
        const double h = argc == 3 ? std::stod(argv[2]) : 0.002;
        motion.check_step(h);
        const char* names[] = {"inferred", "exact", "step"};
        Slip slips[3];
        for (int k = 0; k < 3; ++k) slips[k] = run(motion, h, Velocity(k));
        std::string max, final, on;
        for (int k = 0; k < 3; ++k) {
            char buffer[160];
            const char* sep = k ? ", " : "";
            std::snprintf(buffer, sizeof buffer, "%s\"%s\": %.4f", sep, names[k], 1e3 * slips[k].max);
            max += buffer;
            std::snprintf(buffer, sizeof buffer, "%s\"%s\": %.4f", sep, names[k], 1e3 * slips[k].final);
            final += buffer;
            std::snprintf(buffer, sizeof buffer, "%s\"%s\": %s", sep, names[k], slips[k].on_tray ? "true" : "false");
            on += buffer;
        }
        std::printf("{\"engine\": \"bullet %d (%s)\", \"spec\": %s, \"h\": %g, \"max_slip_mm\": {%s}, "
                    "\"final_slip_mm\": {%s}, \"on_tray\": {%s}}\n",
                    btGetVersion(), sizeof(btScalar) == 8 ? "double" : "float", json_string(argv[1]).c_str(), h,
                    max.c_str(), final.c_str(), on.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tray_box: %s\n", e.what());
        return 1;
    }
}
