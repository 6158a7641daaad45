#pragma once
// delta (6.8) off the resonance curves, over a box in a (and b), by the centred form in a.
//
// delta_and_a_derivative<I>(a, b): enclosures of delta and of d delta / da for every (a, b) in the
//   boxes, by forward differentiation in a (autodiff/dual.hpp) through (5.3), (5.5), kappa (6.3),
//   c20 and the flight integrals (differentiated under the integral sign).  The boxes must lie in
//   one stability region, |A| < 1 certified (std::domain_error otherwise).
// delta_on_a_box<I>(a, b): delta over the box by the centred form
//   delta(a, b) in delta(m, b) + delta_a(box) (a - m),   m the midpoint of the a-box,
//   intersected with the naive enclosure.  The naive one widens linearly with the box (every
//   node of the quadrature sees the whole box), the centred one only quadratically: this is
//   what makes the thick edges of the delta = 0 box chains (diagram/trace.hpp) decidable.
#include <stdexcept>

#include "autodiff/dual.hpp"
#include "model/first_approximation.hpp"
#include "model/flight_integrals.hpp"

namespace diskcert {

template <class I>
struct delta_slope {
  I delta, derivative;
};

template <class I>
delta_slope<I> delta_and_a_derivative(const I& a, const I& b) {
  const auto l = strip_of(a);
  if (!l) throw std::domain_error("delta_and_a_derivative: a box meets a line a = k pi/2");
  using D = dual<I>;
  const D ad(a, I(1)), bd(b, I(0));
  const D A = monodromy_half_trace(ad, bd);
  if (!(A.v.lower() > -1 && A.v.upper() < 1)) throw std::domain_error("delta_and_a_derivative: |A| < 1 is not certain on the box");
  model_params<D> p;
  p.region = *l;
  p.a = ad;
  p.b = bd;
  p.lambda = characteristic_exponent(A, *l);
  p.kappa = kappa_of(sin_two_pi_lambda(A, *l), ad);
  p.finish();
  quadrature_stats stats;
  const auto c = coefficients_from_integrals(flight_integrals(p, want_c11 | want_c02, stats));
  const D delta = delta_of(p.c20, c.c11, c.c02, p.lambda);
  return {delta.v, delta.d};
}

template <class I>
I delta_on_a_box(const I& a, const I& b) {
  const I m = midpoint_interval(a);
  const delta_slope<I> at_m = delta_and_a_derivative(m, b);
  const delta_slope<I> on_box = delta_and_a_derivative(a, b);
  return boost::numeric::intersect(on_box.delta, at_m.delta + on_box.derivative * (a - m));
}

}  // namespace diskcert
