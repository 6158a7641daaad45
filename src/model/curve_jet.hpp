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

#include "autodiff/dual.hpp"
#include "model/first_approximation.hpp"
#include "model/flight_integrals.hpp"
#include "model/resonance.hpp"

namespace diskcert {

// Enclosures over the b-box of a quantity and its first `order` b-derivatives.
template <class I>
struct curve_jet {
  int order = 1;
  I a;
  std::array<I, 3> delta, d, e;  // [k] = k-th derivative (up to order)
  quadrature_stats quad;
};

namespace detail {
template <class I, class P>
void store_jet(const P& x, std::array<I, 3>& out) {
  if constexpr (is_dual<typename P::value_type>::value) {  // second order: ((f, f'), (f', f''))
    out = {x.v.v, x.v.d, x.d.d};
  } else {
    out = {x.v, x.d, I(0)};
  }
}
}  // namespace detail

// order 1: dual<I>; order 2: dual<dual<I>> seeded with a(b), a'(b), a''(b), where
//   a' = -a / phi_a,  a'' = -(phi_aa a'^2 + 2 a') / phi_a,
//   phi_a = b - 2/sin^2 2a,  phi_aa = 8 cos 2a / sin^3 2a   (phi = ab + cot 2a, phi_b = a, phi_ab = 1).
template <class I>
curve_jet<I> resonance_curve_jet(int l, const I& B, int order = 1, int quad_bits = 0,
                                 coefficient_scale scale = coefficient_scale::none) {
  const resonance_root<I> root = resonance_abscissa<I>(l, B);
  const I& a = root.a;
  const I phi_a = resonance_phi_derivative(a, B);
  const I a1 = -(a / phi_a);
  curve_jet<I> out;
  out.order = order;
  out.a = a;
  const auto run = [&](auto seed_a, auto seed_b) {
    using P = decltype(seed_a);
    model_params<P> p;
    p.region = l;
    p.n = 2 * l - 1;
    p.a = seed_a;
    p.b = seed_b;
    p.lambda = P(I(2 * l - 1) / I(4));
    p.kappa = resonant_kappa(p.a, l);
    p.finish(scale);
    const auto c = coefficients_from_integrals(flight_integrals(p, want_c11 | want_c02 | want_de, out.quad, quad_bits));
    detail::store_jet(delta_of(p.c20, c.c11, c.c02, p.lambda), out.delta);
    detail::store_jet(c.d, out.d);
    detail::store_jet(c.e, out.e);
  };
  if (order == 1) {
    run(dual<I>(a, a1), dual<I>(B, I(1)));
  } else {
    const I s = sin(I(2) * a);
    const I phi_aa = I(8) * cos(I(2) * a) / (s * s * s);
    const I a2 = -((phi_aa * sq(a1) + I(2) * a1) / phi_a);
    using D = dual<I>;
    run(dual<D>(D(a, a1), D(a1, a2)), dual<D>(D(B, I(1)), D(I(1), I(0))));
  }
  return out;
}


}  // namespace diskcert
