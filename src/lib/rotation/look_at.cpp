#include <scriptmotion/rotation/look_at.hpp>

#include <cmath>

namespace scriptmotion {

// T = d / n, n = |d|. With n' = T.d' and P = d' - T n' (d' without its part along T):
//   T'  = P / n,
//   T'' = (P' - T' n') / n,  P' = d'' - T' n' - T (T'.d' + T.d'').
// The follow_path frame's rates per unit of its parameter are then the rates per unit time
// (speed 1, no acceleration): omega = Omega(t), alpha = Omega'(t).
RotationState LookAtFrame::at(const Vec3& d, const Vec3& d1, const Vec3& d2) const {
    const double n = norm(d);
    if (!(n > 0)) return frame_.at({1, 0, 0}, {}, {}, 0, 0);
    const Vec3 t = d / n;
    const double n1 = dot(t, d1);
    const Vec3 p = d1 - t * n1;
    const Vec3 t1 = p / n;
    const Vec3 p1 = d2 - t1 * n1 - t * (dot(t1, d1) + dot(t, d2));
    const Vec3 t2 = (p1 - t1 * n1) / n;
    return frame_.at(t, t1, t2, 1, 0);
}

}  // namespace scriptmotion
