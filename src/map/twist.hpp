#pragma once
// The Birkhoff twist coefficients of the exact impact map at (a, b), for any number type T that the
// jets accept: intervals (a point), linear models over a parameter box (autodiff/linear_model.hpp:
// enclosures over the whole box with first-order dependence kept), or dual numbers over those (the
// same with a derivative in a or b, for uniqueness proofs).
//
// With H = beta1 I^2 + beta2 I^3 + beta3 I^4 + (resonant terms) the Lie normal form of the map
// (map/lie_normal_form.hpp, I = |w|^2), beta1 = h22 = 2 a delta (so beta1 = 0 is the dashed curve
// delta = 0 of the paper's Fig. 3), beta2 = h33, beta3 = h44.  Which coefficients are asked for fixes
// the jets' degree and how far the normal form is taken (its `top`: the degree-6 coefficients are
// final after normalising degree 4, the degree-8 ones after degrees 4 and 6):
//   twist_level::beta1   degree 3, H to degree 4             A, beta1, g40
//   twist_level::beta2   degree 5, H to degree 6 (top 5)     + beta2, g60 (at 1:6 or 1:3)
//   twist_level::beta3   degree 7, H to degree 8 (top 7)     + beta3
// `order` is the resonance kept (lie_normal_form.hpp): 4 keeps g40 (no divisor at A = 0, where it
// would be 1 - mu^4), 6 or 3 keeps g60, 0 none.  Non-resonant twists (beta2 with order 0 off 1:4, beta3 off
// 1:4, 1:6, 1:8) are invariants of the map: the normal form's free resonant part commutes with them.
// Throws small_divisor near a resonance that is not kept, std::domain_error where an enclosure does
// not decide a step (the box is too large).
#include <optional>

#include "interval/sign.hpp"
#include "map/impact_map.hpp"
#include "map/lie_normal_form.hpp"
#include "model/evaluate.hpp"

namespace diskcert {

enum class twist_level { beta1, beta2, beta3 };

template <class T>
struct twist_values {
  T A;                    // tr DP / 2 (5.3)
  T beta1;                // h22
  std::optional<T> beta2;  // h33
  std::optional<T> beta3;  // h44
  cinterval<T> g40, g60;  // resonant coefficients where kept (else 0)
};

// The coefficients of a normal form (as twist_at reads them; for synthetic maps in tests).
template <class T>
twist_values<T> twist_of(const lie_normal_form<T>& nf, const T& A, twist_level level, int order) {
  twist_values<T> v;
  v.A = A;
  v.beta1 = nf.h(2, 2).re;
  if (order == 4) v.g40 = nf.h(4, 0);
  if (level != twist_level::beta1) v.beta2 = nf.h(3, 3).re;
  if (level != twist_level::beta1 && (order == 6 || order == 3)) v.g60 = nf.h(6, 0);
  if (level == twist_level::beta3) v.beta3 = nf.h(4, 4).re;
  return v;
}

template <class T>
twist_values<T> twist_at(const T& a, const T& b, twist_level level, int order) {
  const int degree = level == twist_level::beta1 ? 3 : (level == twist_level::beta2 ? 5 : 7);
  const impact_map_jets<T> P = impact_map(a, b, degree);
  const T A = (P.q1.coefficient({1, 0}) + P.p1.coefficient({0, 1})) / T(2);
  return twist_of(lie_normalise_map(P.q1, P.p1, order, degree), A, level, order);
}

// |z| for a complex enclosure (sqrt(re^2 + im^2)).
template <class T>
T modulus(const cinterval<T>& z) { return sqrt(square(z.re) + square(z.im)); }

// The criteria at the special points of the curve beta1 = 0 (doc/higher-order.md, section 5), on
// enclosures (intervals) of the coefficients at the point:
//   at a crossing (A = 0), (6.9):   |beta1| - 2 |g40| < 0 (= 2a (|delta| - rho)): unstable;
//   at 1:6 or 1:3 with beta1 = 0:   |beta2| - 2 |g60| > 0: stable, < 0: unstable;
//   at beta1 = beta2 = 0:           beta3 != 0: stable (non-resonant to order 8).
// Anything else is undecided.
template <class I>
I crossing_value(const I& beta1, const I& g40_modulus) { return abs(beta1) - I(2) * g40_modulus; }
template <class I>
stability crossing_verdict(const I& value) { return certainly_negative(value) ? stability::unstable : stability::undecided; }
template <class I>
I resonance_six_value(const I& beta2, const I& g60_modulus) { return abs(beta2) - I(2) * g60_modulus; }
template <class I>
stability beta3_verdict(const I& beta3) { return certainly_nonzero(beta3) ? stability::stable : stability::undecided; }

// The resonances that the decisions over a box must keep off, on an enclosure of A = tr DF / 2 over it.
// Elliptic and non-resonant to order 6: A in (-1, 1) and A != 0, +-1/2 (mu^4 != 1, mu^6 != 1, mu^3 != 1).
template <class I>
bool non_resonant_to_six(const I& A) {
  for (double c : {0.0, 0.5, -0.5})
    if (!certainly_apart(A, c)) return false;
  return certainly_between(A, -1, 1);
}
// Non-resonant to order 8 in an odd map (N = 1, 2, 3, 4, 6, 8 act at degree <= 8; an odd N >= 5
// acts first at degree 2N >= 10): in addition A != +-sqrt(2)/2.
template <class I>
bool non_resonant_to_eight(const I& A) {
  const I root = sqrt(I(2)) / I(2);
  return non_resonant_to_six(A) && certainly_apart(A, root) && certainly_apart(A, -root);
}
// At 1:6 (six) or 1:3 the value |beta2| - 2 |g60| decides the box's other points of the curve (where
// |beta2| > 2 |g60| >= 0 is beta2 != 0) only if A keeps off 0, the other of +-1/2 and +-1 there: A of
// one sign (positive at 1:6, negative at 1:3) and |A| < 1.
template <class I>
bool resonance_box_apart(const I& A, bool six) {
  return (six ? certainly_positive(A) : certainly_negative(A)) && certainly_between(A, -1, 1);
}
// The verdicts over a box at a 1:6 / 1:3 point and at a beta3 point: undecided unless A keeps off
// the resonances named above on the whole box.
template <class I>
stability resonance_box_verdict(const I& A, const I& value, bool six) {
  return resonance_box_apart(A, six) ? verdict_of_sign(value) : stability::undecided;
}
template <class I>
stability beta3_box_verdict(const I& A, const I& beta3) {
  return non_resonant_to_eight(A) ? beta3_verdict(beta3) : stability::undecided;
}

}  // namespace diskcert
