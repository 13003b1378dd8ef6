#include "output/usd/usd_orient.hpp"

#include <scriptmotion/rotation/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace scriptmotion::usd {

Quat gf_slerp(double alpha, const Quat& q0, const Quat& q1) {
    double c = dot(q0, q1);
    const bool flip = c < 0;
    if (flip) c = -c;
    double s0 = 1 - alpha, s1 = alpha;
    if (1 - c > 0.00001) {  // GfSlerp's own threshold
        const double theta = std::acos(c), s = std::sin(theta);
        s0 = std::sin((1 - alpha) * theta) / s;
        s1 = std::sin(alpha * theta) / s;
    }
    if (flip) s1 = -s1;
    return q0 * s0 + q1 * s1;
}

Quat gf_rotation(const Quat& q) {
    const Vec3 axis = q.vec();
    const double len = norm(axis);
    if (!(len > 1e-10)) return Quat{};  // GF_MIN_VECTOR_LENGTH: the identity
    const double half = std::acos(std::clamp(q.w, -1.0, 1.0));
    const Vec3 n = axis * (std::sin(half) / len);
    return {std::cos(half), n.x, n.y, n.z};
}

Quat exact_slerp(double alpha, const Quat& q0, const Quat& q1) {
    const Quat b = dot(q0, q1) < 0 ? -q1 : q1;
    const double c = std::min(1.0, dot(q0, b));
    const double theta = std::acos(c);
    if (theta < 1e-12) return q0;
    const double s = std::sin(theta);
    const Quat q = q0 * (std::sin((1 - alpha) * theta) / s) + b * (std::sin(alpha * theta) / s);
    return q * (1 / norm(q));
}

double orient_deviation(const Quat& q0, const Quat& q1) {
    double worst = 0;
    for (int i = 1; i <= 3; ++i) {
        const double alpha = i / 4.0;
        worst = std::max(worst, rotation_angle(gf_rotation(gf_slerp(alpha, q0, q1)), exact_slerp(alpha, q0, q1)));
    }
    return worst;
}

}  // namespace scriptmotion::usd
