#include <scriptmotion/rotation/rotation.hpp>

#include <cmath>

namespace scriptmotion {

// Half-angle convention of Kim, Kim & Shin: exp(v) turns by 2|v|.
Quat quat_exp(const Vec3& v) {
    const double angle = norm(v);
    if (angle == 0) return {};
    // sin(angle) / angle needs no series: both are accurate to an ulp for every angle > 0.
    const double k = std::sin(angle) / angle;
    return {std::cos(angle), v.x * k, v.y * k, v.z * k};
}

Vec3 quat_log(const Quat& q) {
    const Vec3 v = q.vec();
    const double n = norm(v);
    if (n == 0) return {};
    return v * (std::atan2(n, q.w) / n);  // atan2 keeps full accuracy near 0 and near pi
}

Quat normalized(const Quat& q) { return q * (1 / norm(q)); }

double rotation_angle(const Quat& a, const Quat& b) {
    const Quat d = conjugate(a) * b;
    return 2 * std::atan2(norm(d.vec()), std::abs(d.w));
}

}  // namespace scriptmotion
