#include "output/gltf/viewer_curve.hpp"

#include <scriptmotion/rotation/rotation.hpp>

#include <algorithm>
#include <cmath>

namespace scriptmotion::gltf {
namespace {

std::array<float, 3> to_float(const Vec3& v) {
    return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}
// w x y z -> glTF's x y z w.
std::array<float, 4> to_float_xyzw(const Quat& q) {
    return {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z), static_cast<float>(q.w)};
}
Vec3 to_vec(const std::array<float, 3>& a) { return {a[0], a[1], a[2]}; }

// Hermite basis of Appendix C: v_t = h00 v_k + t_d h10 b_k + h01 v_k+1 + t_d h11 a_k+1.
struct Hermite {
    double h00, h10, h01, h11;
    Hermite(double a, double b, double t) {
        const double d = b - a, u = (t - a) / d, u2 = u * u, u3 = u2 * u;
        h00 = 2 * u3 - 3 * u2 + 1;
        h10 = d * (u3 - 2 * u2 + u);
        h01 = -2 * u3 + 3 * u2;
        h11 = d * (u3 - u2);
    }
    double operator()(double v0, double b0, double v1, double a1) const {
        return h00 * v0 + h10 * b0 + h01 * v1 + h11 * a1;
    }
};

// Appendix C "Spherical Linear Interpolation": the short way, whatever the stored signs.
Quat slerp_xyzw(const std::array<float, 4>& p, const std::array<float, 4>& q, double u) {
    double d = 0;
    for (int i = 0; i < 4; ++i) d += double(p[i]) * double(q[i]);
    const double s = d < 0 ? -1 : 1;
    const double angle = std::acos(std::min(1.0, std::abs(d)));
    double w0 = 1 - u, w1 = u;
    if (angle > 1e-8) {
        w0 = std::sin(angle * (1 - u)) / std::sin(angle);
        w1 = std::sin(angle * u) / std::sin(angle);
    }
    double r[4];
    for (int i = 0; i < 4; ++i) r[i] = w0 * p[i] + s * w1 * q[i];
    return normalized(Quat{r[3], r[0], r[1], r[2]});
}

}  // namespace

void IntervalError::merge(const IntervalError& other) {
    if (other.position > position) {
        position = other.position;
        position_time = other.position_time;
    }
    if (other.rotation > rotation) {
        rotation = other.rotation;
        rotation_time = other.rotation_time;
    }
}

double float_time(double time) { return static_cast<double>(static_cast<float>(time)); }

bool has_hold_key(const std::vector<GltfKey>& keys) { return keys.front().time > 0; }

Vec3 converted(const LengthConversion& conversion, const Vec3& v) { return {conversion(v.x), conversion(v.y), conversion(v.z)}; }

GltfKey make_key(const State& state, bool flip, const LengthConversion& to_metres) {
    const Quat q = flip ? -state.orientation : state.orientation;
    const Vec3& w = state.angular_velocity;
    const Quat rate = Quat{0, w.x, w.y, w.z} * q * 0.5;  // q' = omega q / 2, world frame
    GltfKey key;
    key.time = state.time;
    key.translation = to_float(converted(to_metres, state.position));
    key.translation_rate = to_float(converted(to_metres, state.velocity));
    key.rotation = to_float_xyzw(q);
    key.rotation_rate = to_float_xyzw(rate);
    return key;
}

Vec3 viewer_translation(const GltfKey& a, const GltfKey& b, double t, GltfInterpolation interpolation) {
    if (interpolation == GltfInterpolation::linear) {
        const double u = (t - a.time) / (b.time - a.time);
        return to_vec(a.translation) * (1 - u) + to_vec(b.translation) * u;
    }
    const Hermite h(a.time, b.time, t);
    double r[3];
    for (int i = 0; i < 3; ++i) r[i] = h(a.translation[i], a.translation_rate[i], b.translation[i], b.translation_rate[i]);
    return {r[0], r[1], r[2]};
}

Quat viewer_rotation(const GltfKey& a, const GltfKey& b, double t, GltfInterpolation interpolation) {
    if (interpolation == GltfInterpolation::linear) return slerp_xyzw(a.rotation, b.rotation, (t - a.time) / (b.time - a.time));
    const Hermite h(a.time, b.time, t);
    double r[4];
    for (int i = 0; i < 4; ++i) r[i] = h(a.rotation[i], a.rotation_rate[i], b.rotation[i], b.rotation_rate[i]);
    const Quat q{r[3], r[0], r[1], r[2]};
    return norm(q) > 0 ? normalized(q) : Quat{};
}

}  // namespace scriptmotion::gltf
