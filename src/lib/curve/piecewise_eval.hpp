#pragma once
// The evaluation of PolynomialPiece (curve/piecewise.hpp), inline for the library's own code.
// Not installed: a consumer calls the instantiations of piecewise.cpp, compiled as the library
// is (-ffp-contract=off), so its results are the library's whatever its own flags. A library
// file that evaluates pieces in a hot loop includes this to inline them; any other gets the
// same bits through the call.

#include <scriptmotion/curve/piecewise.hpp>

namespace scriptmotion {

template <int Dim>
template <int Order>
inline Jet<Dim> PolynomialPiece<Dim>::jet(double x) const {
    switch (degree) {  // unrolled for each degree: this is the innermost loop of sampling
        case 2: return jet_of_degree<2, Order>(x);
        case 3: return jet_of_degree<3, Order>(x);
        case 4: return jet_of_degree<4, Order>(x);
        case 5: return jet_of_degree<5, Order>(x);
        default: return jet_of_degree<1, Order>(x);
    }
}

template <int Dim>
template <int D, int Order>
inline Jet<Dim> PolynomialPiece<Dim>::jet_of_degree(double x) const {
    Jet<Dim> j = sums_of_degree<D, Order>(x);
    if (has_end_value && x == 1) j.value = end_value;
    return j;
}

template <int Dim>
template <int D, int Order>
inline Jet<Dim> PolynomialPiece<Dim>::sums_of_degree(double x) const {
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

}  // namespace scriptmotion
