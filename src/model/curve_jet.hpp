#pragma once
// delta(b) and rho(b) along a resonance curve, with their b-derivatives, over a b-box.
//
// resonance_curve_jet<I>(l, B) returns, for the resonance curve of region l and every b in
// the box B (B > 0):
//   a      : enclosure of a(b) (resonance.hpp, interval Newton with a thick b),
//   delta, rho        : naive enclosures over B (every quantity evaluated on the box),
//   ddelta, drho      : enclosures of d delta/db, d rho/db over B,
// by forward differentiation (autodiff/dual.hpp) through the whole chain:
//   da/db = -a / (b - 2/sin^2 2a)  (implicit function theorem on ab + cot 2a = 0),
//   kappa(a), c20(a, b), the flight integrals (differentiated under the integral sign),
//   delta (6.8) and rho (6.9).  lambda = (2l-1)/4 is constant on the curve.
// rho must be > 0 on B for drho to exist (otherwise std::domain_error).
//
// mean_value_enclosure(f_mid, df_box, B, mid) = f(mid) + f'(B) (B - mid), the standard
// centred form: contains f(B) whenever f_mid contains f(mid) and df_box contains f' on B.
#include "autodiff/dual.hpp"
#include "model/first_approximation.hpp"
#include "model/flight_integrals.hpp"
#include "model/resonance.hpp"

namespace diskcert {

template <class I>
struct curve_jet {
  I a, delta, rho, ddelta, drho;
  quadrature_stats quad;
};

template <class I>
curve_jet<I> resonance_curve_jet(int l, const I& B) {
  using P = dual<I>;
  const resonance_root<I> root = resonance_abscissa<I>(l, B);
  const I dadb = -(root.a / resonance_phi_derivative(root.a, B));
  model_params<P> p;
  p.region = l;
  p.n = 2 * l - 1;
  p.a = P(root.a, dadb);
  p.b = P(B, I(1));
  p.lambda = P(I(2 * l - 1) / I(4));
  p.kappa = resonant_kappa(p.a, l);
  p.finish();
  curve_jet<I> out;
  out.a = root.a;
  const auto c = coefficients_from_integrals(flight_integrals(p, want_c11 | want_c02 | want_de, out.quad));
  const P delta = delta_of(p.c20, c.c11, c.c02, p.lambda);
  if (!(lower_of(sq(c.d) + sq(c.e)) > 0)) throw std::domain_error("rho may vanish on the box: not differentiable");
  const P rho = rho_of(c.d, c.e);
  out.delta = delta.v;
  out.ddelta = delta.d;
  out.rho = rho.v;
  out.drho = rho.d;
  return out;
}

template <class I>
I mean_value_enclosure(const I& f_mid, const I& df_box, const I& box, const I& mid) {
  return f_mid + df_box * (box - mid);
}

}  // namespace diskcert
