#include <scriptmotion/rotation/rotation.hpp>

#include <cmath>

namespace scriptmotion {
namespace {

Vec3 unit(const Vec3& v) { return direction(v); }

// The unit quaternion of the rotation matrix with columns a, b, c (Shepperd's method: the
// largest of w, x, y, z is found first, so that no division is by a small number).
Quat from_columns(const Vec3& a, const Vec3& b, const Vec3& c) {
    const double m00 = a.x, m10 = a.y, m20 = a.z, m01 = b.x, m11 = b.y, m21 = b.z, m02 = c.x, m12 = c.y, m22 = c.z;
    const double trace = m00 + m11 + m22;
    Quat q;
    if (trace >= m00 && trace >= m11 && trace >= m22) {
        const double s = 2 * std::sqrt(1 + trace);
        q = {s / 4, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s};
    } else if (m00 >= m11 && m00 >= m22) {
        const double s = 2 * std::sqrt(1 + m00 - m11 - m22);
        q = {(m21 - m12) / s, s / 4, (m01 + m10) / s, (m02 + m20) / s};
    } else if (m11 >= m22) {
        const double s = 2 * std::sqrt(1 + m11 - m00 - m22);
        q = {(m02 - m20) / s, (m01 + m10) / s, s / 4, (m12 + m21) / s};
    } else {
        const double s = 2 * std::sqrt(1 + m22 - m00 - m11);
        q = {(m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, s / 4};
    }
    return normalized(q);
}

}  // namespace

FollowPathFrame::FollowPathFrame(const Vec3& forward, const Vec3& up) : FollowPathFrame(forward, up, up) {}

FollowPathFrame::FollowPathFrame(const Vec3& forward, const Vec3& up, const Vec3& body_up)
    : forward_(unit(forward)), up_(unit(up)) {
    const Vec3 w = unit(body_up);
    body_up_ = unit(w - forward_ * dot(w, forward_));  // scriptmotion-spec(5) ROTATION: b = normalise(w - (w.f) f)
    body_inverse_ = conjugate(from_columns(forward_, cross(body_up_, forward_), body_up_));
}

// The rates (checked by tests/test_rotation.cpp against tests/reference/rotation_reference.py,
// 50 digits): the world frame [T, e2, e3] with e2 = u x T / sigma,
// e3 = T x e2 = U, sigma = |u x T|, turns per unit arc length at
//   Omega  = T x K + rho T,                 rho  = (u.T)(u.(T x K)) / sigma^2,
//   Omega' = T x K' + rho' T + rho K,       rho' = [(u.K)(u.(T x K)) + (u.T)(u.(T x K'))] / sigma^2
//                                                  - 2 (u.T)(u.(T x K)) ((u x T).(u x K)) / sigma^4,
// so omega = Omega S' and alpha = Omega' S'^2 + Omega S''. The body frame [f, b x f, b] is
// constant, so q = q_world q_body* turns at the same rates.
RotationState FollowPathFrame::at(const Vec3& tangent, const Vec3& curvature, const Vec3& curvature_derivative,
                                  double speed, double acceleration) const {
    const Vec3& u = up_;
    const Vec3& t = tangent;
    const Vec3 u_x_t = cross(u, t);
    const double sigma2 = dot(u_x_t, u_x_t);
    Vec3 e2;
    double rho = 0, rho_derivative = 0;
    const Vec3 t_x_k = cross(t, curvature);
    if (sigma2 > 0) {
        e2 = u_x_t / std::sqrt(sigma2);
        const double ut = dot(u, t), utk = dot(u, t_x_k);
        rho = ut * utk / sigma2;
        rho_derivative = (dot(u, curvature) * utk + ut * dot(u, cross(t, curvature_derivative))) / sigma2 -
                         2 * ut * utk * dot(u_x_t, cross(u, curvature)) / (sigma2 * sigma2);
    } else {
        // Tangent along up: the roll is undefined (build_motion rejects this where the body goes).
        // Any frame with forward along T keeps at() total.
        const Vec3 other = std::abs(t.x) < 0.5 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
        e2 = unit(cross(other, t));
    }
    const Vec3 e3 = cross(t, e2);
    const Vec3 omega_s = t_x_k + t * rho;
    const Vec3 omega_ss = cross(t, curvature_derivative) + t * rho_derivative + curvature * rho;
    RotationState out;
    out.orientation = normalized(from_columns(t, e2, e3) * body_inverse_);
    out.angular_velocity = omega_s * speed;
    out.angular_acceleration = omega_ss * (speed * speed) + omega_s * acceleration;
    return out;
}

}  // namespace scriptmotion
