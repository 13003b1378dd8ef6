#pragma once
// A piecewise polynomial curve in Dim dimensions: the form every spline of a spec is turned
// into once, at build time. Piece j covers the spline parameter [begin_j, end_j] and is a
// polynomial of degree <= kMaxDegree in its local variable x = (u - begin_j) / (end_j - begin_j)
// in [0, 1]. Derivatives are taken with respect to x: the arc-length and time
// reparameterisations only use ratios of them, which do not depend on the scale of x.

#include <array>
#include <cstddef>
#include <vector>

namespace scriptmotion {

/// The highest polynomial degree a piece may have.
inline constexpr int kMaxDegree = 5;

/// A point of a curve and its first three derivatives with respect to the local variable x.
template <int Dim>
struct Jet {
    std::array<double, Dim> value{}, d1{}, d2{}, d3{};
};

/// One polynomial piece: value(x) = sum_k coefficients[k] x^k, x in [0, 1].
template <int Dim>
struct PolynomialPiece {
    int degree = 3;    ///< highest power used
    double begin = 0;  ///< spline parameter at x = 0
    double end = 1;    ///< spline parameter at x = 1
    std::array<std::array<double, Dim>, kMaxDegree + 1> coefficients{};
    std::array<double, Dim> end_value{};  ///< the value at x = 1 exactly, when has_end_value
    bool has_end_value = false;

    /// Value and derivatives up to Order (<= 3; the higher ones are left 0) at x by Horner's
    /// rule (exact for any x, also outside [0, 1]).
    template <int Order = 3>
    Jet<Dim> jet(double x) const {
        switch (degree) {  // unrolled for each degree: this is the innermost loop of sampling
            case 2: return jet_of_degree<2, Order>(x);
            case 3: return jet_of_degree<3, Order>(x);
            case 4: return jet_of_degree<4, Order>(x);
            case 5: return jet_of_degree<5, Order>(x);
            default: return jet_of_degree<1, Order>(x);
        }
    }

    /// jet() for a known degree D (<= kMaxDegree).
    template <int D, int Order = 3>
    Jet<Dim> jet_of_degree(double x) const {
        Jet<Dim> j = sums_of_degree<D, Order>(x);
        if (has_end_value && x == 1) j.value = end_value;
        return j;
    }
    /// jet_of_degree() without the exact end value: the sums alone, in a loop without branches
    /// (a loop over samples vectorises; it then sets end_value where x == 1 itself).
    template <int D, int Order = 3>
    Jet<Dim> sums_of_degree(double x) const {
        // Each derivative by its own Horner sum of k c_k x^(k-1), ...: then the derivative at
        // x = 0 or 1 is exactly the sum of its coefficients (0 where the ends are at rest),
        // which the joint Horner recurrence would miss by rounding.
        // Each sum starts at its leading term (not at 0 x + c, which costs the same steps again
        // and differs at most in the sign of a zero).
        // (unrolled whatever the compiler's size heuristics: with k known each line is one step)
        Jet<Dim> j;
#pragma GCC unroll 8
        for (int k = D; k >= 0; --k) {
            const double f1 = k, f2 = k * (k - 1), f3 = k * (k - 1) * (k - 2);
#pragma GCC unroll 4
            for (int i = 0; i < Dim; ++i) {
                const double c = coefficients[k][i];
                if (Order >= 3 && k >= 3) j.d3[i] = k == D ? f3 * c : j.d3[i] * x + f3 * c;
                if (Order >= 2 && k >= 2) j.d2[i] = k == D ? f2 * c : j.d2[i] * x + f2 * c;
                if (Order >= 1 && k >= 1) j.d1[i] = k == D ? f1 * c : j.d1[i] * x + f1 * c;
                j.value[i] = k == D ? c : j.value[i] * x + c;
            }
        }
        return j;
    }
    /// The spline parameter at local x.
    double parameter(double x) const { return begin + (end - begin) * x; }
};

/// A curve made of polynomial pieces joined end to end, in order of increasing parameter.
template <int Dim>
struct PiecewisePolynomial {
    int degree = 3;
    std::vector<PolynomialPiece<Dim>> pieces;

    double begin() const { return pieces.front().begin; }
    double end() const { return pieces.back().end; }
};

}  // namespace scriptmotion
