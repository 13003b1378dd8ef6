#include "rotation/kks_interpolation.hpp"

#include "rotation/kks_basis.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace scriptmotion {
namespace {

Mat3 operator*(const Mat3& a, const Mat3& b) {
    Mat3 c;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) c.m[i][j] += a.m[i][k] * b.m[k][j];
    return c;
}

Mat3& operator+=(Mat3& a, const Mat3& b) {
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) a.m[i][j] += b.m[i][j];
    return a;
}

// I + a [v]x + b [v]x^2.
Mat3 rodrigues_like(const Vec3& v, double a, double b) {
    const double x = v.x, y = v.y, z = v.z;
    const double s[3][3] = {{0, -z, y}, {z, 0, -x}, {-y, x, 0}};
    const double s2[3][3] = {{-(y * y + z * z), x * y, x * z}, {x * y, -(x * x + z * z), y * z},
                             {x * z, y * z, -(x * x + y * y)}};
    Mat3 out;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) out.m[i][j] = (i == j ? 1 : 0) + a * s[i][j] + b * s2[i][j];
    return out;
}

// Right Jacobian of SO(3) at the rotation vector phi: Exp(phi + d) = Exp(phi) Exp(J_r(phi) d).
Mat3 right_jacobian(const Vec3& phi) {
    const double t = norm(phi), t2 = t * t;
    double a, b;  // J_r = I - a [phi]x + b [phi]x^2
    if (t < 0.1) {
        a = 0.5 - t2 / 24 * (1 - t2 / 30 * (1 - t2 / 56));
        b = (1 - t2 / 20 * (1 - t2 / 42 * (1 - t2 / 72))) / 6;
    } else {
        const double h = std::sin(t / 2);
        a = 2 * h * h / t2;
        b = (t - std::sin(t)) / (t2 * t);
    }
    return rodrigues_like(phi, -a, b);
}

// Its inverse at |phi| <= pi: J_r^-1 = I + [phi]x / 2 + (1 - (t/2) cot(t/2)) / t^2 [phi]x^2, finite up to t = pi.
Mat3 inverse_right_jacobian(const Vec3& phi) {
    const double t = norm(phi), t2 = t * t;
    double b;
    if (t < 0.1) {
        b = (1 + t2 / 60 * (1 + t2 / 42 * (1 + t2 / 40))) / 12;
    } else {
        b = (1 - (t / 2) * std::cos(t / 2) / std::sin(t / 2)) / t2;
    }
    return rodrigues_like(phi, 0.5, b);
}

// The matrix of v -> q v q* for a unit q.
Mat3 rotation_matrix(const Quat& q) {
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    Mat3 r;
    r.m[0][0] = 1 - 2 * (y * y + z * z);
    r.m[0][1] = 2 * (x * y - w * z);
    r.m[0][2] = 2 * (x * z + w * y);
    r.m[1][0] = 2 * (x * y + w * z);
    r.m[1][1] = 1 - 2 * (x * x + z * z);
    r.m[1][2] = 2 * (y * z - w * x);
    r.m[2][0] = 2 * (x * z - w * y);
    r.m[2][1] = 2 * (y * z + w * x);
    r.m[2][2] = 1 - 2 * (x * x + y * y);
    return r;
}

// 2 log+(q): the rotation vector of q, |result| <= pi.
Vec3 rotation_vector(const Quat& q) { return quat_log(q.w < 0 ? -q : q) * 2; }

double max_abs(const std::vector<Vec3>& v) {
    double out = 0;
    for (const Vec3& a : v) {
        const double m = std::max({std::abs(a.x), std::abs(a.y), std::abs(a.z)});
        if (!(m <= out)) out = m;  // NaN propagates
    }
    return out;
}

struct Newton {
    std::vector<Vec3> x;
    double residual = INFINITY;
    int iterations = 0;
};

constexpr double kTolerance = 1e-13;  // max |F_k| [rad]

// What is left of the work limit, in key iterations (one Newton iteration on m keys costs m).
struct WorkLeft {
    double key_iterations = 0;
    bool exhausted = false;
};

// Newton with backtracking on max |F|, then up to two polishing steps.
Newton newton(const KeyEquations& equations, std::vector<Vec3> x, int max_iterations, double tolerance, WorkLeft& work) {
    const std::size_t m = equations.size();
    std::vector<Vec3> f(m), trial_f(m), step(m), trial(m), rhs(m);
    std::vector<std::array<Mat3, 3>> blocks(m);
    Newton out;
    equations.residual(x, f);
    double r = max_abs(f);
    int polish = 0;
    for (int iteration = 0; iteration < max_iterations && std::isfinite(r); ++iteration) {
        if (r < tolerance && (r == 0 || ++polish > 2)) break;
        if (work.key_iterations < static_cast<double>(m)) {
            work.exhausted = true;
            break;
        }
        work.key_iterations -= static_cast<double>(m);
        equations.jacobian(x, blocks);
        for (std::size_t k = 0; k < m; ++k) rhs[k] = -f[k];
        if (!solve_block_tridiagonal(blocks, rhs, step)) break;
        double lambda = 1, best = INFINITY;
        while (true) {
            for (std::size_t k = 0; k < m; ++k) trial[k] = x[k] + step[k] * lambda;
            equations.residual(trial, trial_f);
            best = max_abs(trial_f);
            if (best <= r || lambda < 1e-3) break;
            lambda /= 2;
        }
        ++out.iterations;
        if (!std::isfinite(best)) break;
        if (r < tolerance && !(best < r)) break;  // polishing no longer helps
        x.swap(trial);
        f.swap(trial_f);
        r = best;
    }
    out.x = std::move(x);
    out.residual = r;
    return out;
}

// Keys scaled towards the first: each key-to-key rotation by lambda (the continuation homotopy).
std::vector<Quat> scaled_keys(const std::vector<Quat>& keys, double lambda) {
    if (lambda == 1) return keys;  // exactly, not the rounded product of the steps
    std::vector<Quat> out{keys.front()};
    for (std::size_t k = 1; k < keys.size(); ++k) {
        const Vec3 step = quat_log(conjugate(keys[k - 1]) * keys[k]);
        out.push_back(normalized(out.back() * quat_exp(step * lambda)));
    }
    return out;
}

// Natural-parameter continuation: solve stage(lambda) for lambda from 0 to 1, warm-starting each
// Newton solve from the last solution; a stage that fails is retried with half the increment.
// Intermediate stages are solved to 1e-9 rad, the last one fully.
Newton continuation(const std::function<KeyEquations(double)>& stage, std::vector<Vec3> x, int& iterations,
                    WorkLeft& work) {
    double lambda = 0, increment = 1.0 / 20;
    Newton last;
    while (lambda < 1 && increment >= 1.0 / 4096 && !work.exhausted) {
        const double next = std::min(1.0, lambda + increment);
        const bool final_stage = next == 1.0;
        const double tolerance = final_stage ? kTolerance : 1e-9;
        Newton attempt = newton(stage(next), x, 40, tolerance, work);
        iterations += attempt.iterations;
        if (attempt.residual < tolerance) {
            x = attempt.x;
            lambda = next;
            increment = std::min(increment * 1.5, 0.25);
        } else {
            increment = (next - lambda) / 2;
        }
        if (final_stage) last = std::move(attempt);
    }
    if (last.x.empty()) last.x = std::move(x);  // never reached lambda = 1
    return last;
}

}  // namespace

KeyEquations::KeyEquations(const std::vector<double>& times, const std::vector<Quat>& keys,
                           const Vec3& start_angular_velocity, const Vec3& end_angular_velocity)
    : times_(times), keys_(keys) {
    const std::size_t m = times.size() - 1;
    knots_.assign(4, times.front());
    for (std::size_t k = 1; k < m; ++k) knots_.push_back(times[k]);
    knots_.insert(knots_.end(), 4, times.back());
    // omega(T_0) = (6 / h_1) q_0 omega_1 q_0*, so omega_1 = (h_1 / 6) p_0* W_0 p_0; likewise at the end.
    first_step_ = rotate(conjugate(keys.front()), start_angular_velocity) * ((times[1] - times[0]) / 6);
    last_step_ = rotate(conjugate(keys.back()), end_angular_velocity) * ((times[m] - times[m - 1]) / 6);

    std::vector<CumulativeBasis> at_key;
    for (std::size_t k = 0; k <= m; ++k) at_key.push_back(cumulative_basis(knots_, times[k], k == m));
    for (std::size_t k = 0; k < m; ++k) {
        targets_.push_back(conjugate(conjugate(keys[k]) * keys[k + 1]));
        // q(T_k) = q_{r-3} G_k with G_k = prod_{i=r-2..r} exp(Btilde_i(T_k) omega_i), r the span used at T_k.
        const CumulativeBasis& a = at_key[k];
        const CumulativeBasis& b = at_key[k + 1];
        std::vector<StepFactor> factors;
        for (std::size_t j = 3; j-- > 0;) factors.push_back({-a.b[0][j], a.span - 2 + j});  // G_k*
        for (std::size_t i = a.span - 2; i + 3 <= b.span; ++i) factors.push_back({1, i});   // q_{r-3}* q_{r'-3}
        for (std::size_t j = 0; j < 3; ++j) factors.push_back({b.b[0][j], b.span - 2 + j});  // G_{k+1}
        std::erase_if(factors, [](const StepFactor& f) { return f.coefficient == 0; });
        factors_.push_back(std::move(factors));
    }
}

std::vector<Vec3> KeyEquations::steps(const std::vector<Vec3>& x) const {
    std::vector<Vec3> out{first_step_};
    out.insert(out.end(), x.begin(), x.end());
    out.push_back(last_step_);
    return out;
}

void KeyEquations::residual(const std::vector<Vec3>& x, std::vector<Vec3>& f) const {
    const std::size_t m = size();
    f.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
        Quat q = targets_[k];
        for (const StepFactor& factor : factors_[k]) {
            const std::size_t i = factor.index;
            const Vec3& step = i == 1 ? first_step_ : i == m + 2 ? last_step_ : x[i - 2];
            q = q * quat_exp(step * factor.coefficient);
        }
        f[k] = rotation_vector(q);
    }
}

// dF_k = J_r^-1(F_k) (sum over the factors j of omega_i: R(S_j)^T 2c J_r(2c omega_i)) d omega_i, where S_j is
// the product of the factors after j: perturbing factor j by Exp(d) on the right perturbs the whole
// product by Exp(R(S_j)^T d), and exp(c omega) = Exp(2c omega) moves by J_r(2c omega) 2c d omega.
void KeyEquations::jacobian(const std::vector<Vec3>& x, std::vector<std::array<Mat3, 3>>& blocks) const {
    const std::size_t m = size();
    blocks.assign(m, {});
    std::vector<Quat> suffix;
    for (std::size_t k = 0; k < m; ++k) {
        const auto& factors = factors_[k];
        auto step_of = [&](std::size_t i) -> const Vec3& { return i == 1 ? first_step_ : i == m + 2 ? last_step_ : x[i - 2]; };
        suffix.assign(factors.size() + 1, Quat{});
        for (std::size_t j = factors.size(); j-- > 0;) {
            suffix[j] = quat_exp(step_of(factors[j].index) * factors[j].coefficient) * suffix[j + 1];
        }
        Quat q = targets_[k] * suffix[0];
        const Mat3 left = inverse_right_jacobian(rotation_vector(q));
        std::array<Mat3, 3> row{};
        for (std::size_t j = 0; j < factors.size(); ++j) {
            const std::size_t i = factors[j].index;
            if (i == 1 || i == m + 2) continue;  // fixed by the end velocities
            const double c = factors[j].coefficient;
            Mat3 d = rotation_matrix(conjugate(suffix[j + 1])) * right_jacobian(step_of(i) * (2 * c));
            for (auto& rowv : d.m)
                for (double& v : rowv) v *= 2 * c;
            const std::size_t unknown = i - 2;  // x index; equation k involves unknowns k-1, k, k+1 only
            if (unknown + 1 >= k && unknown <= k + 1) row[unknown + 1 - k] += d;
        }
        for (std::size_t j = 0; j < 3; ++j) blocks[k][j] = left * row[j];
    }
}

std::vector<Vec3> KeyEquations::initial_guess() const {
    const std::size_t m = size(), n = m + 2;
    auto slerp_polyline = [&](double t) {
        const auto it = std::upper_bound(times_.begin(), times_.end(), t);
        const std::size_t k = std::min<std::size_t>(it == times_.begin() ? 0 : static_cast<std::size_t>(it - times_.begin()) - 1, m - 1);
        const double a = (t - times_[k]) / (times_[k + 1] - times_[k]);
        return keys_[k] * quat_exp(quat_log(conjugate(keys_[k]) * keys_[k + 1]) * a);
    };
    std::vector<Quat> controls;
    for (std::size_t j = 0; j <= n; ++j) controls.push_back(slerp_polyline((knots_[j + 1] + knots_[j + 2] + knots_[j + 3]) / 3));
    controls[1] = keys_.front() * quat_exp(first_step_);
    std::vector<Vec3> x;
    for (std::size_t i = 2; i < n; ++i) {
        const Quat d = conjugate(controls[i - 1]) * controls[i];
        x.push_back(quat_log(d.w < 0 ? -d : d));
    }
    return x;
}

QuaternionSpline KeyEquations::spline(const std::vector<Vec3>& x) const {
    return QuaternionSpline(knots_, keys_.front(), steps(x));
}

bool solve_block_tridiagonal(const std::vector<std::array<Mat3, 3>>& blocks, const std::vector<Vec3>& rhs,
                             std::vector<Vec3>& x) {
    // Bandwidths 5 and 5; partial pivoting widens the upper one to 10. Row r keeps columns
    // r - 5 .. r + 10 (index c - r + 5): each row stays within them while it is eliminated.
    constexpr std::ptrdiff_t kl = 5, ku = 5, width = 2 * kl + ku + 1;
    const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(3 * blocks.size());
    std::vector<std::array<double, width>> a(static_cast<std::size_t>(size));
    std::vector<double> b(static_cast<std::size_t>(size));
    auto at = [&](std::ptrdiff_t r, std::ptrdiff_t c) -> double& {
        return a[static_cast<std::size_t>(r)][static_cast<std::size_t>(c - r + kl)];
    };
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(blocks.size()); ++k) {
        for (std::ptrdiff_t j = 0; j < 3; ++j) {
            const std::ptrdiff_t block_column = k - 1 + j;
            if (block_column < 0 || 3 * block_column >= size) continue;
            for (std::ptrdiff_t p = 0; p < 3; ++p)
                for (std::ptrdiff_t q = 0; q < 3; ++q)
                    at(3 * k + p, 3 * block_column + q) = blocks[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)].m[p][q];
        }
        const Vec3& v = rhs[static_cast<std::size_t>(k)];
        b[static_cast<std::size_t>(3 * k)] = v.x;
        b[static_cast<std::size_t>(3 * k + 1)] = v.y;
        b[static_cast<std::size_t>(3 * k + 2)] = v.z;
    }
    for (std::ptrdiff_t i = 0; i < size; ++i) {
        const std::ptrdiff_t last_row = std::min(size - 1, i + kl), last_column = std::min(size - 1, i + kl + ku);
        std::ptrdiff_t pivot = i;
        for (std::ptrdiff_t r = i + 1; r <= last_row; ++r)
            if (std::abs(at(r, i)) > std::abs(at(pivot, i))) pivot = r;
        if (!(std::abs(at(pivot, i)) > 0) || !std::isfinite(at(pivot, i))) return false;
        if (pivot != i) {
            for (std::ptrdiff_t c = i; c <= last_column; ++c) std::swap(at(i, c), at(pivot, c));
            std::swap(b[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(pivot)]);
        }
        for (std::ptrdiff_t r = i + 1; r <= last_row; ++r) {
            const double l = at(r, i) / at(i, i);
            if (l == 0) continue;
            at(r, i) = 0;
            for (std::ptrdiff_t c = i + 1; c <= last_column; ++c) at(r, c) -= l * at(i, c);
            b[static_cast<std::size_t>(r)] -= l * b[static_cast<std::size_t>(i)];
        }
    }
    std::vector<double> solution(static_cast<std::size_t>(size));
    for (std::ptrdiff_t i = size - 1; i >= 0; --i) {
        double s = b[static_cast<std::size_t>(i)];
        const std::ptrdiff_t last_column = std::min(size - 1, i + kl + ku);
        for (std::ptrdiff_t c = i + 1; c <= last_column; ++c) s -= at(i, c) * solution[static_cast<std::size_t>(c)];
        solution[static_cast<std::size_t>(i)] = s / at(i, i);
        if (!std::isfinite(solution[static_cast<std::size_t>(i)])) return false;
    }
    x.resize(blocks.size());
    for (std::size_t k = 0; k < blocks.size(); ++k) x[k] = {solution[3 * k], solution[3 * k + 1], solution[3 * k + 2]};
    return true;
}

RotationFit fit_rotation_keys(const std::vector<double>& times, const std::vector<Quat>& keys,
                              const Vec3& start_angular_velocity, const Vec3& end_angular_velocity,
                              double max_key_iterations) {
    // Unit keys, each on the hemisphere of the one before: every key step the short way round.
    std::vector<Quat> aligned;
    for (const Quat& key : keys) {
        Quat q = normalized(key);
        if (!aligned.empty() && dot(aligned.back(), q) < 0) q = -q;
        aligned.push_back(q);
    }
    const KeyEquations equations(times, aligned, start_angular_velocity, end_angular_velocity);
    RotationFit fit;
    // Plain Newton first (30 iterations), then continuation.
    WorkLeft work{max_key_iterations};
    Newton result = newton(equations, equations.initial_guess(), 30, kTolerance, work);
    fit.iterations = result.iterations;
    auto solved = [&] { return result.residual < kTolerance; };
    if (!solved()) {
        fit.continuation = true;
        // Continuation: scale every key-to-key rotation by lambda = 0 .. 1 (lambda = 0: all keys
        // equal, x = 0 nearly solves it), warm-starting each solve from the last.
        auto rotations = [&](const std::vector<double>& at) {
            return [&, at](double lambda) {
                return KeyEquations(at, scaled_keys(aligned, lambda), start_angular_velocity, end_angular_velocity);
            };
        };
        Newton scaled = continuation(rotations(times), std::vector<Vec3>(equations.size()), fit.iterations, work);
        if (scaled.residual < result.residual) result = std::move(scaled);
        if (!solved() && !work.exhausted) {
            // The solution branch may fold back before lambda = 1, mostly with uneven spacing.
            // Then the same with evenly spaced key times, and the times moved to their own after.
            std::vector<double> even;
            for (std::size_t k = 0; k < times.size(); ++k) {
                even.push_back(times.front() + (times.back() - times.front()) * static_cast<double>(k) /
                                                   static_cast<double>(times.size() - 1));
            }
            even.back() = times.back();
            Newton uniform = continuation(rotations(even), std::vector<Vec3>(equations.size()), fit.iterations, work);
            if (uniform.residual < kTolerance) {
                auto spacing = [&](double mu) {
                    std::vector<double> at = times;
                    if (mu == 1) return KeyEquations(at, aligned, start_angular_velocity, end_angular_velocity);
                    for (std::size_t k = 1; k + 1 < at.size(); ++k) at[k] = even[k] + (times[k] - even[k]) * mu;
                    return KeyEquations(at, aligned, start_angular_velocity, end_angular_velocity);
                };
                Newton moved = continuation(spacing, uniform.x, fit.iterations, work);
                if (moved.residual < result.residual) result = std::move(moved);
            }
        }
    }
    fit.residual = result.residual;
    if (result.x.size() != equations.size()) result.x = equations.initial_guess();
    fit.spline = equations.spline(result.x);
    // An independent check on the curve itself: every key hit, on SO(3).
    for (std::size_t k = 0; k < times.size(); ++k) {
        const double error = rotation_angle(aligned[k], fit.spline.at(times[k], k + 1 == times.size()).orientation);
        if (std::isnan(error) || error > fit.key_error) fit.key_error = error;
        if (std::isnan(error)) break;
    }
    fit.converged = fit.residual < kTolerance && fit.key_error < 1e-10;
    fit.work_limit = work.exhausted && !fit.converged;
    return fit;
}

}  // namespace scriptmotion
