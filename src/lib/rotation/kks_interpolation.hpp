#pragma once
// The local key equations for a KKS curve through key orientations, with their
// analytic block-tridiagonal Jacobian. fit_rotation_keys() (rotation.hpp) solves them; this
// header exists so that the tests can check the Jacobian against finite differences.

#include <scriptmotion/rotation/rotation.hpp>

#include <array>
#include <cstddef>
#include <vector>

namespace scriptmotion {

/// A 3x3 matrix, row-major.
struct Mat3 {
    double m[3][3] = {};
};

/// One factor exp(coefficient * omega_index) of a key equation.
struct StepFactor {
    double coefficient = 0;
    std::size_t index = 0;  ///< i of omega_i, 1..n
};

/// F_k = 2 log+( (p_k* p_{k+1})* q(T_k)* q(T_{k+1}) ), k = 0..m-1, as functions of the free
/// steps x = omega_2..omega_{n-1} (n = m + 2); F = 0 means q(T_k) = +-p_k for every k.
/// q(T_k) is expanded exactly as QuaternionSpline::at() evaluates it, so that a solution
/// hits the keys in the curve's own arithmetic.
class KeyEquations {
public:
    /// keys: unit and hemisphere-aligned; times strictly increasing; end velocities world frame.
    KeyEquations(const std::vector<double>& times, const std::vector<Quat>& keys, const Vec3& start_angular_velocity,
                 const Vec3& end_angular_velocity);

    std::size_t size() const { return targets_.size(); }   ///< m: number of equations = number of unknowns
    /// omega_1..omega_n from the unknowns.
    std::vector<Vec3> steps(const std::vector<Vec3>& x) const;
    /// F_k for k = 0..m-1.
    void residual(const std::vector<Vec3>& x, std::vector<Vec3>& f) const;
    /// dF_k/dx_j for j = k-1, k, k+1 (blocks[k][j - k + 1]; blocks outside the range are zero).
    void jacobian(const std::vector<Vec3>& x, std::vector<std::array<Mat3, 3>>& blocks) const;
    /// The slerp-polyline guess at the Greville abscissae.
    std::vector<Vec3> initial_guess() const;
    /// The curve for the unknowns x.
    QuaternionSpline spline(const std::vector<Vec3>& x) const;
    const std::vector<double>& knots() const { return knots_; }

private:
    std::vector<double> times_;
    std::vector<Quat> keys_;
    std::vector<double> knots_;
    Vec3 first_step_, last_step_;                       // omega_1, omega_n
    std::vector<Quat> targets_;                         // (p_k* p_{k+1})*
    std::vector<std::vector<StepFactor>> factors_;      // q(T_k)* q(T_{k+1}) as a product of exps
};

/// Solves the block-tridiagonal system sum_j blocks[k][j] x_{k-1+j} = rhs_k by banded Gaussian
/// elimination with partial pivoting. Returns false if the matrix is singular.
bool solve_block_tridiagonal(const std::vector<std::array<Mat3, 3>>& blocks, const std::vector<Vec3>& rhs,
                             std::vector<Vec3>& x);

}  // namespace scriptmotion
