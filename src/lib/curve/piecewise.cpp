// The instantiations of PolynomialPiece's evaluation that code outside the library calls
// (curve/piecewise.hpp): Dim 2 (timing curves) and 3 (paths), every degree and order.

#include "curve/piecewise_eval.hpp"

namespace scriptmotion {

#define SCRIPTMOTION_INSTANTIATE_DEGREE(DIM, D, ORDER)                                      \
    template Jet<DIM> PolynomialPiece<DIM>::jet_of_degree<D, ORDER>(double) const; \
    template Jet<DIM> PolynomialPiece<DIM>::sums_of_degree<D, ORDER>(double) const;
#define SCRIPTMOTION_INSTANTIATE_ORDER(DIM, ORDER)                   \
    template Jet<DIM> PolynomialPiece<DIM>::jet<ORDER>(double) const; \
    SCRIPTMOTION_INSTANTIATE_DEGREE(DIM, 1, ORDER)                   \
    SCRIPTMOTION_INSTANTIATE_DEGREE(DIM, 2, ORDER)                   \
    SCRIPTMOTION_INSTANTIATE_DEGREE(DIM, 3, ORDER)                   \
    SCRIPTMOTION_INSTANTIATE_DEGREE(DIM, 4, ORDER)                   \
    SCRIPTMOTION_INSTANTIATE_DEGREE(DIM, 5, ORDER)
#define SCRIPTMOTION_INSTANTIATE(DIM)         \
    SCRIPTMOTION_INSTANTIATE_ORDER(DIM, 0) \
    SCRIPTMOTION_INSTANTIATE_ORDER(DIM, 1) \
    SCRIPTMOTION_INSTANTIATE_ORDER(DIM, 2) \
    SCRIPTMOTION_INSTANTIATE_ORDER(DIM, 3)

SCRIPTMOTION_INSTANTIATE(2)
SCRIPTMOTION_INSTANTIATE(3)

#undef SCRIPTMOTION_INSTANTIATE
#undef SCRIPTMOTION_INSTANTIATE_ORDER
#undef SCRIPTMOTION_INSTANTIATE_DEGREE

}  // namespace scriptmotion
