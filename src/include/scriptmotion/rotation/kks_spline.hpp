#pragma once
// The KKS quaternion spline (rotation.through, and the orientations of keys) and its key fit.
// QuaternionSpline::at() clamps t into its domain; built once, it is evaluated without
// allocating or failing.

#include <scriptmotion/base/math.hpp>
#include <scriptmotion/rotation/quaternion.hpp>
#include <scriptmotion/rotation/rotation_state.hpp>

#include <vector>

namespace scriptmotion {

/// The cumulative cubic B-spline quaternion curve of Kim, Kim & Shin (SIGGRAPH 1995), C2 at
/// simple knots: q(t) = q_0 prod_{i=1..n} exp(omega_i Btilde_i(t)), Btilde_i = sum_{j>=i} N_{j,3}
/// (Kim, Kim & Shin). The steps omega_i are free 3-vectors (a step turns by 2|omega_i|, which may
/// exceed 360 degrees). omega and alpha are in closed form.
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

/// The C2 KKS curve through keys[k] at times[k]: clamped knots
/// [T_0 x4, T_1 .. T_{m-1}, T_m x4], q_0 = key 0, omega_1 and omega_n from the world-frame end
/// angular velocities, and omega_2..omega_{n-1} solved by Newton on the local key equations
/// (block-tridiagonal analytic Jacobian, backtracking), falling back to continuation over the
/// key-to-key rotations. Keys are taken the short way round. Preconditions: at
/// least 2 keys, times strictly increasing, no zero key. Never throws for lack of convergence:
/// check RotationFit::converged (and work_limit). max_key_iterations bounds the work.
RotationFit fit_rotation_keys(const std::vector<double>& times, const std::vector<Quat>& keys,
                              const Vec3& start_angular_velocity, const Vec3& end_angular_velocity,
                              double max_key_iterations = kMaxKeyIterations);

}  // namespace scriptmotion
