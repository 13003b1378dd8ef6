#include <scriptmotion/scene/composition.hpp>

#include <scriptmotion/rotation/quaternion.hpp>

namespace scriptmotion {

State compose(const State& parent, const State& own) {
    const Quat& q = parent.orientation;
    const Vec3& w = parent.angular_velocity;
    const Vec3 d = rotate(q, own.position);
    const Vec3 carried = rotate(q, own.velocity);  // R v_c
    const Vec3 spin = rotate(q, own.angular_velocity);  // R w_c
    State out = own;
    out.position = parent.position + d;
    out.velocity = parent.velocity + cross(w, d) + carried;
    out.acceleration = parent.acceleration + cross(parent.angular_acceleration, d) + cross(w, cross(w, d)) +
                       cross(w, carried) * 2 + rotate(q, own.acceleration);
    out.orientation = normalized(q * own.orientation);
    out.angular_velocity = w + spin;
    out.angular_acceleration = parent.angular_acceleration + rotate(q, own.angular_acceleration) + cross(w, spin);
    return out;
}

State relative(const State& parent, const State& world) {
    const Quat back = conjugate(parent.orientation);  // R^T
    const Vec3& w = parent.angular_velocity;
    const Vec3 d = world.position - parent.position;
    const Vec3 carried = world.velocity - parent.velocity - cross(w, d);  // R v_c
    const Vec3 spin = world.angular_velocity - w;  // R w_c
    State out = world;
    out.position = rotate(back, d);
    out.velocity = rotate(back, carried);
    out.acceleration = rotate(back, world.acceleration - parent.acceleration - cross(parent.angular_acceleration, d) -
                                        cross(w, cross(w, d)) - cross(w, carried) * 2);
    out.orientation = normalized(back * world.orientation);
    out.angular_velocity = rotate(back, spin);
    out.angular_acceleration = rotate(back, world.angular_acceleration - parent.angular_acceleration - cross(w, spin));
    return out;
}

}  // namespace scriptmotion
