#pragma once
// Orientation curves q(t) and their exact angular rates (../shared/design/math.md section 3).
//
// Conventions, for the whole library: quaternions are w, x, y, z with the Hamilton product; a
// body vector x is seen in the world as q x q*; angular velocity and acceleration are in the
// world frame, q' = omega q / 2, so omega = 2 q' q* and alpha = d omega/dt. Body-frame rates
// are q* omega q and q* alpha q.
//
// The curves here are built once and are then evaluated without allocating or failing:
// QuaternionSpline::at() clamps t into its domain, and FollowPathFrame::at() returns a valid
// (if arbitrary in roll) frame even where the tangent is parallel to up, which build_motion()
// rejects beforehand over the part of the path that is travelled.

#include <scriptmotion/base/math.hpp>

#include <vector>

namespace scriptmotion {

/// The half-angle exponential of Kim, Kim & Shin: (cos|v|, sin|v| v/|v|), a turn by 2|v| about v.
Quat quat_exp(const Vec3& v);
/// The inverse of quat_exp for a unit quaternion, with |result| in [0, pi] (at most pi/2 when q.w >= 0).
Vec3 quat_log(const Quat& q);
/// q / |q|. Precondition: q is not zero.
Quat normalized(const Quat& q);
/// The angle of the rotation that takes a to b, in [0, pi] rad: a distance on SO(3), so b and -b agree.
double rotation_angle(const Quat& a, const Quat& b);

/// An orientation and its rates at one time.
struct RotationState {
    Quat orientation;           ///< q, body to world, unit
    Vec3 angular_velocity;      ///< omega, world frame [rad/T]
    Vec3 angular_acceleration;  ///< alpha = d omega/dt, world frame [rad/T^2]
};

/// The cumulative cubic B-spline quaternion curve of Kim, Kim & Shin (SIGGRAPH 1995), C2 at
/// simple knots: q(t) = q_0 prod_{i=1..n} exp(omega_i Btilde_i(t)), Btilde_i = sum_{j>=i} N_{j,3}
/// (math.md 3.1). The steps omega_i are free 3-vectors (a step turns by 2|omega_i|, which may
/// exceed 360 degrees). omega and alpha are the closed forms of math.md 3.2.
class QuaternionSpline {
public:
    QuaternionSpline() = default;
    /// knots: n + 5 non-decreasing values with knots[3] < knots[n + 1] (clamped ones make the
    /// curve start at q_0 and end at the last control quaternion); steps: omega_1..omega_n;
    /// start: q_0, normalised here. Preconditions checked by the caller.
    QuaternionSpline(std::vector<double> knots, const Quat& start, std::vector<Vec3> steps);

    /// q, omega and alpha at t, clamped into [begin(), end()]. At an interior knot the span on
    /// the right is used, or with `left` the one on the left (the two agree at simple knots).
    RotationState at(double t, bool left = false) const;

    double begin() const { return knots_[3]; }                  ///< start of the domain [T]
    double end() const { return knots_[knots_.size() - 4]; }    ///< end of the domain [T]
    const std::vector<double>& knots() const { return knots_; }
    /// omega_1..omega_n (element 0 is omega_1), half-angle log steps.
    const std::vector<Vec3>& steps() const { return steps_; }
    /// The control quaternions q_j = q_0 exp(omega_1) ... exp(omega_j), j = 0..n.
    const std::vector<Quat>& controls() const { return controls_; }

private:
    std::vector<double> knots_{0, 0, 0, 0, 1, 1, 1, 1};
    std::vector<Vec3> steps_{Vec3{}, Vec3{}, Vec3{}};
    std::vector<Quat> controls_{Quat{}, Quat{}, Quat{}, Quat{}};
};

/// How the key solver of fit_rotation_keys() fared.
struct RotationFit {
    QuaternionSpline spline;     ///< the curve (the last iterate when not converged)
    bool converged = false;      ///< every key equation met to 1e-13 rad and every key hit to 1e-10 rad
    bool continuation = false;   ///< plain Newton failed and the continuation fallback was used
    int iterations = 0;          ///< Newton iterations in all
    double residual = 0;         ///< max |F_k| of the local key equations at the end [rad]
    double key_error = 0;        ///< max angle between q(T_k) and key k, evaluated independently [rad]
    bool work_limit = false;     ///< the solver stopped at kMaxKeyIterations before converging
};

/// The most work fit_rotation_keys() does: Newton iterations times keys, summed over all its
/// solves (one costs about 2.5 us a key, so about 8 s in all); a fit that needs more fails.
inline constexpr double kMaxKeyIterations = 3e6;

/// The C2 KKS curve through keys[k] at times[k] (math.md 3.3): clamped knots
/// [T_0 x4, T_1 .. T_{m-1}, T_m x4], q_0 = key 0, omega_1 and omega_n from the world-frame end
/// angular velocities, and omega_2..omega_{n-1} solved by Newton on the local key equations
/// (block-tridiagonal analytic Jacobian, backtracking), falling back to continuation over the
/// key-to-key rotations. Keys are taken the short way round (math.md 3.4). Preconditions: at
/// least 2 keys, times strictly increasing, no zero key. Never throws for lack of convergence:
/// check RotationFit::converged (and work_limit). max_key_iterations bounds the work.
RotationFit fit_rotation_keys(const std::vector<double>& times, const std::vector<Quat>& keys,
                              const Vec3& start_angular_velocity, const Vec3& end_angular_velocity,
                              double max_key_iterations = kMaxKeyIterations);

/// The follow-path frame of spec-format.md: the orientation that maps the body's `forward`
/// axis to the path's unit tangent T and its up axis b = normalise(up - (up.f) f) to
/// U = normalise(up - (up.T) T), with the angular rates of math.md 3.5.
class FollowPathFrame {
public:
    FollowPathFrame() = default;
    /// forward (body frame) and up (world frame): nonzero and not parallel (checked by build_motion).
    FollowPathFrame(const Vec3& forward, const Vec3& up);

    /// The frame at a point of the path with unit tangent T, curvature vector K = dT/ds and its
    /// derivative dK/ds, travelled at ds/dt = speed with d2s/dt2 = acceleration:
    /// omega = Omega(s) S', alpha = Omega'(s) S'^2 + Omega(s) S'' (math.md 3.5).
    RotationState at(const Vec3& tangent, const Vec3& curvature, const Vec3& curvature_derivative, double speed,
                     double acceleration) const;

    const Vec3& forward() const { return forward_; }  ///< unit, body frame
    const Vec3& body_up() const { return body_up_; }  ///< b, unit, body frame
    const Vec3& up() const { return up_; }            ///< unit, world frame

private:
    Vec3 forward_{1, 0, 0};
    Vec3 body_up_{0, 0, 1};
    Vec3 up_{0, 0, 1};
    Quat body_inverse_;  // the inverse of the rotation taking x, y, z to forward, b x forward, b
};

}  // namespace scriptmotion
