#pragma once
// delta(b) and rho(b) along a resonance curve, with their b-derivatives, over a b-box.
//
// resonance_curve_jet<I>(l, B, order, quad_bits, scale) returns, for the resonance curve of region l
// and every b in the box B (B > 0; B >= 0 with scale = ab_squared, where delta, d, e are (ab)^2 times
// theirs, normal_form.hpp; a point box gives derivatives at that point):
//   a                 : enclosure of a(b) (resonance.hpp, interval Newton with a thick b),
//   delta, d, e       : [0] naive enclosures over B (every quantity evaluated on the box),
//                       [1] (and [2] for order 2) enclosures of their b-derivatives over B,
// by forward differentiation (autodiff/dual.hpp) through the whole chain:
//   da/db = -a / (b - 2/sin^2 2a)  (implicit function theorem on ab + cot 2a = 0),
//   kappa(a), c20(a, b), the flight integrals (differentiated under the integral sign),
//   delta (6.8).  lambda = (2l-1)/4 is constant on the curve.  rho = sqrt(d^2 + e^2) is
// left to the caller: it is not differentiable where d = e = 0, which does happen (region 1,
// b near 1.37).

#include <array>

#include "interval/interval.hpp"
#include "model/normal_form.hpp"
#include "quadrature/validated_integral.hpp"

namespace diskcert {

// Enclosures over the b-box of a quantity and its first `order` b-derivatives.
template <class I>
struct curve_jet {
  int order = 1;
  I a;
  std::array<I, 3> delta, d, e;  // [k] = k-th derivative (up to order)
  quadrature_stats quad;
};

// Defined in curve_jet.cpp and instantiated there for idouble and imp (the only arithmetics that
// evaluate a curve), so that the many callers do not each compile the whole chain.
template <class I>
curve_jet<I> resonance_curve_jet(int l, const I& B, int order = 1, int quad_bits = 0,
                                 coefficient_scale scale = coefficient_scale::none);
extern template curve_jet<idouble> resonance_curve_jet<idouble>(int, const idouble&, int, int, coefficient_scale);
extern template curve_jet<imp> resonance_curve_jet<imp>(int, const imp&, int, int, coefficient_scale);

}  // namespace diskcert
