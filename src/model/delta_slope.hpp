#pragma once
// delta (6.8) off the resonance curves, over a box in a (and b), by the centred form in a.
//
// delta_and_a_derivative<I>(a, b): enclosures of delta and of d delta / da for every (a, b) in the
//   boxes, by forward differentiation in a (autodiff/dual.hpp) through (5.3), (5.5), kappa (6.3),
//   c20 and the flight integrals (differentiated under the integral sign).  The boxes must lie in
//   one stability region, |A| < 1 certified (std::domain_error otherwise).
// delta_and_derivative<I>(a, b, parameter::b): the same with d delta / db.
// delta_on_box<I>(a, b): the mean value form in both a and b (below), with both derivative enclosures.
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

// The direction of the derivative: d/da or d/db.
enum class parameter { a, b };

// Which function of the parameters is enclosed: delta itself, or kappa^4 delta with
// kappa^2 = sin 2 pi lambda / sin 2a > 0 (6.3), certified positive on the box, so of delta's sign
// everywhere.  delta grows like 1/sin^2 2 pi lambda as |A| -> 1 (the factors 1/kappa of (6.3) in the
// quartic forms); kappa^4 delta is a polynomial in kappa^2 with no 1/kappa (model_params::scale_by_kappa),
// bounded there with a bounded relative slope, which lets boxes next to |A| = 1 - eta stay large.
enum class delta_form { plain, kappa4 };

namespace detail {
// delta (6.8), or kappa^4 delta, for parameters of type P (intervals, or duals seeded in a or b) in
// region l; quad_bits as in flight_integrals (0: the working precision; > 0: a truncation error
// ~2^-quad_bits relative, still rigorous).
template <class P>
P delta_for(const P& a, const P& b, int l, int quad_bits, delta_form form = delta_form::plain) {
  const P A = monodromy_half_trace(a, b);
  const auto& Av = value_part(A);
  if (!certainly_between(Av, -1, 1)) throw std::domain_error("delta: |A| < 1 is not certain on the box");
  model_params<P> p;
  p.region = l;
  p.a = a;
  p.b = b;
  p.lambda = characteristic_exponent(A, l);
  const P kappa2 = kappa_squared_of(sin_two_pi_lambda(A, l), a);
  p.kappa = sqrt(kappa2);
  p.finish();
  if (form == delta_form::kappa4) p.scale_by_kappa(kappa2);
  quadrature_stats stats;
  const auto c = coefficients_from_integrals(flight_integrals(p, want_c11 | want_c02, stats, quad_bits));
  // kappa4: c11, c02 come out times kappa^2, kappa^4, so delta (6.8) in lambda kappa^2 is kappa^4 delta
  return delta_of(p.c20, c.c11, c.c02, form == delta_form::kappa4 ? p.lambda * kappa2 : p.lambda);
}
template <class I>
int strip_or_throw(const I& a) {
  const auto l = strip_of(a);
  if (!l) throw std::domain_error("delta: a box meets a line a = k pi/2");
  return *l;
}
}  // namespace detail

template <class I>
delta_slope<I> delta_and_derivative(const I& a, const I& b, parameter along, int quad_bits = 0, delta_form form = delta_form::plain) {
  const int l = detail::strip_or_throw(a);
  using D = dual<I>;
  const bool in_a = along == parameter::a;
  const D delta = detail::delta_for(D(a, I(in_a ? 1 : 0)), D(b, I(in_a ? 0 : 1)), l, quad_bits, form);
  return {delta.v, delta.d};
}

// delta alone over the box (no derivative: half the work of delta_and_derivative).
template <class I>
I delta_only(const I& a, const I& b, int quad_bits = 0) {
  return detail::delta_for(a, b, detail::strip_or_throw(a), quad_bits);
}

template <class I>
delta_slope<I> delta_and_a_derivative(const I& a, const I& b) {
  return delta_and_derivative(a, b, parameter::a);
}

template <class I>
I delta_on_a_box(const I& a, const I& b) {
  const I m = midpoint_interval(a);
  const delta_slope<I> at_m = delta_and_a_derivative(m, b);
  const delta_slope<I> on_box = delta_and_a_derivative(a, b);
  return boost::numeric::intersect(on_box.delta, at_m.delta + on_box.derivative * (a - m));
}

// delta over the box a x b by the mean value form in both parameters,
//   delta(a, b) in delta(m) + delta_a(box) (a - m_a) + delta_b(box) (b - m_b),   m the box's midpoint,
// intersected with the naive enclosures of both derivative runs.  Valid for every (a, b) in the box
// (mean value theorem along the segment from m, which stays in the box); throws std::domain_error as
// delta_and_derivative does.
template <class I>
struct delta_box {
  I value, da, db;  // delta, d delta/da, d delta/db over the whole box
  I at_mid;         // delta at the box's midpoint
};

template <class I>
delta_box<I> delta_on_box(const I& a, const I& b, int quad_bits = 0) {
  const I ma = midpoint_interval(a), mb = midpoint_interval(b);
  const I at_m = delta_only(ma, mb, quad_bits);
  const delta_slope<I> da = delta_and_derivative(a, b, parameter::a, quad_bits), db = delta_and_derivative(a, b, parameter::b, quad_bits);
  const I naive = boost::numeric::intersect(da.delta, db.delta);
  return {boost::numeric::intersect(naive, at_m + da.derivative * (a - ma) + db.derivative * (b - mb)), da.derivative, db.derivative, at_m};
}

// Second order: delta, its gradient and its Hessian over the box a x b (one run of second-order
// forward differentiation per Hessian entry: seeds (a, a), (a, b), (b, b)).
template <class I>
struct delta_hessian {
  I value, da, db, daa, dab, dbb;
};

namespace detail {
// One run of dual<dual<I>> seeded in `first` (inner) and `second` (outer): value, both first
// derivatives and the mixed second one, over the box.
template <class I>
dual<dual<I>> delta_second_run(const I& a, const I& b, parameter first, parameter second, int quad_bits, delta_form form) {
  using D = dual<I>;
  using DD = dual<D>;
  const auto seed = [](parameter p, parameter q) { return I(p == q ? 1 : 0); };
  const DD A(D(a, seed(first, parameter::a)), D(seed(second, parameter::a), I(0)));
  const DD B(D(b, seed(first, parameter::b)), D(seed(second, parameter::b), I(0)));
  return delta_for(A, B, strip_or_throw(a), quad_bits, form);
}
}  // namespace detail

template <class I>
delta_hessian<I> delta_hessian_on(const I& a, const I& b, int quad_bits = 0, delta_form form = delta_form::plain) {
  const auto aa = detail::delta_second_run(a, b, parameter::a, parameter::a, quad_bits, form);
  const auto ab = detail::delta_second_run(a, b, parameter::a, parameter::b, quad_bits, form);
  const auto bb = detail::delta_second_run(a, b, parameter::b, parameter::b, quad_bits, form);
  using boost::numeric::intersect;
  return {intersect(intersect(aa.v.v, ab.v.v), bb.v.v), intersect(aa.v.d, ab.v.d), intersect(ab.d.v, bb.v.d), aa.d.d, ab.d.d, bb.d.d};
}

// delta over the box a x b by Taylor's theorem to second order with the Lagrange remainder,
//   delta(x) = delta(m) + grad delta(m) . h + h^T H(xi) h / 2,   h = x - m, xi on the segment [m, x],
// with the gradient at the midpoint m (a thin run) and the Hessian H enclosed over the whole box, so
// that the overestimation of the box runs enters only through h^2.  The gradient over the box is the
// same form one order down, grad(m) + H(box) h, intersected with its direct enclosure.  Valid for every
// point of the box; throws std::domain_error as delta_and_derivative does.  form: of delta or of
// kappa^4 delta (the whole Taylor form is of that one function).
template <class I>
delta_box<I> delta_on_box_second_order(const I& a, const I& b, int quad_bits = 0, delta_form form = delta_form::plain) {
  using boost::numeric::intersect;
  const I ma = midpoint_interval(a), mb = midpoint_interval(b), ha = a - ma, hb = b - mb;
  // one run seeded in a and b gives both first derivatives at m (its mixed second one is not used: two
  // first-order runs would cost the same)
  const auto m = detail::delta_second_run(ma, mb, parameter::a, parameter::b, quad_bits, form);
  const delta_hessian<I> H = delta_hessian_on(a, b, quad_bits, form);
  const I f0 = m.v.v, ga = m.v.d, gb = m.d.v;
  const I quad = H.daa * sq(ha) / I(2) + H.dab * ha * hb + H.dbb * sq(hb) / I(2);
  const I value = intersect(H.value, f0 + ga * ha + gb * hb + quad);
  const I da = intersect(H.da, ga + H.daa * ha + H.dab * hb), db = intersect(H.db, gb + H.dab * ha + H.dbb * hb);
  return {value, da, db, f0};
}

// delta over a thick-a, thin-b edge by Taylor's theorem to second order in a (as above, in one variable).
template <class I>
I delta_on_a_edge_second_order(const I& a, const I& b, int quad_bits = 0, delta_form form = delta_form::plain) {
  const I ma = midpoint_interval(a), ha = a - ma;
  const delta_slope<I> m = delta_and_derivative(ma, b, parameter::a, quad_bits, form);
  const auto box = detail::delta_second_run(a, b, parameter::a, parameter::a, quad_bits, form);
  return boost::numeric::intersect(box.v.v, m.delta + m.derivative * ha + box.d.d * sq(ha) / I(2));
}

}  // namespace diskcert
