// The jets of the resonance curve's delta, d, e over a b-box (curve_jet.hpp), instantiated once.
#include "model/curve_jet.hpp"

#include "autodiff/dual.hpp"
#include "model/first_approximation.hpp"
#include "model/flight_integrals.hpp"
#include "model/resonance.hpp"

namespace diskcert {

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
curve_jet<I> resonance_curve_jet(int l, const I& B, int order, int quad_bits, coefficient_scale scale) {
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

template curve_jet<idouble> resonance_curve_jet<idouble>(int, const idouble&, int, int, coefficient_scale);
template curve_jet<imp> resonance_curve_jet<imp>(int, const imp&, int, int, coefficient_scale);

}  // namespace diskcert
